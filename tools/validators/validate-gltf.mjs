// Validates one .gltf or .glb with the Khronos glTF validator (npm `gltf-validator`):
// prints the report as JSON and exits 1 when it has any error, 2 when the file cannot be read
// or validated at all. External resources (textures beside a .gltf) are loaded relative to
// the file, so a missing or broken texture is an error too.
//
//   node tools/validators/validate-gltf.mjs FILE
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file || process.argv.length > 3) {
  console.error('usage: node validate-gltf.mjs FILE.gltf|FILE.glb');
  process.exit(2);
}

try {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: async (uri) =>
      new Uint8Array(await readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)))),
  });
  console.log(JSON.stringify(report, null, 2));
  process.exit(report.issues.numErrors > 0 ? 1 : 0);
} catch (e) {
  console.error(`cannot validate ${file}: ${e}`);
  process.exit(2);
}
