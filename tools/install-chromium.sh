#!/usr/bin/env bash
# Install Debian's Chromium for the browser tests (make test-browser, make test).
#
# The tests drive the system browser /usr/bin/chromium through Playwright; they never download
# a browser build of their own. This script installs Debian's package where it is missing and
# does nothing where it is already there. It needs root (or sudo) only when it installs.
set -euo pipefail

CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ -x "$CHROMIUM" ]; then
    exit 0
fi
if ! command -v apt-get >/dev/null; then
    echo "install-chromium: $CHROMIUM is missing and there is no apt-get here;" >&2
    echo "  install Chromium with your system's package manager, or set CHROMIUM=/path/to/it." >&2
    exit 1
fi
SUDO=""
if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { echo "install-chromium: needs root to apt-get install chromium" >&2; exit 1; }
    SUDO=sudo
fi
echo "install-chromium: installing Debian's chromium package (once)"
export DEBIAN_FRONTEND=noninteractive
# An empty or stale package list finds nothing: refresh it when the install fails.
$SUDO apt-get install -y --no-install-recommends chromium fonts-dejavu-core >/dev/null 2>&1 || {
    $SUDO apt-get update -qq
    $SUDO apt-get install -y --no-install-recommends chromium fonts-dejavu-core
}
"$CHROMIUM" --version
