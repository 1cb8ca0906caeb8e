#!/usr/bin/env bash
# The bad-input catalogue (docs/bad-input.md) through terrain-demo: every bad heightmap, config,
# --set value and --screenshot path exits 2 with one line on stderr naming the input and the
# problem, and leaves the output folder as it was. Usage: bad_input_demo.sh TERRAIN_DEMO BACKEND
set -u
tool=$1
backend=$2
tool_name=terrain-demo
work=$(mktemp -d)
trap 'release_out; rm -rf "$work"' EXIT
# shellcheck source=bad_input_common.sh source-path=SCRIPTDIR
source "$(dirname "$0")/bad_input_common.sh"
# Small frames keep the software rasterisers quick; the screenshot path is the existing file.
base=(--headless --backend "$backend" --size 64x48)
default_out=(--screenshot "$out/keep.png")
make_inputs

# Inputs (heightmap, config, --set): the cases both tools share, rendered on BACKEND.
common_cases_with_base() {
    local saved=("${default_out[@]}")
    default_out=("${base[@]}" "${saved[@]}")
    common_cases
    dem_cases
    default_out=("${saved[@]}")
}
common_cases_with_base
good "NaN height is a hole" "${base[@]}" --heightmap "$in/nan.pfm" --screenshot "$out/nan.png"
if [[ -f $in/dem.tif ]]; then
    good "georeferenced DEM" "${base[@]}" --heightmap "$in/dem.tif" --screenshot "$out/dem.png"
fi

# Skybox faces of different sizes: refused when the faces are loaded, naming the odd one.
if [[ -f $in/face0.png ]]; then
    faces="[\"$in/face0.png\", \"$in/face1.png\", \"$in/face2.png\", \"$in/face3.png\", \"$in/face-big.png\", \"$in/face5.png\"]"
    bad "skybox faces of different sizes" "$in/face-big.png" "16x16 does not match .*same size" -- \
        "${base[@]}" --set "skybox.faces=$faces"
    good "skybox faces of one size" "${base[@]}" --screenshot "$out/sky.png" \
        --set "skybox.faces=[\"$in/face0.png\", \"$in/face1.png\", \"$in/face2.png\", \"$in/face3.png\", \"$in/face4.png\", \"$in/face5.png\"]"
    good "non-square odd-sized heightmap" "${base[@]}" --heightmap "$in/odd-33x17.png" \
        --screenshot "$out/odd.png"
else
    skip "skybox faces and odd-sized heightmap (ImageMagick's convert is missing)"
fi

# The missing camera path, terrain-demo's own input file.
bad "missing camera path" "$in/none.txt" "not a readable file" -- "${base[@]}" --path "$in/none.txt"

# Streaming budgets and tiling: refused before anything is drawn, naming the key.
bad "streaming tile size not a power of two" "terrain.streaming.tileSize" \
    "terrain.streaming.tileSize: 48 is invalid" -- "${base[@]}" \
    --set terrain.streaming.enabled=true --set terrain.streaming.tileSize=48
bad "streaming fade longer than 240 frames" "terrain.streaming.fadeFrames" \
    "terrain.streaming.fadeFrames: 1000 is invalid" -- "${base[@]}" \
    --set terrain.streaming.enabled=true --set terrain.streaming.fadeFrames=1000
bad "streaming GPU budget below the resident levels" "terrain.streaming.gpuBytes" \
    "terrain.streaming.gpuBytes: 1000 bytes hold 0 tiles" -- "${base[@]}" \
    --set terrain.streaming.enabled=true --set terrain.streaming.gpuBytes=1000

# Outputs: --screenshot into an unwritable folder, onto a directory, onto a full disk.
bad_out "screenshot in unwritable folder" "$out" "not writable|Read-only file system" \
    read_only_out -- "${base[@]}" --screenshot "$out/keep.png"
bad_out "screenshot is a directory" "$out/folder.png" "is a directory" -- \
    "${base[@]}" --screenshot "$out/folder.png"
bad_out "screenshot in missing folder" "$out/none" "does not exist" -- \
    "${base[@]}" --screenshot "$out/none/x.png"
runner=("${full_disk_runner[@]}")
# 320x240 of island and sky is far more than the 4 KiB the limit allows.
bad_out "screenshot on a full disk" "$out/keep.png" "writing failed" -- --headless \
    --backend "$backend" --size 320x240 --screenshot "$out/keep.png"
runner=()

echo "$passes passed, $failures failed, $skips skipped"
[[ $failures -eq 0 ]]
