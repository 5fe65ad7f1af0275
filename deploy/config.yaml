# Zero to JupyterHub (the `jupyterhub` Helm chart) for the course: the same logins, roles,
# front page and hand-in store as `make hub` on one machine (cvlib/classroom/hubconfig.py),
# with a pod and a volume per student instead of a Unix account and a home.
#   helm upgrade --install course jupyterhub/jupyterhub --namespace course --create-namespace \
#        --version CHART --values deploy/config.yaml
# Replace REGISTRY, TAG, the class list and the course file below. deploy/README.md says how
# grading runs and what was checked without a cluster.
hub:
  image:
    name: REGISTRY/cvlib-hub
    tag: TAG
  config:
    JupyterHub:
      authenticator_class: nativeauthenticator.NativeAuthenticator
    NativeAuthenticator:
      open_signup: false
      minimum_password_length: 8
      check_common_password: true
      allowed_failed_logins: 5
      seconds_before_next_try: 600
    Authenticator:
      admin_users: [teach]
      allowed_users: [teach, ada, alan]   # the class list (instructors too)
      allow_existing_users: true
      username_pattern: "^[a-z][a-z0-9]{0,31}$"
  loadRoles:
    user:
      scopes: [self, "access:services!service=cvlib-exchange"]
  extraConfig:
    cvlib: |
      # NativeAuthenticator's sign-up and login pages; the server token may hand in.
      import os, nativeauthenticator
      c.JupyterHub.template_paths = [
          os.path.join(os.path.dirname(nativeauthenticator.__file__), "templates")]
      c.Spawner.server_token_scopes = [
          "users:activity!user", "access:servers!user",
          "access:services!service=cvlib-exchange"]
  extraFiles:
    course:
      mountPath: /srv/cvlib/course.toml
      stringData: |
        name = "Computer Vision"
        instructors = ["teach"]
        students = ["ada", "alan"]
        [due]
        ch02 = "2027-01-15T23:59:00+00:00"
        ch03 = "2027-01-29T23:59:00+00:00"
  # The exchange service runs in the hub pod; hand-ins live on the hub's volume (hub.db).
  services:
    cvlib-exchange:
      url: http://hub:10101
      display: false
      command: [python3, -m, cvlib.classroom.service]
      environment:
        PYTHONPATH: /opt/cvlib
        CVLIB_COURSE: /srv/cvlib/course.toml
        CVLIB_STORE: /srv/jupyterhub/cvlib-exchange
        CVLIB_EXCHANGE_BIND: 0.0.0.0
  service:
    extraPorts:
      - port: 10101
        targetPort: 10101
        name: cvlib-exchange
  networkPolicy:
    ingress:
      - ports:
          - port: 10101
        from:
          - podSelector:
              matchLabels:
                hub.jupyter.org/network-access-hub: "true"
  db:
    type: sqlite-pvc
    pvc:
      storage: 5Gi

singleuser:
  image:
    name: REGISTRY/cvlib-singleuser
    tag: TAG
  cmd: jupyterhub-singleuser
  defaultUrl: /lab/tree/course/book/index.ipynb
  extraEnv:
    CVLIB_EXCHANGE_URL: http://hub:10101/services/cvlib-exchange/
  lifecycleHooks:
    postStart:
      exec:
        # the student release into a new home (the volume hides the image's home)
        command: [sh, -c, "[ -d \"$HOME/course\" ] || cp -r /opt/course \"$HOME/course\"; mkdir -p \"$HOME/feedback\""]
  storage:
    capacity: 1Gi
  # measured on one machine (bench/HUB.md): ~100 MB idle, ~150 MB with a kernel after a check
  # (PSS, 21 servers sharing their libraries); a pod shares less, hence the margin
  memory:
    guarantee: 400M
    limit: 1.5G
  cpu:
    guarantee: 0.1
    limit: 1

cull:
  enabled: true
  timeout: 3600
