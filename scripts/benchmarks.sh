#!/usr/bin/env bash
# Builds the release benchmarks and runs them: Google Benchmark JSON to build/benchmarks.json and
# a Markdown table (with each speed-up's baseline ratio) to build/benchmarks.md.
# Extra arguments go to the benchmark binary, e.g. scripts/benchmarks.sh --benchmark_filter=Frame
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build release terrain_benchmarks
cd "$ROOT"
build/release/benchmarks/terrain_benchmarks --benchmark_out=build/benchmarks.json \
    --benchmark_out_format=json --benchmark_counters_tabular=true "$@"
python3 scripts/benchmark_table.py build/benchmarks.json > build/benchmarks.md
echo "wrote build/benchmarks.json and build/benchmarks.md"
