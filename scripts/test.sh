#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The test command: install what is missing, build, run the whole suite through CTest.
# GUI and OpenGL tests run under xvfb-run (they are registered that way in CMake).
# Arguments go to ctest: each test's name starts with its layer, so `scripts/test.sh -R '^vm_'`
# (or pl0_, engine_, ide_, app_) runs one layer's suites.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
BUILD_DIR=${OFS_BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" "$@"
