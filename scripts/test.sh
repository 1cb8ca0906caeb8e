#!/usr/bin/env bash
# Builds libterrain with warnings as errors and runs the whole test suite: CPU tests, GL tests on
# both headless back-ends (EGL and OSMesa), window tests under Xvfb, the install-and-consume test.
# Extra arguments go to ctest (e.g. scripts/test.sh -L cpu).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build ci
cd "$ROOT"
ctest --preset ci --parallel 2 "$@"
