#!/usr/bin/env bash
# Builds the asan preset (AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer, warnings as
# errors) and runs the whole test suite under it: CPU tests, GL tests on both headless back-ends
# (EGL and OSMesa), window tests under Xvfb, terrain-demo's CLI tests, the glTF-Validator run.
# install-consume is left out: it rebuilds a consumer program, without the sanitizer runtime,
# against the installed library, so it tests packaging, and the ci preset already runs it.
# Any sanitizer report fails its test. Suppressions, each explained, are in tests/sanitizers/.
# Extra arguments go to ctest (e.g. scripts/sanitize.sh -L cpu).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build asan
cd "$ROOT"

supp=$ROOT/tests/sanitizers
# halt_on_error: the first report ends the program with a failure (the build also has
# -fno-sanitize-recover=all). detect_leaks: LeakSanitizer at exit, with our suppressions.
# fast_unwind_on_malloc=0: the frame-pointer unwinder stops at the first Debian library frame
# (they are built without frame pointers), and a leak's stack then ends in libstdc++, before
# the library function a suppression names; the slower DWARF unwinder gives the whole stack.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:fast_unwind_on_malloc=0:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Both headless back-ends must run here: a missing one is a failure, not a skip.
export TERRAIN_REQUIRE_BACKENDS=${TERRAIN_REQUIRE_BACKENDS:-1}
ctest --preset asan --parallel 2 --exclude-regex '^install-consume$' "$@"
