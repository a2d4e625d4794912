#!/usr/bin/env node
// Validates binary glTF files with the Khronos glTF validator (npm gltf-validator, pinned
// in package-lock.json; tools/viewer/install.sh installs it). Prints the validator's
// counts and every error and warning; exits 1 when a file has an error, 2 on bad usage.
// Usage: node tools/viewer/validate_gltf.js FILE.glb...
'use strict';
const fs = require('fs');
const validator = require('gltf-validator');

async function main(files) {
  if (files.length === 0) {
    console.error('usage: validate_gltf.js FILE.glb...');
    return 2;
  }
  let failed = false;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ` +
                `${i.numHints} hints (validator ${report.validatorVersion})`);
    for (const m of i.messages) {
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
    }
    failed = failed || i.numErrors > 0;
  }
  return failed ? 1 : 0;
}

main(process.argv.slice(2)).then((code) => process.exit(code), (e) => {
  console.error(e);
  process.exit(1);
});
