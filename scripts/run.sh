#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what is missing, builds, and runs OFS: the IDE with the orbital demo where there is a
# display; elsewhere it flies the same demo headless to its re-entry and prints the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh >&2
BUILD_DIR=${OFS_BUILD_DIR:-build}
CLI="$BUILD_DIR/app/ofs-cli"
if [[ -x $BUILD_DIR/app/ofs && -n ${DISPLAY:-}${WAYLAND_DISPLAY:-} ]]; then
  exec "$BUILD_DIR/app/ofs" programs/orbital.asm "$@"
fi
if "$CLI" run --help >/dev/null 2>&1 && [[ -f programs/orbital.asm ]]; then
  exec "$CLI" run programs/orbital.asm --t-max 20000 "$@"
fi
echo "== ofs-cli exec programs/hello_world.asm --dump 256:12" >&2
exec "$CLI" exec programs/hello_world.asm --dump 256:12 "$@"
