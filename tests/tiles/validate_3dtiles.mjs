// Validates 3D Tiles tilesets: CesiumGS's 3D Tiles Validator (npm package 3d-tiles-validator) on
// each folder's tileset.json (its subtrees and tile contents included), then the Khronos
// glTF-Validator on every .glb under the folder through ../gltf/validate.mjs, which also decodes
// EXT_meshopt_compression and validates the decoded data (the 3D Tiles Validator runs the glTF
// validator too, but cannot decode meshopt and so skips compressed data).
//
// Usage: node validate_3dtiles.mjs TILESET_DIR ...
// Environment: TILES_VALIDATOR_DIR, a folder with node_modules/3d-tiles-validator (npm install
// --prefix), or the folder of a built 3d-tiles-validator checkout; GLTF_VALIDATOR_DIR, a folder
// with node_modules/gltf-validator and node_modules/meshoptimizer. Either defaults to a
// node_modules folder above this script.
//
// Prints one summary line per tileset and per glb, and every error and warning; exits 1 when
// any has one, 2 on a usage or I/O problem.
import { existsSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

function loadTilesValidator() {
    const dir = process.env.TILES_VALIDATOR_DIR;
    if (!dir) {
        return createRequire(import.meta.url)('3d-tiles-validator');
    }
    const installed = path.join(dir, 'node_modules', '3d-tiles-validator');
    return createRequire(path.join(dir, 'x.js'))(existsSync(installed) ? installed : dir);
}

// Every file under `dir` whose name ends in `suffix`, sorted.
function filesUnder(dir, suffix) {
    const found = [];
    for (const entry of readdirSync(dir, { withFileTypes: true })) {
        const full = path.join(dir, entry.name);
        if (entry.isDirectory()) {
            found.push(...filesUnder(full, suffix));
        } else if (entry.name.toLowerCase().endsWith(suffix)) {
            found.push(full);
        }
    }
    return found.sort();
}

// Prints an issue and, indented, the issues that caused it, down to the deepest.
function printIssue(issue, depth) {
    const pad = '  '.repeat(depth);
    console.log(`${pad}${issue.severity.toLowerCase()} ${issue.type} at ${issue.path}: ` +
                `${issue.message}`);
    for (const cause of issue.causes ?? []) {
        printIssue(cause, depth + 1);
    }
}

// The distinct types of the infos under an issue, causes included.
function infoTypes(issue, types) {
    if (issue.severity === 'INFO' && (issue.causes ?? []).length === 0) {
        types.add(`${issue.type} (${issue.message})`);
    }
    for (const cause of issue.causes ?? []) {
        infoTypes(cause, types);
    }
    return types;
}

const folders = process.argv.slice(2);
if (folders.length === 0) {
    console.error('usage: node validate_3dtiles.mjs TILESET_DIR ...');
    process.exit(2);
}
let tilesValidator;
try {
    tilesValidator = loadTilesValidator();
} catch (error) {
    console.error(`cannot load 3d-tiles-validator (set TILES_VALIDATOR_DIR): ${error.message}`);
    process.exit(2);
}

let failed = false;
const glbs = [];
for (const folder of folders) {
    const tileset = path.join(folder, 'tileset.json');
    if (!existsSync(tileset) || !statSync(folder).isDirectory()) {
        console.error(`${folder}: no tileset.json in it`);
        process.exit(2);
    }
    const result = await tilesValidator.Validators.validateTilesetFile(tileset);
    console.log(`${tileset}: ${result.numErrors} errors, ${result.numWarnings} warnings, ` +
                `${result.numInfos} infos (3D Tiles Validator)`);
    const infos = new Set();
    for (const issue of result.issues) {
        if (issue.severity === 'INFO') {
            infoTypes(issue, infos);
        } else {
            printIssue(issue, 1);
        }
    }
    for (const info of infos) {
        console.log(`  info ${info}`);
    }
    if (result.numErrors > 0 || result.numWarnings > 0) {
        failed = true;
    }
    glbs.push(...filesUnder(folder, '.glb'));
}

if (glbs.length > 0) {
    // validate.mjs prints its own lines and exits 1 on an error or warning, 2 when it cannot run.
    const script = path.join(here, '..', 'gltf', 'validate.mjs');
    const gltf = spawnSync(process.execPath, [script, ...glbs], { stdio: 'inherit' });
    if (gltf.error || gltf.status === 2 || gltf.status === null) {
        console.error(`glTF validation could not run: ${gltf.error?.message ?? gltf.signal}`);
        process.exit(2);
    }
    if (gltf.status !== 0) {
        failed = true;
    }
}
console.log(`${folders.length} tileset(s), ${glbs.length} glb file(s): ` +
            (failed ? 'errors or warnings found' : '0 errors, 0 warnings'));
process.exit(failed ? 1 : 0);
