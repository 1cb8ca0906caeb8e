#!/usr/bin/env bash
# Builds libterrain with warnings as errors and runs the test suite: CPU tests, GL tests on both
# headless back-ends (EGL and OSMesa), window tests under Xvfb, the command-line tools, the
# install-and-consume test and the glTF validator. The 10000-frame soak test (label `soak`) is left
# out of this quick run; CI runs it with `scripts/test.sh -L soak`.
# Extra arguments go to ctest instead of the default selection (e.g. scripts/test.sh -L cpu).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build ci
cd "$ROOT"
if (($# == 0)); then
    set -- -LE soak
fi
ctest --preset ci --parallel 2 "$@"
