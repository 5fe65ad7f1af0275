# 200 short-lived children forked at import: each exits at once, so the process limit is never
# reached (exited children are reaped straight away) and every test passes, as the same forks
# made inside a call would.
import os as _os

for _i in range(200):
    if _os.fork() == 0:
        _os._exit(0)
