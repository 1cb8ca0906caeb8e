#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ with the project's own headless renderer.
# The reference scene needs the reference engine's assets in ../shared/seed/assets (skipped
# otherwise; those files are never committed, only pictures made from them).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build release terrain-demo terrain-make-dem
cd "$ROOT"
demo=build/release/demo/terrain-demo
out=docs/images
mkdir -p "$out"
shot() { # shot NAME ARGS...
    local name=$1
    shift
    "$demo" --headless --size 800x450 --screenshot "$out/$name.png" "$@"
}
shot default-scene
shot default-scene-side --camera 20,5,-5,140,-15
shot lod-levels --set terrain.island.width=1025 --camera 1,3,1,45,-25 --debug-view lod
shot wireframe --camera -2,6,-2,45,-35 --debug-view wireframe
shot waves --camera -6,1,-6,45,-12 --set 'water.waves=[{"direction":[1,0],"amplitude":0.3},{"direction":[0,1],"amplitude":0.3}]' --time 2.5
shot weather --frames 60 --set weather.enabled=true --set weather.fog.prewarm=true
shot shallow-water --camera -3,2.5,4,10,-30
# Before and after the modern look (docs/picture.md), at the same poses and times.
for look in reference modern; do
    shot look-$look-start --look $look
    shot look-$look-sunward --look $look --camera 0,1,0,135,8 --time 5
    shot look-$look-sea --look $look --camera -6,-0.5,-6,225,2
    shot look-$look-shore --look $look --camera -3,2.5,4,10,-30 --time 2
done
# The layer maps close up on the island's flank (docs/picture.md).
shot layer-maps-on --camera -1,1.4,2.8,25,-12
shot layer-maps-off --camera -1,1.4,2.8,25,-12 --set terrain.layerMaps=false
# Real terrain: a procedural DEM in metres with the sea as nodata, no camera or scale given.
dem=$(mktemp -d)
build/release/demo/terrain-make-dem "$dem/dem.tif" --size 2049 --pixel 30 --relief 1500 --nodata-below 0
shot real-terrain --heightmap "$dem/dem.tif" --set water.enabled=false
shot look-reference-real --look reference --heightmap "$dem/dem.tif" --set water.enabled=false
# A DEM bigger than the in-memory path likes, streamed a tile at a time (docs/streaming.md).
build/release/demo/terrain-make-dem "$dem/big.tif" --size 8193 --type int16 --quiet
"$demo" --headless --size 800x600 --screenshot "$out/streamed-8193.png" \
    --heightmap "$dem/big.tif" --set terrain.streaming.enabled=true
rm -rf "$dem"
seed=../shared/seed/assets
if [[ -f $seed/heightmap.bmp ]]; then
    faces="[\"$seed/skybox/SkyBox1.bmp\",\"$seed/skybox/SkyBox3.bmp\",\"$seed/skybox/SkyBox4.bmp\",\"$seed/skybox/SkyBox4.bmp\",\"$seed/skybox/SkyBox0.bmp\",\"$seed/skybox/SkyBox2.bmp\"]"
    shot reference-scene --frames 10 --set terrain.heightmap=$seed/heightmap.bmp \
        --set terrain.colourTexture=$seed/terrain.bmp --set terrain.detailTexture=$seed/detail.bmp \
        --set water.texture=$seed/water.bmp --set "skybox.faces=$faces"
fi
echo "pictures written to $out"
