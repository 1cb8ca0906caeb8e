#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (build/fuzz) and runs each one, one at a
# time, on a fresh copy of its seed corpus for a fixed number of executions. Fails when any target
# crashes, hangs, leaks or breaks an invariant. docs/fuzzing.md explains the targets.
#   scripts/fuzz.sh              # CI smoke run: FUZZ_RUNS (default 4000) executions per target
#   scripts/fuzz.sh 1000000      # the long run, 10^6 executions per target
# Environment: FUZZ_TARGETS (a subset, space-separated), FUZZ_MAX_TIME (seconds per target,
# default 40 for the smoke run, 0 = no limit otherwise), FUZZ_JOBS (build parallelism, 2).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# libFuzzer's runtime is in libclang-rt-14-dev (only a recommendation of clang, and
# ensure_packages installs without recommendations); llvm-14 has llvm-symbolizer for the reports.
ensure_packages clang libclang-rt-14-dev llvm-14

runs=${1:-${FUZZ_RUNS:-4000}}
if [[ ! $runs =~ ^[0-9]+$ ]] || ((runs == 0)); then
    echo "usage: scripts/fuzz.sh [runs]   (runs: executions per target, a whole number > 0)" >&2
    exit 2
fi
if [[ -n ${1:-} ]]; then
    max_time=${FUZZ_MAX_TIME:-0}
else
    max_time=${FUZZ_MAX_TIME:-40}
fi
targets=(${FUZZ_TARGETS:-fuzz_heightfield_image fuzz_heightfield_gdal fuzz_scene_json fuzz_demo_cli fuzz_export_cli})

build=$ROOT/build/fuzz
cd "$ROOT"
if [[ ! -f $build/build.ninja ]]; then
    # -O1 -g1 without NDEBUG: asserts stay on, stacks keep files and lines (line tables only, which
    # compile far faster than full debug information), and it is still fast. A unity build (the
    # sources compiled in batches) takes half the time of one file at a time.
    CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
        -DTERRAIN_FUZZ=ON -DTERRAIN_WERROR=ON -DTERRAIN_BUILD_TESTS=OFF \
        -DTERRAIN_BUILD_BENCHMARKS=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_C_COMPILER_LAUNCHER=ccache \
        -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
nice cmake --build "$build" -j "${FUZZ_JOBS:-2}" --target "${targets[@]}"

symbolizer=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
asan_options=${ASAN_OPTIONS:-${symbolizer:+external_symbolizer_path=$symbolizer}}
export LSAN_OPTIONS=${LSAN_OPTIONS:-"suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0"}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-"print_stacktrace=1:halt_on_error=1"}

failed=()
for target in "${targets[@]}"; do
    # The fuzzer adds what it finds to its first corpus folder: a working copy, so the committed
    # corpus changes only when someone copies an input into it on purpose.
    work=$build/fuzz-work/$target
    rm -rf "$work"
    mkdir -p "$work/corpus" "$work/artifacts"
    cp "$ROOT/tests/fuzz/corpus/$target/"* "$work/corpus/"
    options=(-runs="$runs" -max_total_time="$max_time" -timeout=10 -rss_limit_mb=2048
        -max_len=16384 -print_final_stats=1 -artifact_prefix="$work/artifacts/")
    if [[ -f $ROOT/tests/fuzz/$target.dict ]]; then
        options+=(-dict="$ROOT/tests/fuzz/$target.dict")
    fi
    echo "== $target: $runs runs (time limit ${max_time}s, 0 = none), log $work/log.txt"
    # OpenImageIO has no frame pointers: the leak suppression for its PNG reader (lsan.supp) can
    # only see its frames with the slow unwinder, which costs the image target a little speed.
    export ASAN_OPTIONS=$asan_options
    if [[ $target == fuzz_heightfield_image ]]; then
        export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0
    fi
    if [[ $target == fuzz_heightfield_gdal ]]; then
        # Under ASan this target's RSS climbs with the inputs it has seen (ASan's quarantine, its
        # allocator and its store of allocation stacks; a release build holds flat, see
        # docs/fuzzing.md): past 1.9 GB after 167000 executions with the defaults. A smaller
        # quarantine and room to 6 GB give a long run room; one allocation over 2 GB is still a
        # finding (every input is held to maxBytes = 1 MiB).
        export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=64
        options+=(-rss_limit_mb=6144 -malloc_limit_mb=2048)
    fi
    start=$SECONDS
    if nice "$build/tests/fuzz/$target" "${options[@]}" "$work/corpus" >"$work/log.txt" 2>&1; then
        # libFuzzer prints "Done N runs in S second(s)" when it finishes the runs or the time.
        grep -E "^Done [0-9]+ runs" "$work/log.txt" || true
        grep -E "stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" "$work/log.txt" || true
        echo "   $target: no findings ($((SECONDS - start)) s)"
    else
        failed+=("$target")
        grep -E "FUZZ FINDING|ERROR: |SUMMARY: |Test unit written|terminate called" "$work/log.txt" || tail -n 30 "$work/log.txt"
        echo "   $target: FAILED; reproduce with: $build/tests/fuzz/$target $work/artifacts/<file>"
    fi
done

if ((${#failed[@]} > 0)); then
    echo "fuzz findings in: ${failed[*]} (see docs/fuzzing.md, 'A crash')" >&2
    exit 1
fi
echo "fuzz: ${#targets[@]} targets, $runs runs each, no findings"
