#include <benchmark/benchmark.h>

// Every benchmark file registers itself; this is the one main of terrain_benchmarks.
BENCHMARK_MAIN();
