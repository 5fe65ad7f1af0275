# The students' server image for Zero to JupyterHub: environment.txt, plus the student release
# (book, exercise stubs and notebooks, cvlib without the grader) in /opt/course, copied into
# each student's home on first start (config.yaml, singleuser.lifecycleHooks).
#
# Build context: the folder deploy/build.sh makes (environment.txt and release/ in it):
#   deploy/build.sh /tmp/cvlib-images && docker build -f singleuser.Dockerfile /tmp/cvlib-images
FROM python:3.11-slim-bookworm

ARG NB_USER=jovyan
ARG NB_UID=1000
RUN useradd --create-home --uid ${NB_UID} --shell /bin/bash ${NB_USER}

# The exact environment of the book, from PyPI (pip first, at its pinned version).
COPY environment.txt /tmp/environment.txt
RUN python -m pip install --no-cache-dir "$(grep '^pip==' /tmp/environment.txt)" \
 && python -m pip install --no-cache-dir -r /tmp/environment.txt \
 && rm /tmp/environment.txt

# The student release, checked by `cvlib release` when build.sh made it: no solutions, no
# hidden tests. Its cvlib (no grader) is the one students import; `cvlib submit` is on PATH.
COPY release/ /opt/course/
RUN site="$(python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')" \
 && cp -r /opt/course/cvlib "$site/cvlib" \
 && printf '#!/usr/local/bin/python\nimport sys\nfrom cvlib.cli import main\nsys.exit(main())\n' \
      > /usr/local/bin/cvlib && chmod 755 /usr/local/bin/cvlib \
 && mkdir -p /usr/local/share/jupyter/lab/settings \
 && cp /opt/course/tools/lab-overrides.json /usr/local/share/jupyter/lab/settings/overrides.json \
 && chmod -R a+rX /opt/course

USER ${NB_USER}
WORKDIR /home/${NB_USER}
ENV SHELL=/bin/bash PYDEVD_DISABLE_FILE_VALIDATION=1
CMD ["jupyterhub-singleuser"]
