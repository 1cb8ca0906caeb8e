// The browser half of cesium_check.mjs: a CesiumJS viewer over the exported tiles, driven from
// node through window.check. Everything it loads comes from the check's own server: no Ion, no
// imagery, no geocoder; whatever goes wrong lands in check.errors, which node reads.
/* global Cesium */
'use strict';

const errors = [];
const warnings = [];
const fail = (message) => errors.push(message);
window.addEventListener('error', (e) => fail(`page error: ${e.message} (${e.filename}:${e.lineno})`));
window.addEventListener('unhandledrejection', (e) =>
    fail(`unhandled rejection: ${(e.reason && e.reason.stack) || e.reason}`));

let viewer = null;
let tileset = null;
let terrain = null;
let frame = 0;
let footprint = null; // ENU frame at the data's centre and the tileset's ground rectangle in it
const tilesetEvents = { allTilesLoaded: 0, tileLoad: 0 };
const heights = {};

// Corners (east, north metres in `enu`) of the tileset root's ground rectangle: a box's two
// horizontal half axes, or a region's rectangle, whichever the root has.
function rootRectangle(root, enu) {
    const toLocal = Cesium.Matrix4.inverseTransformation(enu, new Cesium.Matrix4());
    const local = (p) => Cesium.Matrix4.multiplyByPoint(toLocal, p, new Cesium.Cartesian3());
    const volume = root.boundingVolume;
    let corners = [];
    if (volume.rectangle) {
        const r = volume.rectangle;
        corners = [[r.west, r.south], [r.east, r.south], [r.east, r.north], [r.west, r.north]]
            .map(([lon, lat]) => local(Cesium.Cartesian3.fromRadians(lon, lat, 0)));
    } else {
        const box = volume.boundingVolume;
        const u = Cesium.Matrix3.getColumn(box.halfAxes, 0, new Cesium.Cartesian3());
        const v = Cesium.Matrix3.getColumn(box.halfAxes, 1, new Cesium.Cartesian3());
        const w = Cesium.Matrix3.getColumn(box.halfAxes, 2, new Cesium.Cartesian3());
        // The two axes that lie flattest in the local frame span the ground.
        const axes = [u, v, w].map((a) => ({ a, up: Math.abs(local(Cesium.Cartesian3.add(
            box.center, a, new Cesium.Cartesian3())).z - local(box.center).z) }))
            .sort((p, q) => p.up - q.up).map((p) => p.a);
        for (const [s, t] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
            const p = Cesium.Cartesian3.clone(box.center);
            Cesium.Cartesian3.add(p, Cesium.Cartesian3.multiplyByScalar(axes[0], s, new Cesium.Cartesian3()), p);
            Cesium.Cartesian3.add(p, Cesium.Cartesian3.multiplyByScalar(axes[1], t, new Cesium.Cartesian3()), p);
            corners.push(local(p));
        }
    }
    const xs = corners.map((c) => c.x);
    const ys = corners.map((c) => c.y);
    return { west: Math.min(...xs), east: Math.max(...xs), south: Math.min(...ys), north: Math.max(...ys) };
}

function enuToCartesian(x, y) {
    return Cesium.Matrix4.multiplyByPoint(footprint.enu, new Cesium.Cartesian3(x, y, 0), new Cesium.Cartesian3());
}

// A clipping polygon over part [x0, x1] of the footprint's east-west extent (all of north-south).
function halfPolygon(x0, x1) {
    const r = footprint.rect;
    const margin = 0.05 * (r.north - r.south);
    const positions = [[x0, r.south - margin], [x1, r.south - margin], [x1, r.north + margin], [x0, r.north + margin]]
        .map(([x, y]) => enuToCartesian(x, y));
    return new Cesium.ClippingPolygonCollection({ polygons: [new Cesium.ClippingPolygon({ positions })] });
}

// Points on a grid over the middle of the footprint, where the two sources are compared.
function samplePoints() {
    const r = footprint.rect;
    const points = [];
    const n = 9;
    for (let i = 0; i < n; ++i) {
        for (let j = 0; j < n; ++j) {
            const x = r.west + (r.east - r.west) * (0.1 + 0.8 * i / (n - 1));
            const y = r.south + (r.north - r.south) * (0.1 + 0.8 * j / (n - 1));
            points.push(Cesium.Cartographic.fromCartesian(enuToCartesian(x, y)));
        }
    }
    return points;
}

window.check = {
    errors,
    warnings,

    async setup(options) {
        Cesium.Ion.defaultAccessToken = '';
        terrain = await Cesium.CesiumTerrainProvider.fromUrl(options.terrainUrl, {
            requestVertexNormals: true, requestWaterMask: true, requestMetadata: true,
        });
        terrain.errorEvent.addEventListener((e) =>
            fail(`terrain provider errorEvent: ${e.message} (level ${e.level}, x ${e.x}, y ${e.y})`));
        viewer = new Cesium.Viewer('view', {
            baseLayer: false, terrainProvider: terrain,
            geocoder: false, baseLayerPicker: false, timeline: false, animation: false,
            homeButton: false, sceneModePicker: false, navigationHelpButton: false,
            fullscreenButton: false, infoBox: false, selectionIndicator: false,
            projectionPicker: false, vrButton: false, skyBox: false, skyAtmosphere: false,
            showRenderLoopErrors: false, shouldAnimate: false,
            // SwiftShader renders on the CPU: no multisampling, no FXAA, or frames take seconds.
            msaaSamples: 1,
            contextOptions: { webgl: { preserveDrawingBuffer: true } },
        });
        const scene = viewer.scene;
        scene.renderError.addEventListener((_, e) => fail(`render error: ${(e && e.stack) || e}`));
        scene.postRender.addEventListener(() => ++frame);
        scene.backgroundColor = Cesium.Color.fromCssColorString('#101828');
        scene.fog.enabled = false;
        scene.postProcessStages.fxaa.enabled = false;
        // A plain, lit globe: the relief shows through the vertex normals alone.
        scene.globe.baseColor = Cesium.Color.fromCssColorString('#c9bfa5');
        scene.globe.enableLighting = true;
        scene.globe.showGroundAtmosphere = false;
        scene.globe.maximumScreenSpaceError = options.terrainSse;

        tileset = await Cesium.Cesium3DTileset.fromUrl(options.tilesetUrl, {
            maximumScreenSpaceError: options.tilesSse,
        });
        tileset.tileFailed.addEventListener((e) => fail(`tileset tileFailed: ${e.url}: ${e.message}`));
        tileset.allTilesLoaded.addEventListener(() => ++tilesetEvents.allTilesLoaded);
        tileset.tileLoad.addEventListener(() => ++tilesetEvents.tileLoad);
        scene.primitives.add(tileset);

        const sphere = tileset.boundingSphere;
        let centre = Cesium.Cartographic.fromCartesian(sphere.center);
        if (options.longitude !== undefined) {
            centre = Cesium.Cartographic.fromDegrees(options.longitude, options.latitude, centre.height);
        }
        const target = Cesium.Cartographic.toCartesian(centre);
        const enu = Cesium.Transforms.eastNorthUpToFixedFrame(target);
        footprint = { enu, rect: rootRectangle(tileset.root, enu) };

        // Light from the north-west, low, so that slopes shade clearly (and never night).
        const from = Cesium.Matrix4.multiplyByPointAsVector(enu, new Cesium.Cartesian3(1, -1, -0.8), new Cesium.Cartesian3());
        scene.light = new Cesium.DirectionalLight({ direction: Cesium.Cartesian3.normalize(from, from) });

        // From the south, looking down at 35 degrees at the centre, where the tiles of every
        // level meet.
        viewer.camera.lookAt(target, new Cesium.HeadingPitchRange(0, Cesium.Math.toRadians(-35), sphere.radius * options.range));
        viewer.camera.lookAtTransform(Cesium.Matrix4.IDENTITY);
        return {
            longitude: Cesium.Math.toDegrees(centre.longitude),
            latitude: Cesium.Math.toDegrees(centre.latitude),
            height: centre.height,
            radius: sphere.radius,
            fovy: viewer.camera.frustum.fovy,
            drawingBufferHeight: scene.drawingBufferHeight,
            footprint: footprint.rect,
            webgl2: scene.context.webgl2,
            hasVertexNormals: terrain.hasVertexNormals,
            hasWaterMask: terrain.hasWaterMask,
            hasMetadata: terrain.hasMetadata,
        };
    },

    status() {
        return {
            frame,
            globeTilesLoaded: viewer.scene.globe.tilesLoaded,
            tilesetTilesLoaded: tileset.tilesLoaded,
            tilesetEvents,
            errorCount: errors.length,
        };
    },

    // 'terrain': the globe alone; 'tiles': the tileset alone; 'split': the globe clipped away
    // over the west half of the data and the tileset over the east half, so that each shows on
    // its own side and the seam shows whether they agree; 'both': everything, unclipped.
    view(name) {
        const scene = viewer.scene;
        scene.globe.show = name !== 'tiles';
        tileset.show = name !== 'terrain';
        const split = name === 'split' && scene.context.webgl2;
        const r = footprint.rect;
        const pad = r.east - r.west;
        scene.globe.clippingPolygons = split ? halfPolygon(r.west, 0) : undefined;
        tileset.clippingPolygons = split ? halfPolygon(0, r.east + pad) : undefined;
        return split || name !== 'split';
    },

    // Heights of what is shown now at the sample points: the globe's from its loaded terrain
    // tiles, the tileset's by sampling the scene (with the globe hidden).
    sampleHeights(source) {
        const points = samplePoints();
        heights[source] = points.map((c) => source === 'terrain'
            ? viewer.scene.globe.getHeight(c) : viewer.scene.sampleHeight(c));
        return heights[source].filter((h) => h !== undefined).length;
    },

    // Where the tileset has water, sampling it finds the water surface (its lowest height, flat)
    // above the terrain's sea floor: such points are counted apart, not compared.
    compareHeights() {
        const t = heights.terrain || [];
        const s = heights.tiles || [];
        const surface = Math.min(...s.filter((h) => h !== undefined));
        const diffs = [];
        let water = 0;
        for (let i = 0; i < t.length; ++i) {
            if (t[i] === undefined || s[i] === undefined) {
                continue;
            }
            if (s[i] - surface < 0.5 && t[i] < s[i] - 0.5) {
                ++water;
            } else {
                diffs.push(Math.abs(t[i] - s[i]));
            }
        }
        diffs.sort((a, b) => a - b);
        const defined = t.filter((h) => h !== undefined);
        const at = (q) => diffs.length ? diffs[Math.min(diffs.length - 1, Math.floor(q * diffs.length))] : NaN;
        return {
            points: t.length, compared: diffs.length, water, waterSurface: surface,
            terrainMin: Math.min(...defined), terrainMax: Math.max(...defined),
            median: at(0.5), p90: at(0.9), max: diffs.length ? diffs[diffs.length - 1] : NaN,
        };
    },

    // Statistics of a PNG (base64): luminance mean and standard deviation, the share of the most
    // common colour (4 bits a channel); with `other`, the share of pixels that differ from it by
    // more than 24 in some channel.
    async imageStats(png, other) {
        const pixels = async (b64) => {
            const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
            const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
            const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
            const context = canvas.getContext('2d');
            context.drawImage(bitmap, 0, 0);
            return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
        };
        const a = await pixels(png);
        const b = other ? await pixels(other) : null;
        const n = a.length / 4;
        let sum = 0;
        let sum2 = 0;
        let differing = 0;
        const histogram = new Map();
        for (let i = 0; i < a.length; i += 4) {
            const y = 0.2126 * a[i] + 0.7152 * a[i + 1] + 0.0722 * a[i + 2];
            sum += y;
            sum2 += y * y;
            const key = ((a[i] >> 4) << 8) | ((a[i + 1] >> 4) << 4) | (a[i + 2] >> 4);
            histogram.set(key, (histogram.get(key) || 0) + 1);
            if (b && Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]),
                Math.abs(a[i + 2] - b[i + 2])) > 24) {
                ++differing;
            }
        }
        const mean = sum / n;
        return {
            pixels: n,
            mean,
            stddev: Math.sqrt(Math.max(0, sum2 / n - mean * mean)),
            dominantShare: Math.max(...histogram.values()) / n,
            differingShare: b ? differing / n : undefined,
        };
    },
};

// Cesium reports some problems only on the console; node sees errors there too, warnings are
// kept for the summary.
const warn = console.warn.bind(console);
console.warn = (...args) => { warnings.push(args.join(' ')); warn(...args); };
