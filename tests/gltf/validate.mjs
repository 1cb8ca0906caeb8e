// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator).
// Usage: node validate.mjs FILE.glb|FILE.gltf ...   (NODE_PATH or a node_modules folder above
// must provide gltf-validator). Prints one summary line per file and every issue that is an error
// or a warning; exits 1 when any file has one, 2 on a usage or I/O problem.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(process.env.GLTF_VALIDATOR_DIR
    ? path.join(process.env.GLTF_VALIDATOR_DIR, 'node_modules', 'x.js')
    : import.meta.url);
const validator = require('gltf-validator');

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error('usage: node validate.mjs FILE.glb|FILE.gltf ...');
    process.exit(2);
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
    const report = await validator.validateBytes(new Uint8Array(data), {
        uri: path.basename(file),
        maxIssues: 0, // report every issue
        externalResourceFunction: async (uri) =>
            new Uint8Array(await readFile(path.join(folder, decodeURIComponent(uri)))),
    });
    const issues = report.issues;
    const info = report.info || {};
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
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
    if (issues.numErrors > 0 || issues.numWarnings > 0) {
        failed = true;
    }
}
process.exit(failed ? 1 : 0);
