#!/usr/bin/env bash
# End-to-end tests of terrain-demo's command line. Usage: demo_cli.sh TERRAIN_DEMO BACKEND
set -u
demo=$1
backend=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=tool_env.sh source-path=SCRIPTDIR
source "$(dirname "$0")/tool_env.sh"
failures=0
passes=0

check() { # check NAME CONDITION...
    local name=$1
    shift
    if "$@"; then
        passes=$((passes + 1))
    else
        echo "FAILED: $name"
        failures=$((failures + 1))
    fi
}

expect_exit() { # expect_exit CODE ARGS...
    local want=$1
    shift
    "${tool_env[@]}" "$demo" "$@" >"$work/out.txt" 2>"$work/err.txt"
    local got=$?
    if [[ $got -ne $want ]]; then
        echo "  terrain-demo $* exited $got, expected $want; stderr: $(cat "$work/err.txt")"
        return 1
    fi
}

png_size() { identify -format '%wx%h' "$1" 2>/dev/null || python3 -c "import struct,sys;d=open(sys.argv[1],'rb').read(24);print('%dx%d'%struct.unpack('>II',d[16:24]))" "$1"; }

# A headless render with stats.
check "headless render" expect_exit 0 --headless --backend "$backend" --frames 3 --size 160x120 \
    --screenshot "$work/out.png" --stats
check "png written" test -s "$work/out.png"
check "png size" test "$(png_size "$work/out.png")" = "160x120"
check "stats are JSON" python3 -c "
import json, sys
s = json.loads(open('$work/out.txt').read())
assert s['frames'] == 3 and s['backend'] == '$backend' and s['median_ms'] > 0 and s['triangles'] > 0, s
assert 'renderer' in s and s['width'] == 160
gpu = s['gpu_ms']  # Mesa has timer queries
assert set(gpu) == {'shadow', 'reflection', 'terrain', 'water', 'sky', 'particles', 'post', 'total'}, gpu
assert gpu['terrain'] > 0 and abs(gpu['total'] - s['median_ms']) < s['median_ms'] * 10, gpu
assert ('egl_device' in s) == ('$backend' == 'egl'), s
"
check "weather stats" expect_exit 0 --headless --backend "$backend" --frames 2 --size 160x120 \
    --set weather.enabled=true --set weather.fog.prewarm=true --stats
check "  count what was drawn of what is alive" python3 -c "
import json
w = json.loads(open('$work/out.txt').read())['weather']
assert w['rain_alive'] == 10000 and 0 < w['rain_drawn'] < w['rain_alive'], w
assert w['fog_alive'] > 0 and w['fog_drawn'] <= w['fog_alive'], w
"
if [[ $backend == egl ]]; then
    TERRAIN_EGL_DEVICE=99 "${tool_env[@]}" "$demo" --headless --size 32x24 --screenshot "$work/nodev.png" \
        2>"$work/nodev.txt"
    check "a missing EGL device exits 2 naming it" test $? -eq 2
    check "  and names it" grep -q "device 99" "$work/nodev.txt"
    check "  no partial output" test ! -e "$work/nodev.png"
fi
# The PNG is not trivial: many distinct colours.
check "png not trivial" python3 -c "
import subprocess
out = subprocess.run(['identify', '-format', '%k', '$work/out.png'], capture_output=True, text=True).stdout
assert int(out) > 200, out
"

# Bad input: exit 2, a one-line message, no file written.
check "unknown flag" expect_exit 2 --bogus
check "bad size" expect_exit 2 --headless --size 0x10 --screenshot "$work/bad1.png"
check "bad camera" expect_exit 2 --headless --camera 1,2,3 --screenshot "$work/bad2.png"
check "missing heightmap" expect_exit 2 --headless --backend "$backend" --heightmap "$work/none.png" --screenshot "$work/bad3.png"
check "missing config" expect_exit 2 --headless --config "$work/none.json" --screenshot "$work/bad4.png"
check "bad set key" expect_exit 2 --headless --set water.gird=3 --screenshot "$work/bad5.png"
check "bad set value" expect_exit 2 --headless --set water.grid=0 --screenshot "$work/bad6.png"
check "screenshot into missing folder" expect_exit 2 --headless --screenshot "$work/nofolder/x.png"
check "screenshot is a directory" expect_exit 2 --headless --screenshot "$work"
check "screenshot not png" expect_exit 2 --headless --screenshot "$work/x.jpg"
echo '{"water": {"grid": ' >"$work/broken.json"
check "broken json" expect_exit 2 --headless --config "$work/broken.json" --screenshot "$work/bad7.png"
check "one-line message names the key" grep -q "water.gird" <("${tool_env[@]}" "$demo" --headless --set water.gird=3 2>&1)
check "no partial files" test -z "$(ls "$work" | grep bad)"

# --print-config fed back with --config renders the same image.
check "print-config" expect_exit 0 --print-config --set water.grid=64 --set camera.yaw=50
cp "$work/out.txt" "$work/printed.json"
check "render from flags" expect_exit 0 --headless --backend "$backend" --size 96x72 --set water.grid=64 \
    --set camera.yaw=50 --screenshot "$work/a.png"
check "render from printed config" expect_exit 0 --headless --backend "$backend" --size 96x72 \
    --config "$work/printed.json" --screenshot "$work/b.png"
check "same image" cmp -s "$work/a.png" "$work/b.png"

# A camera path plays back.
printf '# t x y z yaw pitch\n0 -3 3 -3 45 -10\n1 -2 3 -2 50 -12\n' >"$work/path.txt"
check "camera path" expect_exit 0 --headless --backend "$backend" --size 64x48 --frames 5 --path "$work/path.txt" \
    --screenshot "$work/path.png"
printf '0 1 2\n' >"$work/badpath.txt"
check "bad camera path" expect_exit 2 --headless --path "$work/badpath.txt" --screenshot "$work/badp.png"

# The generated assets reproduce the procedural default scene when loaded as files (at the
# island's pose: a heightmap file is otherwise framed whole).
assets_tool="$(dirname "$demo")/terrain-make-assets"
if [[ -x $assets_tool ]]; then
    mkdir -p "$work/assets"
    check "make assets" "$assets_tool" "$work/assets"
    check "render procedural" expect_exit 0 --headless --backend "$backend" --size 96x72 --screenshot "$work/p.png"
    for layer in sand grass rock snow; do
        check "layer map $layer written" test -s "$work/assets/layer-$layer.png"
    done
    check "render with the written layer maps" expect_exit 0 --headless --backend "$backend" \
        --size 96x72 --set "terrain.layerMapFolder=$work/assets" --screenshot "$work/lm.png"
    check "the written layer maps are the procedural ones" python3 -c "
import subprocess
out = subprocess.run(['compare', '-metric', 'AE', '$work/p.png', '$work/lm.png', 'null:'],
                     capture_output=True, text=True).stderr
assert float(out.split()[0]) == 0, out
"
    check "render from assets" expect_exit 0 --headless --backend "$backend" --size 96x72 \
        --heightmap "$work/assets/island-heightmap.png" --camera -3,3,-3,45,-10 \
        --screenshot "$work/f.png"
    check "assets reproduce the default island" python3 -c "
import subprocess
out = subprocess.run(['compare', '-metric', 'AE', '-fuzz', '3%', '$work/p.png', '$work/f.png', 'null:'],
                     capture_output=True, text=True).stderr
assert float(out.split()[0]) < 96 * 72 * 0.01, out
"
fi

# A DEM from terrain-make-dem: georeferenced, metres, the sea as nodata, framed and rendered.
dem_tool="$(dirname "$demo")/terrain-make-dem"
if [[ -x $dem_tool ]]; then
    check "make dem" "$dem_tool" "$work/dem.tif" --size 129 --pixel 30 --relief 800 --nodata-below 0
    check "render dem" expect_exit 0 --headless --backend "$backend" --size 96x72 \
        --heightmap "$work/dem.tif" --screenshot "$work/dem.png" --stats
    check "dem stats" python3 -c "
import json
t = json.loads(open('$work/out.txt').read())['terrain']
assert t['georeferenced'] and t['epsg'] == 32632, t
assert t['spacing'] == [30, 30] and t['extent'] == [3840, 3840], t
assert abs(t['height_range'][1] - 800) < 1e-3 and t['height_range'][0] >= 0, t
assert t['hole_samples'] > 0, t
"
    check "dem print-config is fitted" expect_exit 0 --print-config --heightmap "$work/dem.tif"
    check "dem sea level and scale" python3 -c "
import json
c = json.loads(open('$work/out.txt').read())
assert c['water']['level'] == 0 and c['camera']['farPlane'] > 1000, c['camera']
"
    check "make dem refuses a bad pixel" test "$("$dem_tool" "$work/bad.tif" --pixel -1 2>/dev/null; echo $?)" = 2
    check "no partial dem" test ! -e "$work/bad.tif"
    check "make dem refuses a bad type" test "$("$dem_tool" "$work/bad.tif" --type int8 2>/dev/null; echo $?)" = 2
    check "make dem refuses a relief int16 cannot hold" \
        test "$("$dem_tool" "$work/bad.tif" --type int16 --relief 40000 2>/dev/null; echo $?)" = 2
    check "no partial int16 dem" test ! -e "$work/bad.tif"
    # Whole metres in Int16 (SRTM's type), 256^2 tiles and an overview, with the progress bar.
    "$dem_tool" "$work/dem16.tif" --size 600 --relief 900 --type int16 --nodata-below 0 \
        --progress >/dev/null 2>"$work/progress.txt"
    check "make int16 dem" test $? -eq 0
    check "make dem draws its progress" grep -q "100% overviews" "$work/progress.txt"
    check "int16 dem is tiled with overviews" python3 -c "
import json, subprocess
info = json.loads(subprocess.run(['gdalinfo', '-json', '-stats', '$work/dem16.tif'],
                                 capture_output=True, text=True, check=True).stdout)
band = info['bands'][0]
assert band['type'] == 'Int16' and band['block'] == [256, 256], band
assert band['noDataValue'] == -32768 and len(band['overviews']) == 1, band
assert band['maximum'] == 900 and band['minimum'] >= 0, band
"
    # The same DEM streamed in 64-quad tiles: levels 0..4, the screenshot waits for its tiles.
    check "render streamed dem" expect_exit 0 --headless --backend "$backend" --size 96x72 \
        --heightmap "$work/dem16.tif" --set terrain.streaming.enabled=true \
        --set terrain.streaming.tileSize=64 --camera=-8000,1500,0,0,-20 \
        --screenshot "$work/streamed.png" --stats
    check "streamed dem stats" python3 -c "
import json
s = json.loads(open('$work/out.txt').read())
t = s['streaming']
assert t['samples'] == [600, 600] and t['levels'] == 5, t
assert t['loaded'] > 0 and t['uploaded'] > 5 and t['failed'] == 0, t
assert t['gpu_bytes'] > 0 and t['cpu_bytes'] > 0, t
assert s['terrain']['extent'] == [17970, 17970], s['terrain']
"
fi

# A window under a virtual X server, as the gl-glfw tests run: --frames N --stats renders N
# frames, prints the same JSON as headless and exits, so the window path can be timed. Skipped
# (not failed) where xvfb-run is missing or the library has no GLFW, like the window tests.
if ! command -v xvfb-run >/dev/null; then
    echo "SKIP: window --frames --stats (xvfb-run is missing)"
else
    # -noreset: Xvfb would otherwise reset when the last client disconnects.
    timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${tool_env[@]}" "$demo" --frames 3 --stats \
        --size 160x120 >"$work/out.txt" 2>"$work/err.txt"
    window_rc=$?
    if [[ $window_rc -eq 2 ]] && grep -q "built without GLFW" "$work/err.txt"; then
        echo "SKIP: window --frames --stats (libterrain was built without GLFW)"
    else
        [[ $window_rc -eq 0 ]] || echo "  window: exit $window_rc; stderr: $(cat "$work/err.txt")"
        check "window frames and stats" test "$window_rc" -eq 0
        check "window stats are JSON" python3 -c "
import json
s = json.loads(open('$work/out.txt').read())
assert s['frames'] == 3 and s['backend'] == 'glfw' and s['median_ms'] > 0 and s['triangles'] > 0, s
assert 'renderer' in s and s['terrain']['width'] > 0, s
"
    fi
fi

# Both spellings of a value: --opt=value and --opt value.
check "option=value" expect_exit 0 --headless --backend="$backend" --size=64x48 --frames=2 \
    --camera=-3,3,-3,45,-10 --set=water.grid=64 --screenshot="$work/eq.png"
check "option value" expect_exit 0 --headless --backend "$backend" --size 64x48 --frames 2 \
    --camera -3,3,-3,45,-10 --set water.grid=64 --screenshot "$work/sp.png"
check "same image either way" cmp -s "$work/eq.png" "$work/sp.png"
check "unknown option named" grep -q "unknown option '--bogus'" <("${tool_env[@]}" "$demo" --bogus 2>&1)

check "help" expect_exit 0 --help
check "help lists flags" grep -q -- "--print-config" "$work/out.txt"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
