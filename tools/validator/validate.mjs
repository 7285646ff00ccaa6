// Validates glTF / GLB files with the Khronos glTF-Validator library and prints one summary per
// file plus its first messages. Exit status: 0 when no file has errors, 1 when any has, 2 when a
// file could not be read or the validator refused it (not a glTF at all).
//
//   node tools/validator/validate.mjs FILE.gltf [FILE.glb ...]
//
// External resources (.bin, images) are read from beside the asset, so what is checked is exactly
// what a viewer would load; a missing one is reported by the validator as an error.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const SEVERITY = ['error', 'warning', 'info', 'hint'];
const SHOWN_CODES = 12;

async function validateFile(file) {
    const bytes = new Uint8Array(await readFile(file));
    const folder = path.dirname(path.resolve(file));
    return validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0, // count every issue: a summary that stops at 100 would under-report
        writeTimestamp: false,
        externalResourceFunction: (uri) =>
            readFile(path.resolve(folder, decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
}

function printReport(file, report) {
    const issues = report.issues;
    console.log(`${file}: numErrors=${issues.numErrors} numWarnings=${issues.numWarnings} ` +
                `numInfos=${issues.numInfos} numHints=${issues.numHints}`);
    // One line per distinct error or warning code (its count and first occurrence), errors
    // first: a broken accessor repeats the same message thousands of times.
    const byCode = new Map();
    for (const m of issues.messages) {
        if (m.severity > 1)
            continue;
        const seen = byCode.get(m.code);
        if (seen)
            seen.count++;
        else
            byCode.set(m.code, { first: m, count: 1 });
    }
    const codes = [...byCode.values()].sort((a, b) => a.first.severity - b.first.severity);
    for (const { first: m, count } of codes.slice(0, SHOWN_CODES))
        console.log(`  ${SEVERITY[m.severity]} ${m.code} x${count} ${m.pointer ?? ''}: ${m.message}`);
    if (codes.length > SHOWN_CODES)
        console.log(`  ... ${codes.length - SHOWN_CODES} more codes`);
}

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error('usage: node validate.mjs FILE.gltf|FILE.glb ...');
    process.exit(2);
}

let status = 0;
for (const file of files) {
    try {
        const report = await validateFile(file);
        printReport(file, report);
        if (report.issues.numErrors > 0 && status === 0)
            status = 1;
    } catch (e) {
        console.log(`${file}: cannot validate: ${e}`);
        status = 2;
    }
}
process.exit(status);
