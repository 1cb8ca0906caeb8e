// The HTTP side of cesium_check.mjs: one local server for CesiumJS, the page and both tile
// folders, with the Content-Types a tile server sends and CORS open, that logs every request.
import http from 'node:http';
import { statSync, createReadStream, openSync, readSync, closeSync } from 'node:fs';
import path from 'node:path';

const contentTypes = {
    '.json': 'application/json', '.glb': 'model/gltf-binary', '.terrain': 'application/vnd.quantized-mesh',
    '.subtree': 'application/octet-stream', '.js': 'text/javascript', '.mjs': 'text/javascript',
    '.css': 'text/css', '.html': 'text/html', '.png': 'image/png', '.jpg': 'image/jpeg',
    '.svg': 'image/svg+xml', '.wasm': 'application/wasm', '.ktx2': 'image/ktx2', '.xml': 'application/xml',
    '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream',
};
const page = `<!DOCTYPE html>
<html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script>window.CESIUM_BASE_URL = '/cesium/';</script>
<script src="/cesium/Cesium.js"></script>
<link rel="stylesheet" href="/cesium/Widgets/widgets.css">
<style>html, body, #view { margin: 0; width: 100%; height: 100%; overflow: hidden; }</style>
</head><body><div id="view"></div><script src="/check/cesium_page.js"></script></body></html>`;

// What a request is, for the counts: the tile kinds carry their level.
function classify(urlPath) {
    let m;
    if ((m = urlPath.match(/^\/terrain\/(\d+)\/\d+\/\d+\.terrain$/))) return ['terrain', Number(m[1])];
    if ((m = urlPath.match(/^\/tiles\/tiles\/(\d+)\/\d+\/\d+\.glb$/))) return ['tile', Number(m[1])];
    if ((m = urlPath.match(/^\/tiles\/water\/(\d+)\/\d+\/\d+\.glb$/))) return ['water', Number(m[1])];
    if ((m = urlPath.match(/^\/tiles\/subtrees\/(\d+)\/\d+\/\d+\.subtree$/))) return ['subtree', Number(m[1])];
    if (urlPath === '/terrain/layer.json') return ['layer.json', null];
    if (urlPath === '/tiles/tileset.json') return ['tileset.json', null];
    if (urlPath.startsWith('/cesium/')) return ['cesium', null];
    return ['other', null];
}

// The first two bytes of a file (0x1f 0x8b: gzip).
function magic(file) {
    const fd = openSync(file, 'r');
    try {
        const head = Buffer.alloc(2);
        return readSync(fd, head, 0, 2, 0) === 2 ? head : Buffer.alloc(0);
    } finally {
        closeSync(fd);
    }
}

// Serves the CesiumJS build (/cesium/), the terrain (/terrain/), the tileset (/tiles/), the page
// script's folder (/check/) and the page (/) on 127.0.0.1 at a free port. Counts every request by
// kind and level and calls fail() for every one it cannot answer.
export async function startTileServer({ cesiumDir, terrainDir, tilesetDir, pageDir, fail }) {
    const roots = [['/cesium/', cesiumDir], ['/terrain/', terrainDir], ['/tiles/', tilesetDir], ['/check/', pageDir]];
    const counts = new Map(); // kind -> Map(level -> requests)
    const server = { inFlight: 0, lastActivity: Date.now(), requests: 0, terrainAccept: new Set(), other: [] };
    function count(kind, level) {
        if (!counts.has(kind)) counts.set(kind, new Map());
        const byLevel = counts.get(kind);
        byLevel.set(level, (byLevel.get(level) || 0) + 1);
    }

    function answer(request, response) {
        const url = new URL(request.url, 'http://127.0.0.1');
        const urlPath = decodeURIComponent(url.pathname);
        const [kind, level] = classify(urlPath);
        count(kind, level);
        if (kind === 'other' && server.other.length < 10) server.other.push(urlPath);
        if (kind === 'terrain') server.terrainAccept.add(request.headers.accept || '');
        response.setHeader('Access-Control-Allow-Origin', '*');
        const refuse = (status, why) => {
            fail(`server: ${request.method} ${request.url}: ${status} ${why}`);
            response.writeHead(status, { 'Content-Type': 'text/plain' });
            response.end(why);
        };
        if (request.method !== 'GET' && request.method !== 'HEAD') return refuse(405, 'method not allowed');
        if (urlPath === '/' || urlPath === '/index.html') {
            response.writeHead(200, { 'Content-Type': 'text/html' });
            return response.end(page);
        }
        const root = roots.find(([prefix]) => urlPath.startsWith(prefix));
        if (!root) return refuse(404, 'not served');
        const file = path.resolve(root[1], urlPath.slice(root[0].length));
        if (file !== root[1] && !file.startsWith(root[1] + path.sep)) return refuse(403, 'outside the served folder');
        let stat;
        try {
            stat = statSync(file);
        } catch {
            return refuse(404, 'no such file');
        }
        if (!stat.isFile()) return refuse(404, 'not a file');
        const headers = {
            'Content-Type': contentTypes[path.extname(file).toLowerCase()] || 'application/octet-stream',
            'Content-Length': stat.size,
        };
        // Tile servers commonly hold gzipped quantized-mesh: say so, and the browser inflates it.
        if (kind === 'terrain') {
            const head = magic(file);
            if (head[0] === 0x1f && head[1] === 0x8b) headers['Content-Encoding'] = 'gzip';
        }
        response.writeHead(200, headers);
        if (request.method === 'HEAD') return response.end();
        createReadStream(file).pipe(response);
    }

    const httpServer = http.createServer((request, response) => {
        ++server.requests;
        ++server.inFlight;
        server.lastActivity = Date.now();
        response.on('close', () => {
            --server.inFlight;
            server.lastActivity = Date.now();
        });
        try {
            answer(request, response);
        } catch (e) {
            fail(`server: ${request.url}: ${e.message}`);
            response.destroy();
        }
    });
    await new Promise((resolve) => httpServer.listen(0, '127.0.0.1', resolve));
    const port = httpServer.address().port;
    const origin = `http://127.0.0.1:${port}`;
    const close = () => {
        httpServer.close();
        httpServer.closeAllConnections?.();
    };
    return { origin, server, counts, close };
}
