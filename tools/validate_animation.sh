#!/usr/bin/env bash
# Independent clients on our animation files (issue: simulations, §4):
#   1. the Khronos glTF validator (npm package gltf-validator) on every .glb:
#      0 errors required;
#   2. view3dscene under Xvfb on every .wrl and .x3d: a screenshot at t = 0
#      and at mid-trial (look at them: skeleton upright, segments in place,
#      the two differ).
# Usage: tools/validate_animation.sh OUTDIR FILE.glb|FILE.wrl|FILE.x3d ...
# Setup (once, nothing is committed):
#   npm install --prefix build-animate/node gltf-validator    (or set GLTF_VALIDATOR_DIR)
#   apt-get install -y view3dscene xvfb
# Mid-trial time: MID_SECONDS (default 0.865, half of the example's 1.73 s).
# Exit status: 1 if a validator reports errors or a screenshot fails.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: $0 OUTDIR FILES...}"
shift
mkdir -p "$out"
validator_dir="${GLTF_VALIDATOR_DIR:-$here/build-animate/node}"
mid="${MID_SECONDS:-0.865}"
status=0

for file in "$@"; do
  name="$(basename "$file")"
  case "$file" in
    *.glb)
      if [ ! -d "$validator_dir/node_modules/gltf-validator" ]; then
        echo "$name: gltf-validator not installed in $validator_dir, skipped"
        continue
      fi
      NODE_PATH="$validator_dir/node_modules" node -e '
        const validator = require("gltf-validator");
        const fs = require("fs");
        const file = process.argv[1];
        validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 100}).then((report) => {
          const i = report.issues;
          console.log(`${file}: glTF validator ${report.validatorVersion}: ${i.numErrors} errors, ` +
                      `${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
          for (const m of i.messages) console.log(`  ${m.severity === 0 ? "error" : "note"} ${m.code} ${m.pointer || ""}: ${m.message}`);
          fs.writeFileSync(process.argv[2], JSON.stringify(report, null, 2));
          process.exit(i.numErrors === 0 ? 0 : 1);
        }, (error) => { console.log(`${file}: validator failed: ${error}`); process.exit(1); });
      ' "$file" "$out/$name.report.json" || status=1
      ;;
    *.wrl | *.x3d)
      if ! command -v view3dscene > /dev/null || ! command -v xvfb-run > /dev/null; then
        echo "$name: view3dscene or xvfb-run not installed, skipped"
        continue
      fi
      for time in 0 "$mid"; do
        png="$out/${name}_t${time}.png"
        rm -f "$png"
        if xvfb-run -a -s "-screen 0 1024x768x24" view3dscene "$file" --screenshot "$time" "$png" \
             > "$out/${name}_t${time}.log" 2>&1 && [ -s "$png" ]; then
          echo "$name: screenshot at t = $time s -> $png"
        else
          echo "$name: view3dscene failed at t = $time s (see $out/${name}_t${time}.log)"
          status=1
        fi
      done
      ;;
    *) echo "$name: not a .glb, .wrl or .x3d file"; status=1 ;;
  esac
done
exit $status
