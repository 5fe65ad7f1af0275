# The hub image for Zero to JupyterHub: the chart's own hub image plus the course's login
# (NativeAuthenticator) and the exchange service (cvlib.classroom, from the student release:
# the service needs only the standard library, tornado and jupyterhub, which the image has).
#
# HUB_IMAGE: the k8s-hub image of the chart version you install (`helm show values
# jupyterhub/jupyterhub | grep -A3 'image:'`); pick a chart whose JupyterHub has the same major
# version as environment.txt's jupyterhub (5.x, the hub of chart 4.x), which the single-user
# servers run.
ARG HUB_IMAGE=quay.io/jupyterhub/k8s-hub
ARG HUB_TAG=set-me
FROM ${HUB_IMAGE}:${HUB_TAG}

USER root
RUN python3 -m pip install --no-cache-dir jupyterhub-nativeauthenticator==1.3.0
COPY release/cvlib /opt/cvlib/cvlib
USER ${NB_USER}
