#!/usr/bin/env bash
# Builds the asan preset (AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer, warnings as
# errors) and runs the whole test suite under it: CPU tests, GL tests on EGL (and on OSMesa those
# of the context, its objects and whole scenes), window tests under Xvfb, terrain-demo's CLI tests
# on EGL, the glTF-Validator run.
# install-consume is left out: it rebuilds a consumer program, without the sanitizer runtime,
# against the installed library, so it tests packaging, and the ci preset already runs it. The
# soak test (10000 frames) is left out too: it runs without sanitizers in .ci/run, and under
# them it would take most of CI's time for what the GL tests already cover.
# Any sanitizer report fails its test. Suppressions, each explained, are in tests/sanitizers/.
# Extra arguments go to ctest (e.g. scripts/sanitize.sh -L cpu).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build asan
cd "$ROOT"

supp=$ROOT/tests/sanitizers
# halt_on_error: the first report ends the program with a failure (the build also has
# -fno-sanitize-recover=all). detect_leaks: LeakSanitizer at exit, with our suppressions.
asan=detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Both headless back-ends must run here: a missing one is a failure, not a skip.
export TERRAIN_REQUIRE_BACKENDS=${TERRAIN_REQUIRE_BACKENDS:-1}

# Tests without GL. fast_unwind_on_malloc=0: the frame-pointer unwinder stops at the first Debian
# library frame (built without frame pointers), so a leak's stack would end in libstdc++ before
# the OpenImageIO function lsan.supp names. Not for GL: with llvmpipe the slow unwinder, called
# from malloc while libgcc's unwinder registers LLVM's JIT frames, deadlocks on libgcc's lock.
status=0
ASAN_OPTIONS=$asan:fast_unwind_on_malloc=0 \
    ctest --preset asan --parallel 2 --label-regex '^(cpu|gltf)$' "$@" || status=1

# GL tests. Mesa's DRI driver and EGL vendor library are dlopen()ed and dlclose()d at exit, before
# LeakSanitizer runs: blocks still referenced from their globals then look leaked, with frames
# in no loaded module. Preloading them keeps them loaded to the end, and those reports vanish.
# verify_asan_link_order=0: the preloads now come before the ASan runtime in the library list,
# which is harmless here (the executable's own libasan still precedes libc in symbol lookup, and
# ASan starts from the executable's preinit_array, before any library constructor); preloading
# libasan too would put it into python3, Xvfb and the shells of the CLI tests, and LeakSanitizer
# would fail them on their own leaks. OSMesa's leak is suppressed in lsan.supp.
dri=$(pkg-config --variable=dridriverdir dri 2>/dev/null || true)
dri=${dri:-/usr/lib/x86_64-linux-gnu/dri}
preload="$dri/swrast_dri.so $(ldconfig -p | awk '/libEGL_mesa.so.0 /{print $NF; exit}')"
# The `tiles` tests (third-party decoders and CesiumJS in Chromium reading the tiled exports) are
# left out too: they check the files, which the ci preset's run already does, and the preloaded
# Mesa drivers would go into node and Chromium; the tiler itself runs under the sanitizers in the
# CPU tests (TileExport.*).
# The command-line runs on OSMesa are left out as well (about 8 of CI's minutes under ASan): they
# repeat the EGL runs' paths through terrain-demo, bad input included. Of the GL suite, OSMesa
# runs the tests of the context and its objects and the whole scenes (below): the rest draws
# through the same library code as on EGL, and took two minutes more under ASan.
# The command-line tests take the preload off their shells and give it to the program under test
# alone (tests/cli/tool_env.sh): preloaded into every shell and python3 they start, Mesa's drivers
# had made them 2.3 times as long.
export ASAN_OPTIONS=$asan:verify_asan_link_order=0
osmesa_pid=
if (($# == 0)); then
    osmesa='ContextGLTest.*:ContextLossGLTest.*:LifetimeGLTest.*:ObjectGLTest.*:GpuTimingGLTest.*'
    # The soak counts allocations through its own operator new, which ASan's replaces.
    osmesa+=':BadInputGLTest.*:SceneGLTest.*-*Soak*'
    # Beside the ctest run below, whose last tests leave a core idle; its output follows it.
    osmesa_log=build/asan/osmesa-subset.log
    TERRAIN_GL_BACKEND=osmesa LD_PRELOAD=$preload build/asan/tests/terrain_gl_tests \
        --gtest_brief=1 --gtest_filter="$osmesa" >"$osmesa_log" 2>&1 &
    osmesa_pid=$!
fi
TERRAIN_TEST_PRELOAD=$preload LD_PRELOAD=$preload ctest --preset asan --parallel 2 \
    --label-exclude '^(cpu|gltf|install|soak|tiles)$' \
    --exclude-regex '^(cli-(bad-input-)?demo-osmesa|gl-(errors-polled-)?osmesa)$' "$@" ||
    status=1
if [[ -n $osmesa_pid ]]; then
    echo "OSMesa under the sanitizers: $osmesa"
    wait "$osmesa_pid" || status=1
    cat "$osmesa_log"
fi
exit $status
