#!/usr/bin/env bash
# The frame benchmarks on a GPU: builds Release, renders at 1920x1080 on EGL's device platform
# (a hardware device first; TERRAIN_EGL_DEVICE=N picks one, `terrain-demo --stats` names them)
# and writes build/gpu-benchmarks.json and a table with frames per second to
# build/gpu-benchmarks.md. Extra arguments go to the benchmark binary. On a machine without a GPU
# the device platform may still offer Mesa's software device: the table names what rendered.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build release terrain_benchmarks
cd "$ROOT"
export TERRAIN_GL_BACKEND=egl
export TERRAIN_EGL_PLATFORM=device
export TERRAIN_BENCHMARK_SIZE=${TERRAIN_BENCHMARK_SIZE:-1920x1080}
build/release/benchmarks/terrain_benchmarks \
    --benchmark_filter='BM_Frame(DefaultScene|ReferenceScene|ReferenceData)/' --benchmark_min_time=2 \
    --benchmark_out=build/gpu-benchmarks.json --benchmark_out_format=json "$@"
python3 scripts/gpu_benchmark_table.py build/gpu-benchmarks.json > build/gpu-benchmarks.md
cat build/gpu-benchmarks.md
echo "wrote build/gpu-benchmarks.json and build/gpu-benchmarks.md"
