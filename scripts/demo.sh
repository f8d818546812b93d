#!/usr/bin/env bash
# The main job on the embedded default: installs what is missing, builds,
# and runs `vakhum demo` (every chapter of the guide on the synthetic subject).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh >/dev/null
build/vakhum demo "$@"
