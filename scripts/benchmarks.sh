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
# The heightfield-size plot of docs/performance.md. matplotlib serves this figure only, so it is
# not in common.sh's package list; without it the plot is skipped. Debian's python3-matplotlib
# lives in /usr/bin/python3, which another python3 first on PATH (pyenv, a venv) does not see.
# A run without the size benchmarks (a filter) leaves the figure as it is.
plot_python=""
for candidate in python3 /usr/bin/python3; do
    if "$candidate" -c 'import matplotlib' 2>/dev/null; then
        plot_python=$candidate
        break
    fi
done
if [[ -n $plot_python ]]; then
    "$plot_python" scripts/plot_benchmarks.py --if-present build/benchmarks.json \
        docs/images/performance-size.png
else
    echo "skipped docs/images/performance-size.png: python3-matplotlib is not installed" \
        "(apt-get install python3-matplotlib)"
fi
