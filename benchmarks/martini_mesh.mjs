// The npm @mapbox/martini RTIN mesher on the heights of one 257^2 tile (257^2 little-endian
// floats, row 0 first, as BM_TileMesh257 writes them with TERRAIN_TILE_HEIGHTS), at each max
// error given: prints one JSON line per error with triangles, vertices and milliseconds (the
// median of the runs, the error map's construction included, as a fresh tile needs it).
//
// Usage: node martini_mesh.mjs HEIGHTS.f32 ERROR... (MARTINI_DIR: an npm --prefix folder)
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(process.env.MARTINI_DIR
    ? path.join(process.env.MARTINI_DIR, 'node_modules', 'x.js') : import.meta.url);
const Martini = require('@mapbox/martini').default ?? require('@mapbox/martini');

const [file, ...errors] = process.argv.slice(2);
const bytes = readFileSync(file);
const heights = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
if (heights.length !== 257 * 257) {
    console.error(`${file}: ${heights.length} floats, expected 257^2`);
    process.exit(2);
}
const martini = new Martini(257);
for (const text of errors) {
    const maxError = Number(text);
    const times = [];
    let mesh;
    for (let run = 0; run < 15; ++run) {
        const start = process.hrtime.bigint();
        const tile = martini.createTile(heights);
        mesh = tile.getMesh(maxError);
        times.push(Number(process.hrtime.bigint() - start) / 1e6);
    }
    times.sort((a, b) => a - b);
    console.log(JSON.stringify({ maxError, triangles: mesh.triangles.length / 3,
        vertices: mesh.vertices.length / 2, ms: times[times.length >> 1] }));
}
