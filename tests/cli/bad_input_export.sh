#!/usr/bin/env bash
# The bad-input catalogue (docs/bad-input.md) through terrain-export: every bad heightmap, config,
# --set value and --out path exits 2 with one line on stderr naming the input and the problem,
# and leaves the output folder as it was. Usage: bad_input_export.sh TERRAIN_EXPORT
set -u
tool=$1
tool_name=terrain-export
work=$(mktemp -d)
trap 'release_out; rm -rf "$work"' EXIT
# shellcheck source=bad_input_common.sh source-path=SCRIPTDIR
source "$(dirname "$0")/bad_input_common.sh"
default_out=(--out "$out/keep.glb")
make_inputs

# Inputs (heightmap, config, --set). terrain-export reads no skybox, so faces of different sizes
# cannot reach it.
common_cases
dem_cases
good "NaN height is a hole" --heightmap "$in/nan.pfm" --out "$out/nan.glb"
if [[ -f $in/dem.tif ]]; then
    good "georeferenced DEM" --heightmap "$in/dem.tif" --out "$out/dem.glb"
fi
if [[ -f $in/odd-33x17.png ]]; then
    good "non-square odd-sized heightmap" --heightmap "$in/odd-33x17.png" --out "$out/odd.glb"
fi

# Outputs: --out into an unwritable folder, onto a directory, onto a full disk; .glb and .gltf
# (which writes a .bin and images beside it).
for ext in glb gltf; do
    bad_out "$ext into unwritable folder" "$out/keep.$ext" "is not writable|Read-only" read_only_out -- --out "$out/keep.$ext"
    bad_out "$ext onto a directory" "$out/folder.$ext" "is a directory" -- --out "$out/folder.$ext"
    bad_out "$ext into missing folder" "$out/none/x.$ext" "does not exist" -- --out "$out/none/x.$ext"
    runner=("${full_disk_runner[@]}")
    # Without textures: with them, the baked texture's temporary file is the one the message
    # names (docs/bad-input.md, open problems).
    bad_out "$ext on a full disk" "$out/keep." "File too large" -- --no-textures --out "$out/keep.$ext"
    runner=()
done

echo "$passes passed, $failures failed, $skips skipped"
[[ $failures -eq 0 ]]
