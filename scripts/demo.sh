#!/usr/bin/env bash
# Builds and runs terrain-demo: in a window when there is a display, otherwise headless, writing
# a PNG and saying where. Extra arguments go to terrain-demo (see terrain-demo --help).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build release terrain-demo
cd "$ROOT"
exec build/release/demo/terrain-demo "$@"
