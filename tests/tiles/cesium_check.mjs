// Loads terrain-export's tiles in real CesiumJS (headless Chromium through puppeteer-core) and
// fails unless every tile loads cleanly and both the terrain and the tileset show on screen.
//
// Usage: node cesium_check.mjs --terrain QM_DIR --tileset 3DTILES_DIR --out DIR
//        [--chromium PATH] [--node-dir DIR] [--lonlat LON,LAT] [--expect-water] [--timeout S]
//        [--min-deep-terrain N] [--min-deep-tiles N] [--range K] [--height-tolerance M]
// --node-dir (or CESIUM_CHECK_NODE_DIR) holds node_modules with cesium and puppeteer-core.
//
// One local server (127.0.0.1, a free port) serves the CesiumJS build, the page and both tile
// folders, and logs every request; the browser may reach nothing else (request interception
// aborts and fails anything for another host, and the host resolver knows no other name). The
// view is rendered three times once everything has loaded: the globe alone, the tileset alone,
// and split (globe on the east half, tileset on the west), each written to DIR as a PNG.
// Fails on: a request the server cannot answer (a tile the index promises but that is not on
// disk), the terrain provider's errorEvent, the tileset's tileFailed, a page or console error, a
// request for another host, an image with next to no content, a tileset that changes nothing on
// screen, too few tiles requested below level 0, heights of the two exports that disagree.
// Exit status: 0 pass, 1 a check failed, 2 usage.
import { createRequire } from 'node:module';
import { existsSync, readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startTileServer } from './tile_server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));

function usage(message) {
    console.error(`cesium_check: ${message}`);
    console.error('usage: node cesium_check.mjs --terrain QM_DIR --tileset 3DTILES_DIR --out DIR [options]');
    process.exit(2);
}

const options = {
    chromium: process.env.CHROMIUM || 'chromium',
    nodeDir: process.env.CESIUM_CHECK_NODE_DIR || '',
    terrain: '', tileset: '', out: '',
    timeout: 300, minDeepTerrain: 8, minDeepTiles: 4, range: 0.7,
    heightTolerance: 15, tilesSse: 2, terrainSse: 2, expectWater: false,
    longitude: undefined, latitude: undefined, width: 960, height: 600,
};
const numeric = { '--timeout': 'timeout', '--min-deep-terrain': 'minDeepTerrain',
    '--min-deep-tiles': 'minDeepTiles', '--range': 'range', '--height-tolerance': 'heightTolerance',
    '--tiles-sse': 'tilesSse', '--terrain-sse': 'terrainSse' };
const paths = { '--chromium': 'chromium', '--node-dir': 'nodeDir', '--terrain': 'terrain',
    '--tileset': 'tileset', '--out': 'out' };
for (let i = 2; i < process.argv.length; ++i) {
    const flag = process.argv[i];
    const value = () => (++i < process.argv.length ? process.argv[i] : usage(`${flag} needs a value`));
    if (flag === '--expect-water') {
        options.expectWater = true;
    } else if (flag === '--lonlat') {
        const parts = value().split(',').map(Number);
        if (parts.length !== 2 || parts.some((p) => !Number.isFinite(p))) {
            usage('--lonlat takes LON,LAT in degrees');
        }
        [options.longitude, options.latitude] = parts;
    } else if (numeric[flag]) {
        options[numeric[flag]] = Number(value());
        if (!Number.isFinite(options[numeric[flag]])) {
            usage(`${flag} takes a number`);
        }
    } else if (paths[flag]) {
        options[paths[flag]] = value();
    } else {
        usage(`unknown argument '${flag}'`);
    }
}
if (!options.terrain || !options.tileset || !options.out) {
    usage('--terrain, --tileset and --out are required');
}
for (const [what, file] of [['terrain', path.join(options.terrain, 'layer.json')],
    ['tileset', path.join(options.tileset, 'tileset.json')]]) {
    if (!existsSync(file)) {
        usage(`--${what}: '${file}' does not exist`);
    }
}

const require = createRequire(options.nodeDir ? path.join(path.resolve(options.nodeDir), 'node_modules', 'x.js')
    : import.meta.url);
const puppeteer = require('puppeteer-core');
const cesiumDir = path.join(path.dirname(require.resolve('cesium/package.json')), 'Build', 'Cesium');

const failures = [];
const fail = (message) => failures.push(message);

// --- the server -------------------------------------------------------------------------------

const { origin, server, counts, close: closeServer } = await startTileServer({
    cesiumDir, terrainDir: path.resolve(options.terrain), tilesetDir: path.resolve(options.tileset),
    pageDir: here, fail,
});

// --- the browser ------------------------------------------------------------------------------

const started = Date.now();
const deadline = started + options.timeout * 1000;
const seconds = (ms) => (ms / 1000).toFixed(1);
let browser = null;

async function finish(code) {
    if (browser) await browser.close().catch(() => {});
    closeServer();
    process.exit(code);
}

function report() {
    console.log(`cesium_check: ${server.requests} requests to ${origin}`);
    for (const [kind, byLevel] of [...counts].sort()) {
        const levels = [...byLevel].sort((a, b) => (a[0] ?? -1) - (b[0] ?? -1));
        const total = levels.reduce((s, [, n]) => s + n, 0);
        const detail = levels[0][0] === null ? '' : `  by level: ${levels.map(([l, n]) => `${l}:${n}`).join(' ')}`;
        console.log(`  ${kind.padEnd(12)} ${String(total).padStart(5)}${detail}`);
    }
}

async function bail(message) {
    fail(message);
    report();
    printFailures();
    await finish(1);
}

// The failures, the first 40 of them (one missing tile tends to fail in several ways at once).
function printFailures() {
    const shown = failures.slice(0, 40);
    const more = failures.length > shown.length ? `\n  ... and ${failures.length - shown.length} more` : '';
    console.error(`cesium_check: FAILED (${failures.length} problems)\n  ${shown.join('\n  ')}${more}`);
}

// Anything thrown on the way (the browser gone, a protocol timeout) fails the check with its
// message instead of a bare stack.
process.on('uncaughtException', (e) => bail(`${e.message}`));
process.on('unhandledRejection', (e) => bail(`${(e && e.message) || e}`));

const chromiumArgs = [
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--enable-webgl', '--no-sandbox', '--disable-gpu-sandbox',
    `--window-size=${options.width},${options.height}`,
    // Nothing but the local server: no name resolves, and none of Chromium's own traffic.
    '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1', '--disable-component-update',
    '--disable-domain-reliability', '--no-pings', '--disable-features=OptimizationHints,MediaRouter,Translate',
];
try {
    browser = await puppeteer.launch({
        executablePath: options.chromium, headless: true, args: chromiumArgs,
        defaultViewport: { width: options.width, height: options.height },
        protocolTimeout: options.timeout * 1000,
    });
} catch (e) {
    await bail(`cannot start ${options.chromium}: ${e.message}`);
}
const version = await browser.version();
const tab = await browser.newPage();
await tab.setRequestInterception(true);
tab.on('request', (request) => {
    const url = new URL(request.url());
    if (url.protocol === 'data:' || url.protocol === 'blob:' || url.origin === origin) {
        request.continue();
    } else {
        fail(`request for another host: ${request.url()}`);
        request.abort('blockedbyclient');
    }
});
tab.on('requestfailed', (request) => {
    if (new URL(request.url()).origin === origin) {
        fail(`request failed: ${request.url()}: ${request.failure()?.errorText}`);
    }
});
tab.on('response', (response) => {
    if (response.status() >= 400) fail(`HTTP ${response.status()} for ${response.url()}`);
});
tab.on('pageerror', (error) => fail(`page error: ${error.message}`));
tab.on('console', (message) => {
    if (message.type() === 'error') {
        fail(`console error: ${message.text()}`);
    }
});

await tab.goto(`${origin}/`, { waitUntil: 'load', timeout: options.timeout * 1000 }).catch((e) => bail(`page: ${e.message}`));
let setup;
try {
    setup = await tab.evaluate((o) => window.check.setup(o), {
        terrainUrl: '/terrain/', tilesetUrl: '/tiles/tileset.json', range: options.range,
        tilesSse: options.tilesSse, terrainSse: options.terrainSse,
        longitude: options.longitude, latitude: options.latitude,
    });
} catch (e) {
    await bail(`setting up the viewer failed: ${e.message}`);
}

// Waits until the globe and the tileset say all is loaded, the server has been idle for a while
// and frames have been drawn since: a few such polls in a row.
async function settle(what) {
    const t0 = Date.now();
    let calm = 0;
    let last = null;
    while (Date.now() < deadline) {
        last = await tab.evaluate(() => window.check.status());
        const idle = server.inFlight === 0 && Date.now() - server.lastActivity > 1500;
        calm = last.globeTilesLoaded && last.tilesetTilesLoaded && idle ? calm + 1 : 0;
        if (calm >= 4) {
            const before = last.frame;
            while ((await tab.evaluate(() => window.check.status())).frame < before + 3) {
                if (Date.now() > deadline) return bail(`${what}: CesiumJS stopped drawing frames`);
                await new Promise((r) => setTimeout(r, 50));
            }
            return (Date.now() - t0) / 1000;
        }
        await new Promise((r) => setTimeout(r, 250));
    }
    return bail(`${what}: not loaded after ${options.timeout} s (globe tilesLoaded ${last?.globeTilesLoaded}, `
        + `tileset tilesLoaded ${last?.tilesetTilesLoaded}, ${server.inFlight} requests in flight)`);
}

mkdirSync(options.out, { recursive: true });
async function shoot(view) {
    const applied = await tab.evaluate((v) => window.check.view(v), view);
    const took = await settle(`view '${view}'`);
    const png = await tab.screenshot({ type: 'png' });
    const file = path.join(options.out, `cesium-${view}.png`);
    writeFileSync(file, png);
    return { file, png: png.toString('base64'), took, applied };
}

const framesBefore = (await tab.evaluate(() => window.check.status())).frame;
const loadSeconds = await settle('initial load');
const framesLoaded = (await tab.evaluate(() => window.check.status())).frame - framesBefore;
const shots = {};
shots.terrain = await shoot('terrain');
const terrainSamples = await tab.evaluate(() => window.check.sampleHeights('terrain'));
shots.tiles = await shoot('tiles');
const tileSamples = await tab.evaluate(() => window.check.sampleHeights('tiles'));
shots.split = await shoot('split');
const stats = {
    terrain: await tab.evaluate((a) => window.check.imageStats(a), shots.terrain.png),
    tiles: await tab.evaluate((a, b) => window.check.imageStats(a, b), shots.tiles.png, shots.terrain.png),
    split: await tab.evaluate((a, b) => window.check.imageStats(a, b), shots.split.png, shots.terrain.png),
};
const heights = await tab.evaluate(() => window.check.compareHeights());
const page_ = await tab.evaluate(() => ({ errors: window.check.errors, warnings: window.check.warnings,
    status: window.check.status() }));

// --- the verdict ------------------------------------------------------------------------------

for (const e of page_.errors) fail(e);
const total = (kind, deep) => [...(counts.get(kind) || new Map())]
    .filter(([level]) => !deep || level > 0).reduce((s, [, n]) => s + n, 0);
const deepest = (kind) => Math.max(-1, ...[...(counts.get(kind) || new Map()).keys()]);
const tilesetJson = JSON.parse(readFileSync(path.join(options.tileset, 'tileset.json'), 'utf8'));
const layerJson = JSON.parse(readFileSync(path.join(options.terrain, 'layer.json'), 'utf8'));
const implicit = tilesetJson.root?.implicitTiling;
const tileLevels = implicit ? implicit.availableLevels : undefined;

if (!implicit) fail('tileset.json: the root has no implicitTiling');
if (total('terrain', true) < options.minDeepTerrain) {
    fail(`only ${total('terrain', true)} terrain tiles requested below level 0 (at least ${options.minDeepTerrain} wanted)`);
}
if (total('tile', true) < options.minDeepTiles) {
    fail(`only ${total('tile', true)} 3D Tiles tiles requested below level 0 (at least ${options.minDeepTiles} wanted)`);
}
if (tileLevels !== undefined && deepest('tile') < tileLevels - 1) {
    fail(`the deepest 3D Tiles level requested is ${deepest('tile')}, the tileset has ${tileLevels} levels: fly closer`);
}
if (total('subtree') === 0) fail('no subtree was requested');
for (const [name, has] of [['octvertexnormals', setup.hasVertexNormals], ['metadata', setup.hasMetadata],
    ...(options.expectWater ? [['watermask', setup.hasWaterMask]] : [])]) {
    if (!has) fail(`CesiumTerrainProvider does not use the ${name} extension (layer.json extensions: ${JSON.stringify(layerJson.extensions)})`);
}
if (options.expectWater && total('water') === 0) fail('no water tile was requested from the 3D tileset');
const blank = (s) => s.stddev < 4 || s.dominantShare > 0.97;
if (blank(stats.terrain)) fail(`the terrain alone renders next to nothing (${JSON.stringify(stats.terrain)})`);
if (blank(stats.tiles) || stats.tiles.differingShare < 0.05) {
    fail(`the tileset alone renders next to nothing (${JSON.stringify(stats.tiles)})`);
}
if (!shots.split.applied) fail('the split view could not clip (no WebGL 2)');
if (blank(stats.split) || stats.split.differingShare < 0.02) {
    fail(`the split view differs from the terrain alone in too few pixels (${JSON.stringify(stats.split)})`);
}
// The tileset's own geometricError is the error of drawing none of it: a viewer with CesiumJS's
// default maximumScreenSpaceError (16) drops the whole tileset farther away than this.
const dropDistance = tilesetJson.geometricError * setup.drawingBufferHeight / (16 * 2 * Math.tan(setup.fovy / 2));
if (!(dropDistance >= setup.radius)) {
    fail(`tileset.json geometricError ${tilesetJson.geometricError} m: with CesiumJS's default `
        + `maximumScreenSpaceError (16) a ${options.width}x${options.height} view draws nothing of the tileset from `
        + `farther than ${dropDistance.toFixed(0)} m, less than its bounding radius ${setup.radius.toFixed(0)} m, so `
        + 'the whole of it is never on screen (not drawing it at all should cost about its height range or size)');
}
if (heights.compared + heights.water < heights.points / 2 || heights.compared < heights.points / 4) {
    fail(`heights: only ${heights.compared} of ${heights.points} points have both a terrain and a tileset height `
        + `(terrain ${terrainSamples}, tileset ${tileSamples}, ${heights.water} under water): are they in the same place?`);
} else if (!(heights.median <= options.heightTolerance)) {
    fail(`heights: terrain and tileset differ by ${heights.median} m (median; tolerance ${options.heightTolerance} m)`);
}
if (!(heights.terrainMax - heights.terrainMin >= 1)) fail('heights: the terrain is flat where the data is');

report();
const num = (x, digits) => (typeof x === 'number' && Number.isFinite(x) ? x.toFixed(digits) : 'n/a');
const fmt = (s) => `luminance mean ${s.mean.toFixed(1)} stddev ${s.stddev.toFixed(1)}, commonest colour `
    + `${(100 * s.dominantShare).toFixed(1)}%${s.differingShare === undefined ? ''
        : `, ${(100 * s.differingShare).toFixed(1)}% of pixels differ from the terrain alone`}`;
console.log(`  browser ${version}, CesiumJS ${require('cesium/package.json').version}, WebGL 2: ${setup.webgl2}`);
console.log(`  camera on lon ${setup.longitude.toFixed(5)} lat ${setup.latitude.toFixed(5)}, `
    + `tileset radius ${setup.radius.toFixed(0)} m, dropped beyond ${dropDistance.toFixed(0)} m at SSE 16; tileset levels ${tileLevels}, layer.json maxzoom ${layerJson.maxzoom}`);
console.log(`  loaded in ${loadSeconds.toFixed(1)} s (${framesLoaded} frames); deepest requested: terrain ${deepest('terrain')}, `
    + `3D Tiles ${deepest('tile')}; tileset allTilesLoaded ${page_.status.tilesetEvents.allTilesLoaded}x`);
console.log(`  heights at ${heights.compared}/${heights.points} points (${heights.water} more under the tileset's `
    + `water at ${num(heights.waterSurface, 1)} m): terrain ${num(heights.terrainMin, 0)}..`
    + `${num(heights.terrainMax, 0)} m, |terrain - tileset| median ${num(heights.median, 2)} m, `
    + `p90 ${num(heights.p90, 2)} m, max ${num(heights.max, 2)} m`);
for (const view of ['terrain', 'tiles', 'split']) {
    console.log(`  ${shots[view].file}: ${fmt(stats[view])}`);
}
for (const w of page_.warnings) console.log(`  warning: ${w}`);
if (server.other.length) console.log(`  other requests: ${server.other.join(' ')}`);
console.log(`  quantized-mesh Accept: ${[...server.terrainAccept].join(' | ')}`);
console.log(`  total ${seconds(Date.now() - started)} s`);
if (failures.length) {
    printFailures();
    await finish(1);
}
console.log('cesium_check: passed');
await finish(0);
