// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator).
// Usage: node validate.mjs FILE.glb|FILE.gltf ...   (GLTF_VALIDATOR_DIR, or a node_modules folder
// above, must provide gltf-validator, and meshoptimizer for EXT_meshopt_compression files).
// Prints one summary line per file and every issue that is an error or a warning; exits 1 when
// any file has one, 2 on a usage or I/O problem.
//
// The validator cannot decode EXT_meshopt_compression (it notes UNSUPPORTED_EXTENSION and skips
// the data), so a compressed file is also decoded here with meshoptimizer's own decoder (the
// one three.js uses), turned into the same asset without the extension, and that is validated
// too: accessor bounds, unit normals and index ranges are then checked on the decoded data.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(process.env.GLTF_VALIDATOR_DIR
    ? path.join(process.env.GLTF_VALIDATOR_DIR, 'node_modules', 'x.js')
    : import.meta.url);
const validator = require('gltf-validator');

const MESHOPT = 'EXT_meshopt_compression';

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error('usage: node validate.mjs FILE.glb|FILE.gltf ...');
    process.exit(2);
}

// The JSON and the GLB binary chunk (if any) of a .glb or .gltf file.
function splitAsset(data) {
    const magic = data.readUInt32LE(0);
    if (magic !== 0x46546c67) {
        return { json: JSON.parse(data.toString('utf8')), bin: null };
    }
    let offset = 12;
    let json = null;
    let bin = null;
    while (offset + 8 <= data.length) {
        const length = data.readUInt32LE(offset);
        const type = data.readUInt32LE(offset + 4);
        const chunk = data.subarray(offset + 8, offset + 8 + length);
        if (type === 0x4e4f534a) {
            json = JSON.parse(chunk.toString('utf8'));
        } else if (type === 0x004e4942) {
            bin = chunk;
        }
        offset += 8 + length;
    }
    return { json, bin };
}

// Decodes every compressed bufferView into its fallback buffer and returns the JSON of the same
// asset without EXT_meshopt_compression, every buffer embedded as a data URI.
async function decompress(data, folder) {
    const { MeshoptDecoder } = require('meshoptimizer');
    await MeshoptDecoder.ready;
    const { json, bin } = splitAsset(data);
    const buffers = [];
    for (const [i, buffer] of json.buffers.entries()) {
        if (buffer.extensions?.[MESHOPT]?.fallback) {
            buffers.push(new Uint8Array(buffer.byteLength));
            delete buffer.extensions[MESHOPT];
            if (Object.keys(buffer.extensions).length === 0) {
                delete buffer.extensions;
            }
        } else if (buffer.uri !== undefined) {
            buffers.push(new Uint8Array(
                await readFile(path.join(folder, decodeURIComponent(buffer.uri)))));
        } else if (i === 0 && bin) {
            buffers.push(new Uint8Array(bin.buffer, bin.byteOffset, buffer.byteLength));
        } else {
            throw new Error(`buffer ${i} has neither data nor the fallback mark`);
        }
    }
    for (const view of json.bufferViews) {
        const ext = view.extensions?.[MESHOPT];
        if (!ext) {
            continue;
        }
        const source = buffers[ext.buffer].subarray(ext.byteOffset ?? 0,
                                                     (ext.byteOffset ?? 0) + ext.byteLength);
        const target = buffers[view.buffer].subarray(view.byteOffset ?? 0,
                                                     (view.byteOffset ?? 0) + view.byteLength);
        if (target.length !== ext.count * ext.byteStride) {
            throw new Error(`bufferView byteLength ${view.byteLength} is not count ` +
                            `${ext.count} x byteStride ${ext.byteStride}`);
        }
        MeshoptDecoder.decodeGltfBuffer(target, ext.count, ext.byteStride, source, ext.mode,
                                        ext.filter ?? 'NONE');
        delete view.extensions[MESHOPT];
        if (Object.keys(view.extensions).length === 0) {
            delete view.extensions;
        }
    }
    for (const key of ['extensionsUsed', 'extensionsRequired']) {
        json[key] = (json[key] || []).filter((e) => e !== MESHOPT);
        if (json[key].length === 0) {
            delete json[key];
        }
    }
    json.buffers = json.buffers.map((buffer, i) => ({
        ...buffer,
        uri: 'data:application/octet-stream;base64,' + Buffer.from(buffers[i]).toString('base64'),
    }));
    return JSON.stringify(json);
}

// Validates one asset; prints its summary and its errors and warnings; true when it has none.
function report(name, result) {
    const issues = result.issues;
    const info = result.info || {};
    console.log(`${name}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints; ` +
                `${info.totalVertexCount ?? '?'} vertices, ${info.totalTriangleCount ?? '?'} ` +
                `triangles, extensions [${(info.extensionsUsed || []).join(', ')}]`);
    const infoCodes = new Set(issues.messages.filter((m) => m.severity >= 2).map((m) => m.code));
    if (infoCodes.size > 0) {
        console.log(`  infos/hints: ${[...infoCodes].join(', ')}`);
    }
    for (const message of issues.messages) {
        if (message.severity <= 1) {
            const kind = message.severity === 0 ? 'error' : 'warning';
            console.log(`  ${kind} ${message.code} at ${message.pointer ?? ''}: ${message.message}`);
        }
    }
    return issues.numErrors === 0 && issues.numWarnings === 0;
}

let failed = false;
for (const file of files) {
    let data;
    try {
        data = await readFile(file);
    } catch (error) {
        console.error(`${file}: cannot read: ${error.message}`);
        process.exit(2);
    }
    const folder = path.dirname(file);
    const options = {
        uri: path.basename(file),
        maxIssues: 0, // report every issue
        externalResourceFunction: async (uri) =>
            new Uint8Array(await readFile(path.join(folder, decodeURIComponent(uri)))),
    };
    const result = await validator.validateBytes(new Uint8Array(data), options);
    if (!report(file, result)) {
        failed = true;
    }
    if ((result.info?.extensionsUsed || []).includes(MESHOPT)) {
        let decoded;
        try {
            decoded = await decompress(data, folder);
        } catch (error) {
            console.log(`${file} (decoded): cannot decode ${MESHOPT}: ${error.message}`);
            failed = true;
            continue;
        }
        const plain = await validator.validateString(decoded, options);
        if (!report(`${file} (decoded)`, plain)) {
            failed = true;
        }
    }
}
process.exit(failed ? 1 : 0);
