// Decodes every tile of a quantized-mesh-1.0 tileset with a third-party decoder, the npm package
// @here/quantized-mesh-decoder (HERE's), and writes what it read as JSON, so a test can compare
// it with what libterrain meant to write.
//
// Usage: node decode_quantized_mesh.mjs TILE_DIR OUT.json
//   TILE_DIR holds {z}/{x}/{y}.terrain in the geodetic TMS scheme (EPSG:4326): level z has
//   2 * 2^z columns x and 2^z rows y, y counted from the south; tile (z, x, y) spans longitudes
//   -180 + x * 180 / 2^z .. + 180 / 2^z and latitudes -90 + y * 180 / 2^z .. + 180 / 2^z.
//   Other files (layer.json) are ignored; gzipped tiles are unpacked first.
// The decoder is found in QUANTIZED_MESH_DECODER_DIR/node_modules (an npm --prefix folder), else
// in a node_modules folder above this script. To set one up by hand:
//   npm install --prefix /tmp/qm-node @here/quantized-mesh-decoder@1.2.8
//   QUANTIZED_MESH_DECODER_DIR=/tmp/qm-node \
//       node tests/tiles/decode_quantized_mesh.mjs TILE_DIR out.json
// (tests/tiles/InstallNodePackages.cmake does the install for a CMake test.)
//
// For each tile OUT.json has: z, x, y, the rectangle, the header's fields, vertexCount, vertices
// as [longitude deg, latitude deg, height m] (the rectangle and height range interpolated as
// the spec says), triangleCount and indices (decoded), the west, south, east and north edge
// index lists, and extensions: which were present, with their byte sizes (normals: 2 per
// vertex; water mask: 1 or 65536) and the metadata parsed.
//
// Exits 1 naming the tile on any failure: the decoder throws, an index or edge index is out of
// range, the extensions do not end exactly at the end of the file, an extension has the wrong
// size, a file name is not {z}/{x}/{y}.terrain within the scheme, or no tile is found; 2 on a
// usage error or a missing decoder. OUT.json is written only when every tile decoded.
//
// The decoder reads the metadata JSON byte by byte as Latin-1; where it holds UTF-8 beyond ASCII
// the metadata is parsed again from the bytes as UTF-8 (and metadata.utf8 is true).
import { readFile, readdir, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';
import { gunzipSync } from 'node:zlib';

const MAX = 32767;
const HEADER_BYTES = 88;

const [tileDir, outPath] = process.argv.slice(2);
if (!tileDir || !outPath || process.argv.length !== 4) {
    console.error('usage: node decode_quantized_mesh.mjs TILE_DIR OUT.json');
    process.exit(2);
}

const require = createRequire(process.env.QUANTIZED_MESH_DECODER_DIR
    ? path.join(process.env.QUANTIZED_MESH_DECODER_DIR, 'node_modules', 'x.js')
    : import.meta.url);
let decode;
try {
    decode = require('@here/quantized-mesh-decoder').default;
} catch (error) {
    console.error(`@here/quantized-mesh-decoder not found (QUANTIZED_MESH_DECODER_DIR=` +
        `${process.env.QUANTIZED_MESH_DECODER_DIR ?? ''}): ${error.message.split('\n')[0]}`);
    process.exit(2);
}

// Every .terrain file under dir, as paths relative to it.
async function terrainFiles(dir) {
    const entries = await readdir(dir, { recursive: true, withFileTypes: true });
    return entries
        .filter((e) => e.isFile() && e.name.endsWith('.terrain'))
        .map((e) => path.relative(dir, path.join(e.parentPath ?? e.path, e.name)))
        .sort();
}

function tileOf(relative) {
    const match = relative.split(path.sep).join('/').match(/^(\d+)\/(\d+)\/(\d+)\.terrain$/);
    if (!match) {
        throw new Error('not a {z}/{x}/{y}.terrain path');
    }
    const [z, x, y] = match.slice(1).map(Number);
    if (x >= 2 * 2 ** z || y >= 2 ** z) {
        throw new Error(`tile ${z}/${x}/${y} is outside level ${z} ` +
            `(${2 * 2 ** z} x ${2 ** z} tiles)`);
    }
    const size = 180 / 2 ** z;
    return { z, x, y, west: -180 + x * size, south: -90 + y * size,
             east: -180 + (x + 1) * size, north: -90 + (y + 1) * size };
}

// A fresh ArrayBuffer holding exactly the tile: the decoder views the whole buffer from byte 0.
function tileBuffer(file) {
    const raw = file[0] === 0x1f && file[1] === 0x8b ? gunzipSync(file) : file;
    return raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.byteLength);
}

// Where the extensions start: after the header, vertices, padding, indices and edge lists.
function extensionsStart(decoded) {
    const vertexCount = decoded.vertexData.length / 3;
    const bytesPerIndex = vertexCount > 65536 ? 4 : 2;
    let position = HEADER_BYTES + 4 + vertexCount * 6;
    position += (bytesPerIndex - (position % bytesPerIndex)) % bytesPerIndex;
    position += 4 + decoded.triangleIndices.length * bytesPerIndex;
    for (const edge of ['westIndices', 'southIndices', 'eastIndices', 'northIndices']) {
        position += 4 + decoded[edge].length * bytesPerIndex;
    }
    return position;
}

// The extension headers, walked again here: the decoder does not report ids, lengths or where
// the data ends.
function extensionHeaders(buffer, start) {
    const view = new DataView(buffer);
    const headers = [];
    let position = start;
    while (position < buffer.byteLength) {
        if (position + 5 > buffer.byteLength) {
            throw new Error(`truncated extension header at byte ${position}`);
        }
        const id = view.getUint8(position);
        const length = view.getUint32(position + 1, true);
        headers.push({ id, length, offset: position + 5 });
        position += 5 + length;
    }
    if (position !== buffer.byteLength) {
        throw new Error(`extensions run to byte ${position}, past the end at ${buffer.byteLength}`);
    }
    return headers;
}

function describe(rect, buffer) {
    const decoded = decode(buffer);
    const { header, vertexData, triangleIndices } = decoded;
    const vertexCount = vertexData.length / 3;
    for (const [name, list] of [['triangle', triangleIndices], ['west', decoded.westIndices],
        ['south', decoded.southIndices], ['east', decoded.eastIndices],
        ['north', decoded.northIndices]]) {
        const bad = list.findIndex((i) => i >= vertexCount);
        if (bad >= 0) {
            throw new Error(`${name} index ${bad} is ${list[bad]}, beyond ${vertexCount} vertices`);
        }
    }

    const vertices = [];
    const range = header.maxHeight - header.minHeight;
    for (let i = 0; i < vertexCount; ++i) {
        const u = vertexData[i] / MAX;
        const v = vertexData[i + vertexCount] / MAX;
        const h = vertexData[i + 2 * vertexCount] / MAX;
        vertices.push([rect.west + (rect.east - rect.west) * u,
            rect.south + (rect.north - rect.south) * v, header.minHeight + range * h]);
    }

    const found = extensionHeaders(buffer, extensionsStart(decoded));
    const extensions = { normals: null, waterMask: null, metadata: null, unknown: [] };
    for (const { id, length, offset } of found) {
        if (id === 1) {
            if (length !== 2 * vertexCount || decoded.extensions.vertexNormals?.length !== length) {
                throw new Error(`normals extension of ${length} bytes for ${vertexCount} vertices`);
            }
            extensions.normals = { bytes: length };
        } else if (id === 2) {
            if ((length !== 1 && length !== 65536) ||
                decoded.extensions.waterMask?.byteLength !== length) {
                throw new Error(`water mask extension of ${length} bytes (1 or 65536)`);
            }
            const mask = new Uint8Array(decoded.extensions.waterMask);
            extensions.waterMask = { bytes: length, ...(length === 1 ? { value: mask[0] } : {}) };
        } else if (id === 4) {
            const jsonLength = new DataView(buffer).getUint32(offset, true);
            if (jsonLength + 4 !== length) {
                throw new Error(`metadata extension of ${length} bytes holds ` +
                    `${jsonLength} of JSON`);
            }
            const bytes = new Uint8Array(buffer, offset + 4, jsonLength);
            const ascii = bytes.every((b) => b < 0x80);
            const json = ascii ? decoded.extensions.metadata
                : JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
            extensions.metadata = { bytes: jsonLength, json, utf8: !ascii };
        } else {
            extensions.unknown.push({ id, bytes: length });
        }
    }

    return {
        ...rect,
        header,
        vertexCount,
        vertices,
        triangleCount: triangleIndices.length / 3,
        indices: Array.from(triangleIndices),
        westIndices: Array.from(decoded.westIndices),
        southIndices: Array.from(decoded.southIndices),
        eastIndices: Array.from(decoded.eastIndices),
        northIndices: Array.from(decoded.northIndices),
        extensions,
    };
}

const tiles = [];
const failures = [];
let files;
try {
    files = await terrainFiles(tileDir);
} catch (error) {
    console.error(`${tileDir}: ${error.message}`);
    process.exit(1);
}
for (const relative of files) {
    try {
        const rect = tileOf(relative);
        tiles.push(describe(rect, tileBuffer(await readFile(path.join(tileDir, relative)))));
    } catch (error) {
        failures.push(`${path.join(tileDir, relative)}: ${error.message}`);
    }
}
if (files.length === 0) {
    failures.push(`${tileDir}: no {z}/{x}/{y}.terrain tiles`);
}
if (failures.length > 0) {
    for (const failure of failures) {
        console.error(failure);
    }
    process.exit(1);
}
await writeFile(outPath, JSON.stringify({ tiles }));
console.log(`decoded ${tiles.length} tiles into ${outPath}`);
