#!/usr/bin/env bash
# Runs one browser test (tests/browser/NAME.test.mjs) with node; without
# node the test is skipped (77), except with CI=true, where it fails.
set -euo pipefail
if ! command -v node >/dev/null; then
  if [[ ${CI:-} == true ]]; then
    echo "FAIL (CI=true, a skip is a failure): node is missing (nodejs; scripts/setup.sh)" >&2
    exit 1
  fi
  echo "SKIP: node is missing (nodejs; scripts/setup.sh)"
  exit 77
fi
exec node "$(dirname "$0")/$1.test.mjs"
