#!/usr/bin/env bash
# Make the build context of the two images (singleuser.Dockerfile, hub.Dockerfile) in OUT:
# environment.txt, the Dockerfiles, and a student release built and verified by `cvlib release`.
# OUT must lie outside the repository (the release refuses a folder inside it).
#   deploy/build.sh /tmp/cvlib-images
#   docker build -t REGISTRY/cvlib-singleuser:TAG -f /tmp/cvlib-images/singleuser.Dockerfile /tmp/cvlib-images
#   docker build -t REGISTRY/cvlib-hub:TAG --build-arg HUB_TAG=... -f /tmp/cvlib-images/hub.Dockerfile /tmp/cvlib-images
set -euo pipefail
OUT=${1:?usage: deploy/build.sh OUT}
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(dirname "$HERE")"
mkdir -p "$OUT"
[ -z "$(ls -A "$OUT")" ] || { echo "build.sh: $OUT is not empty" >&2; exit 1; }
cp "$ROOT/environment.txt" "$HERE/singleuser.Dockerfile" "$HERE/hub.Dockerfile" "$OUT/"
make -C "$ROOT" --no-print-directory venv
"$ROOT/.venv/bin/cvlib" release "$OUT/release"
echo "build context in $OUT: now docker build (see the top of this script)"
