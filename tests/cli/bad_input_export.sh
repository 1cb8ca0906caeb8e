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

# Tile pyramids (--tiles): options checked before anything is made, and a failure part-way takes
# back what it wrote, so the output folder is as it was.
default_out=()
bad "tiles: shard 3 of 2" "--shard" "needs 0 <= I < N" -- --tiles "$out/tiles" --shard 3/2
bad "tiles: single-file option" "--lod" "is for a single file" -- --tiles "$out/tiles" --lod 2
if [[ -f $in/dem.tif ]]; then
    bad "tiles: level beyond the source" "tiles.maxLevel" "beyond the source's resolution" -- \
        --heightmap "$in/dem.tif" --tiles "$out/tiles" --max-level 3
    runner=("${full_disk_runner[@]}")
    bad "tiles on a full disk" "$out/tiles/" "is the disk full" -- \
        --heightmap "$in/dem.tif" --tiles "$out/tiles"
    runner=()
    good "tiles: 3D Tiles of a DEM" --heightmap "$in/dem.tif" --tiles "$out/tiles3d" --water
    good "tiles: quantized-mesh of a DEM" --heightmap "$in/dem.tif" --tiles "$out/tilesqm" \
        --format quantized-mesh --water
    # A DEM over terrain.heightfield.maxBytes: refused whole, exported from its tiles.
    small=(--set terrain.heightfield.maxBytes=512) # the 16 x 12 floats take 768 bytes
    bad "tiles: a DEM over maxBytes, in memory" "terrain.heightfield.maxBytes" "more than the limit" -- \
        --heightmap "$in/dem.tif" --tiles "$out/tiles" "${small[@]}"
    streamed=(--set terrain.streaming.enabled=true)
    good "tiles: a DEM over maxBytes, streamed" --heightmap "$in/dem.tif" --tiles "$out/streamed" \
        "${small[@]}" "${streamed[@]}"
    runner=("${full_disk_runner[@]}")
    bad "tiles on a full disk, streamed" "$out/tiles/" "is the disk full" -- \
        --heightmap "$in/dem.tif" --tiles "$out/tiles" "${streamed[@]}"
    runner=()
fi
bad "tiles: a missing DEM, streamed" "missing.tif" "does not exist|cannot" -- \
    --heightmap "$in/missing.tif" --tiles "$out/tiles" --set terrain.streaming.enabled=true
if [[ -f $in/odd-33x17.png ]]; then
    bad "tiles: quantized-mesh of a plain image" "$in/odd-33x17.png" "plain image.*needs a georeferenced raster" -- \
        --heightmap "$in/odd-33x17.png" --tiles "$out/tiles" --format quantized-mesh
fi
bad_out "tiles into unwritable folder" "$out/tiles" "cannot create the output folder|Read-only" read_only_out -- \
    --tiles "$out/tiles"
bad_out "tiles onto a file" "$out/keep.glb" "is a file; give a folder" -- --tiles "$out/keep.glb"

echo "$passes passed, $failures failed, $skips skipped"
[[ $failures -eq 0 ]]
