// Validate a .glb with the Khronos glTF validator; print the report summary as JSON.
const fs = require("fs");
const validator = require("gltf-validator");
const bytes = new Uint8Array(fs.readFileSync(process.argv[2]));
validator.validateBytes(bytes).then((report) => {
  console.log(JSON.stringify({ errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages: report.issues.messages }));
}).catch((error) => { console.error(String(error)); process.exit(1); });
