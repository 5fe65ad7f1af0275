# useful_range never returns: its tests time out; everything else still passes.
def useful_range(f, d, lp_per_mm):
    while True:
        pass
