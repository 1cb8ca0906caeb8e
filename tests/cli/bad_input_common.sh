# shellcheck shell=bash disable=SC2154,SC2034 # tool, tool_name and work come from the sourcing script, which uses full_disk_runner
# Shared by bad_input_demo.sh and bad_input_export.sh (sourced, not run): the bad inputs of
# docs/bad-input.md as files, and the table runner that checks each bad case the same way:
# exit status 2, exactly one line on stderr that names the input and the problem, and the output
# folder exactly as before (the existing file byte-identical, no partial or temporary file).
#
# The sourcing script sets: tool (the program), tool_name (its message prefix), work (a scratch
# folder) and default_out (the output arguments used when a case does not give its own; they
# point into "$out").

# shellcheck source=tool_env.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/tool_env.sh"

passes=0
failures=0
skips=0
in="$work/in"   # the bad inputs
out="$work/out" # the output folder, recreated for every case
mounted=""

fail() {
    echo "FAILED: $1"
    failures=$((failures + 1))
}

skip() {
    echo "SKIP: $1"
    skips=$((skips + 1))
}

# A PNG whose header claims WIDTHxHEIGHT 8-bit grey pixels, with whole chunks but a few bytes of
# data: only the header's size is wrong.
png_claiming() { # png_claiming FILE WIDTH HEIGHT
    python3 - "$@" <<'EOF'
import struct, sys, zlib
path, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
with open(path, "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", b"\x78\x9c\x63\x00\x00") + chunk(b"IEND", b""))
EOF
}

# A float PFM of WIDTHxHEIGHT heights, all 1 except the one at row 1, column 2, which is VALUE
# (nan, inf, -inf), or every one of them VALUE with "all". PFM stores the bottom row first.
pfm_with() { # pfm_with FILE WIDTH HEIGHT VALUE [all]
    python3 - "$@" <<'EOF'
import struct, sys
path, w, h, value = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
rows = [[1.0] * w for _ in range(h)]
rows[1][2] = value
if len(sys.argv) > 5:
    rows = [[value] * w for _ in range(h)]
with open(path, "wb") as f:
    f.write(b"Pf\n%d %d\n-1.0\n" % (w, h))
    for row in reversed(rows):
        f.write(struct.pack("<%df" % w, *row))
EOF
}

# Writes the bad (and the odd but valid) inputs into "$in".
make_inputs() {
    mkdir -p "$in/folder.png" "$in/folder.json"
    : >"$in/empty.png"
    : >"$in/empty.json"
    echo "this is a text file, not an image" >"$in/text.png"
    png_claiming "$in/huge.png" 100000 100000
    pfm_with "$in/nan.pfm" 5 4 nan
    pfm_with "$in/allnan.pfm" 5 4 nan all
    pfm_with "$in/inf.pfm" 5 4 inf
    pfm_with "$in/big.pfm" 5 4 1e38
    if command -v convert >/dev/null; then
        # Noise does not compress, so half of each file is missing real pixel data.
        convert -size 96x96 xc:gray +noise Random -colorspace Gray -depth 16 "$in/full.png"
        convert -size 96x96 xc:gray +noise Random -colorspace Gray -depth 16 "$in/full.tif"
        convert -size 96x96 xc:gray +noise Random -colorspace Gray "$in/full.exr"
        for f in png tif exr; do
            head -c $(($(stat -c %s "$in/full.$f") / 2)) "$in/full.$f" >"$in/cut.$f"
        done
        convert -size 1x1 xc:gray50 -depth 8 "$in/1x1.png"
        convert -size 2x1 xc:gray50 -depth 8 "$in/2x1.png"
        convert -size 33x17 xc:gray +noise Random -colorspace Gray -depth 16 "$in/odd-33x17.png"
        for k in 0 1 2 3 4 5; do
            convert -size 8x8 xc:skyblue "$in/face$k.png"
        done
        convert -size 16x16 xc:skyblue "$in/face-big.png"
    fi
    make_dem_inputs
    echo '{"water": {"grid": ' >"$in/broken.json"
    echo '{"water": {"gird": 3}}' >"$in/unknown-key.json"
    echo '{"water": {"grid": "many"}}' >"$in/wrong-type.json"
    echo '{"terrain": {"heightfield": {"horizontalScale": -1}}}' >"$in/negative-scale.json"
    echo '{"water": {"horizontalScale": 0}}' >"$in/zero-scale.json"
    echo '{"water": {"grid": 0}}' >"$in/grid0.json"
    echo '{"water": {"grid": 1000000000}}' >"$in/grid1e9.json"
    echo '{"water": {"waves": [{"steepness": 1.5}]}}' >"$in/steep.json"
}

# A VRT (GDAL's XML raster) with one source-less band and the given geotransform, for headers no
# driver writes (a zero or rotated pixel grid).
vrt_with() { # vrt_with FILE GEOTRANSFORM
    printf '<VRTDataset rasterXSize="8" rasterYSize="8"><SRS>EPSG:32632</SRS><GeoTransform>%s</GeoTransform><VRTRasterBand dataType="Float32" band="1"/></VRTDataset>\n' \
        "$2" >"$1"
}

# The DEM rows: rasters GDAL opens but libterrain cannot use, made with GDAL's own tools.
make_dem_inputs() {
    command -v gdal_create >/dev/null || return 0
    local utm=(-a_srs EPSG:32632 -a_ullr 500000 4200360 500480 4200000)
    gdal_create -q -of GTiff -outsize 16 12 -bands 1 -ot Float32 "${utm[@]}" -burn 50 "$in/dem.tif"
    gdal_create -q -of GTiff -outsize 16 12 -bands 2 -ot Float32 "${utm[@]}" -burn 50 "$in/two-bands.tif"
    gdal_create -q -of GTiff -outsize 16 12 -bands 3 -ot Byte "${utm[@]}" -burn 90 "$in/rgb.tif"
    gdal_translate -q -colorinterp red,green,blue "$in/rgb.tif" "$in/photo.tif"
    gdal_create -q -of GTiff -outsize 16 12 -bands 1 -ot Int16 "${utm[@]}" -burn -9999 -a_nodata -9999 \
        "$in/all-nodata.tif"
    gdal_create -q -of GTiff -outsize 16 12 -bands 1 -ot Float32 -a_srs EPSG:4978 \
        -a_ullr 0 360 480 0 -burn 50 "$in/geocentric.tif"
    gdal_create -q -of GTiff -outsize 200 200 -bands 1 -ot Float32 "${utm[@]}" -burn 50 "$in/full-dem.tif"
    head -c $(($(stat -c %s "$in/full-dem.tif") / 2)) "$in/full-dem.tif" >"$in/cut-dem.tif"
    # Sparse and tiled: a header and empty tile tables (700 KB) claiming 2 TB of samples.
    gdal_create -q -of GTiff -outsize 1000000 1000000 -bands 1 -ot Int16 -a_srs EPSG:32632 \
        -a_ullr 0 1000000 1000000 0 -co SPARSE_OK=TRUE -co TILED=YES -co BLOCKXSIZE=4096 \
        -co BLOCKYSIZE=4096 "$in/huge-dem.tif"
    vrt_with "$in/zero-pixel.vrt" "500000, 0, 0, 4200000, 0, -30"
    vrt_with "$in/rotated.vrt" "500000, 30, 5, 4200000, 5, -30"
    echo '{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},' \
        '"geometry": {"type": "Point", "coordinates": [9.5, 45.5]}}]}' >"$in/roads.geojson"
}

# The catalogue's DEM rows, shared by both tools.
dem_cases() {
    if [[ ! -f $in/dem.tif ]]; then
        skip "DEM rows (GDAL's gdal_create is missing)"
        return
    fi
    bad "band beyond the raster's" "$in/two-bands.tif" "has 2 band\(s\); band 3 is not one" -- \
        --heightmap "$in/two-bands.tif" --set terrain.heightfield.band=3
    bad "colour picture as a DEM" "$in/photo.tif" "3 bands of colour" -- --heightmap "$in/photo.tif"
    bad "every sample nodata" "$in/all-nodata.tif" "every one of its 192 samples is nodata" -- \
        --heightmap "$in/all-nodata.tif"
    bad "zero pixel size" "$in/zero-pixel.vrt" "pixel size 0 x -30 is zero or not finite" -- \
        --heightmap "$in/zero-pixel.vrt"
    bad "rotated geotransform" "$in/rotated.vrt" "geotransform is rotated" -- \
        --heightmap "$in/rotated.vrt"
    bad "CRS not turned into metres" "$in/geocentric.tif" "cannot be turned into metres" -- \
        --heightmap "$in/geocentric.tif"
    bad "truncated GeoTIFF" "$in/cut-dem.tif" "truncated" -- --heightmap "$in/cut-dem.tif"
    bad "GeoTIFF header claims 10^6 x 10^6" "$in/huge-dem.tif" "1000000x1000000 .*limit" -- \
        --heightmap "$in/huge-dem.tif"
    bad "vector file as a heightmap" "$in/roads.geojson" "vector data, not a raster" -- \
        --heightmap "$in/roads.geojson"
    bad "horizontalScale for a georeferenced DEM" "$in/dem.tif" "georeferenced.*leave horizontalScale at 0" -- \
        --heightmap "$in/dem.tif" --set terrain.heightfield.horizontalScale=2
}

# A listing of "$out" with every file's checksum, to compare before and after a case.
out_state() {
    (cd "$out" && find . -printf '%y %p\n' | sort && find . -type f -exec sha256sum {} + | sort)
}

new_out() {
    rm -rf "$out"
    mkdir -p "$out"
    printf 'an existing output file\n' >"$out/keep.png"
    cp "$out/keep.png" "$out/keep.glb"
    cp "$out/keep.png" "$out/keep.gltf"
    mkdir "$out/folder.png" "$out/folder.glb" "$out/folder.gltf"
}

# The output folder as a read-only file system (root ignores permission bits, but not EROFS),
# or without write permission when not root. Returns 1 when neither is possible here.
read_only_out() {
    if [[ $(id -u) -ne 0 ]]; then
        chmod a-w "$out"
        return 0
    fi
    mount -t tmpfs -o size=256k tmpfs "$out" 2>/dev/null || return 1
    mounted="$out"
    printf 'an existing output file\n' >"$out/keep.png"
    cp "$out/keep.png" "$out/keep.glb"
    cp "$out/keep.png" "$out/keep.gltf"
    mount -o remount,ro "$out" 2>/dev/null || return 1
}

release_out() {
    if [[ -n $mounted ]]; then
        umount "$mounted"
        mounted=""
    fi
    chmod -R u+w "$out" 2>/dev/null
}

# The table runner. bad NAME WHAT WHY [PREPARE] -- ARGS...: runs the tool with ARGS and
# default_out; WHAT is a fixed string the message must contain (the input's name), WHY an
# extended regular expression (the problem). PREPARE, when given, is a function run on the fresh
# output folder that may refuse (the case is then skipped). bad_out is the same with the output
# arguments among ARGS.
bad() { run_case default "$@"; }
bad_out() { run_case given "$@"; }

run_case() {
    local outputs=$1 name=$2 what=$3 why=$4 prepare=""
    shift 4
    if [[ $1 != -- ]]; then
        prepare=$1
        shift
    fi
    shift # the --
    local args=("$@")
    if [[ $outputs == default ]]; then
        args+=("${default_out[@]}")
    fi
    new_out
    if [[ -n $prepare ]] && ! "$prepare"; then
        release_out
        skip "$name ($prepare is not possible here)"
        return
    fi
    local before
    before=$(out_state)
    timeout 120 "${runner[@]}" "${tool_env[@]}" "$tool" "${args[@]}" >"$work/stdout.txt" \
        2>"$work/stderr.txt"
    local rc=$? ok=1
    local lines
    lines=$(wc -l <"$work/stderr.txt")
    local message
    message=$(head -c 2000 "$work/stderr.txt")
    if [[ $rc -eq 124 ]]; then
        fail "$name: still running after 120 s"
        ok=0
    elif [[ $rc -ne 2 ]]; then
        fail "$name: exit status $rc, expected 2; stderr: $message"
        ok=0
    elif [[ $lines -ne 1 ]]; then
        fail "$name: $lines lines on stderr, expected one: $message"
        ok=0
    elif [[ $message != "$tool_name: "* ]]; then
        fail "$name: message does not start with '$tool_name: ': $message"
        ok=0
    elif [[ $message != *"$what"* ]]; then
        fail "$name: message does not name '$what': $message"
        ok=0
    elif ! grep -Eq -- "$why" <<<"$message"; then
        fail "$name: message does not say /$why/: $message"
        ok=0
    fi
    if [[ $(out_state) != "$before" ]]; then
        fail "$name: the output folder changed: $(diff <(echo "$before") <(out_state) | head -5)"
        ok=0
    fi
    release_out
    if [[ $ok -eq 1 ]]; then
        passes=$((passes + 1))
        echo "ok: $name: $message"
    fi
}

# good NAME ARGS...: the tool succeeds (odd but valid input).
good() {
    local name=$1
    shift
    new_out
    if timeout 120 "${tool_env[@]}" "$tool" "$@" >"$work/stdout.txt" 2>"$work/stderr.txt"; then
        passes=$((passes + 1))
        echo "ok: $name"
    else
        fail "$name: exit status $?; stderr: $(head -c 2000 "$work/stderr.txt")"
    fi
}

# Runs the tool with files limited to 4 KiB and SIGXFSZ ignored: a write past the limit fails
# with EFBIG, as on a full disk, instead of killing the process.
runner=()
# shellcheck disable=SC2016 # "$0" "$@" are the inner shell's: the tool and its arguments
full_disk_runner=(bash -c 'ulimit -f 4 && trap "" XFSZ && exec "$0" "$@"')

# The catalogue's inputs that reach the tool through a file or --set, shared by both tools.
common_cases() {
    bad "missing heightmap" "$in/none.png" "does not exist" -- --heightmap "$in/none.png"
    bad "missing config" "$in/none.json" "does not exist" -- --config "$in/none.json"
    bad "heightmap is a directory" "$in/folder.png" "is a directory" -- --heightmap "$in/folder.png"
    bad "config is a directory" "$in/folder.json" "is a directory" -- --config "$in/folder.json"
    bad "zero-byte heightmap" "$in/empty.png" "empty \(0 bytes\)" -- --heightmap "$in/empty.png"
    bad "zero-byte config" "$in/empty.json" "invalid JSON" -- --config "$in/empty.json"
    if [[ -f $in/cut.png ]]; then
        for f in png tif exr; do
            bad "truncated ${f^^}" "$in/cut.$f" "truncated or corrupt|cannot be read as an image" -- \
                --heightmap "$in/cut.$f"
        done
        bad "1x1 heightmap" "$in/1x1.png" "size 1x1 is too small" -- --heightmap "$in/1x1.png"
        bad "2x1 heightmap" "$in/2x1.png" "size 2x1 is too small" -- --heightmap "$in/2x1.png"
    else
        skip "truncated PNG/TIFF/EXR, 1x1 and 2x1 heightmaps (ImageMagick's convert is missing)"
    fi
    bad "text file named .png" "$in/text.png" "cannot be read as an image" -- \
        --heightmap "$in/text.png"
    bad "header claims 100000x100000" "$in/huge.png" "100000x100000 .*over the limit" -- \
        --heightmap "$in/huge.png"
    bad "every height NaN" "$in/allnan.pfm" "every one of its 20 samples is nodata or NaN" -- \
        --heightmap "$in/allnan.pfm"
    bad "Inf height" "$in/inf.pfm" "row 1, column 2 is infinite" -- --heightmap "$in/inf.pfm"
    bad "scale overflows the heights" "$in/big.pfm" "verticalScale 10.* beyond the float range" -- \
        --heightmap "$in/big.pfm" --set terrain.heightfield.verticalScale=10
    bad "invalid JSON" "$in/broken.json" "invalid JSON" -- --config "$in/broken.json"
    bad "unknown key in config" "$in/unknown-key.json" "water.gird: unknown key" -- \
        --config "$in/unknown-key.json"
    bad "unknown key in --set" "water.gird" "unknown key 'water.gird'" -- --set water.gird=3
    bad "wrong type in config" "$in/wrong-type.json" "water.grid: must be a whole number" -- \
        --config "$in/wrong-type.json"
    bad "wrong type in --set" "--set water.grid" "water.grid: must be a whole number" -- \
        --set water.grid=many
    bad "negative scale in config" "$in/negative-scale.json" "horizontalScale: -1.* is invalid" -- \
        --config "$in/negative-scale.json"
    bad "zero scale in config" "$in/zero-scale.json" "water.horizontalScale must be > 0, got 0" -- \
        --config "$in/zero-scale.json"
    bad "negative scale in --set" "--set terrain.heightfield.verticalScale" "verticalScale: -2.* is invalid" -- \
        --set terrain.heightfield.verticalScale=-2
    bad "zero scale in --set" "--set water.horizontalScale" "must be > 0, got 0" -- \
        --set water.horizontalScale=0
    bad "grid 0 in config" "$in/grid0.json" "water.grid must be in 1..4096, got 0" -- \
        --config "$in/grid0.json"
    bad "grid 10^9 in config" "$in/grid1e9.json" "water.grid must be in 1..4096, got 1000000000" -- \
        --config "$in/grid1e9.json"
    bad "grid 0 in --set" "--set water.grid" "got 0" -- --set water.grid=0
    bad "grid 10^9 in --set" "--set water.grid" "got 1000000000" -- --set water.grid=1000000000
    bad "steepness out of range in config" "$in/steep.json" "steepness .*must be in \[0, 1\]" -- \
        --config "$in/steep.json"
    bad "steepness out of range in --set" "--set water.waves" "steepness .*must be in \[0, 1\]" -- \
        --set 'water.waves=[{"steepness": -0.5}]'
}
