#!/usr/bin/env bash
# Install JupyterHub's proxy (configurable-http-proxy, pinned in package-lock.json beside this
# file) into tools/hub/node_modules, for `make hub` and `make test-hub`.
#
# From the npm registry only, with `npm ci` (exactly the locked versions). Node.js and npm come
# from Debian's packages where they are missing (root or sudo needed only then).
# With --chromium, also Debian's Chromium for the end-to-end test (tools/install-chromium.sh).
set -euo pipefail
cd "$(dirname "$0")"
if [ "${1:-}" = "--chromium" ]; then
    ../install-chromium.sh
fi
PROXY=node_modules/.bin/configurable-http-proxy
if [ -x "$PROXY" ] && [ node_modules/.package-lock.json -nt package-lock.json ]; then
    exit 0
fi
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    command -v apt-get >/dev/null || { echo "install.sh: install Node.js (>= 18) and npm" >&2; exit 1; }
    SUDO=""
    if [ "$(id -u)" != 0 ]; then
        command -v sudo >/dev/null || { echo "install.sh: needs root to apt-get install nodejs npm" >&2; exit 1; }
        SUDO=sudo
    fi
    echo "install.sh: installing Debian's nodejs and npm (once)"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get install -y --no-install-recommends nodejs npm >/dev/null 2>&1 || {
        $SUDO apt-get update -qq
        $SUDO apt-get install -y --no-install-recommends nodejs npm
    }
fi
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 18 ]; then
    echo "install.sh: configurable-http-proxy 5.1 needs Node.js >= 18, this is $(node --version)" >&2
    exit 1
fi
npm ci --no-audit --no-fund --loglevel=error
"$PROXY" --version >/dev/null
