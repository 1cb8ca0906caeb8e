#!/usr/bin/env bash
# The tiled export's benchmarks (benchmarks/tile_benchmarks.cpp: whole pyramids of an 8193^2 DEM
# on one thread and all, one 257^2 tile at three errors) and, on the same 257^2 heights at the
# same errors, the npm @mapbox/martini RTIN mesher, printed side by side. Release build.
# Usage: scripts/tile-benchmarks.sh [--quick]   (--quick: the 257^2 tile only)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build release terrain_benchmarks
cd "$ROOT"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bench=build/release/benchmarks/terrain_benchmarks
filter='BM_TileMesh257'
if [[ ${1:-} != --quick ]]; then
    filter='BM_TileMesh257|BM_TilePyramid'
fi
TERRAIN_TILE_HEIGHTS=$work/tile.f32 "$bench" --benchmark_filter="$filter" \
    --benchmark_format=json --benchmark_out="$work/ours.json" --benchmark_out_format=json >/dev/null
npm install --prefix "$work/node" --no-audit --no-fund --loglevel=error @mapbox/martini@0.2.0 >/dev/null
MARTINI_DIR=$work/node node benchmarks/martini_mesh.mjs "$work/tile.f32" 1 5 20 >"$work/martini.jsonl"
python3 - "$work/ours.json" "$work/martini.jsonl" <<'PY'
import json, sys
ours = json.load(open(sys.argv[1]))["benchmarks"]
martini = {round(m["maxError"], 3): m for m in map(json.loads, open(sys.argv[2]))}
print("| 257^2 tile, max error | libterrain triangles | libterrain ms | martini triangles | martini ms |")
print("| --- | --- | --- | --- | --- |")
for b in ours:
    if b["name"].startswith("BM_TileMesh257"):
        e = round(b["max_error_m"], 3)
        m = martini.get(e, {})
        print(f"| {e:g} m | {int(b['triangles'])} (measured {b['measured_error_m']:.2f} m) | "
              f"{b['real_time']:.1f} | {m.get('triangles', '-')} | {m.get('ms', float('nan')):.1f} |")
rows = [b for b in ours if b["name"].startswith("BM_TilePyramid")]
if rows:
    print()
    print("| pyramid of an 8193^2 DEM | threads | tiles | tiles/s | bytes/triangle | seconds |")
    print("| --- | --- | --- | --- | --- | --- |")
    for b in rows:
        print(f"| {b['name'].split('/')[0][len('BM_TilePyramid'):]} | {int(b['threads'])} | "
              f"{int(b['tiles'])} | {b['tiles_per_s']:.1f} | {b['bytes_per_triangle']:.1f} | "
              f"{b['real_time']:.1f} |")
PY
