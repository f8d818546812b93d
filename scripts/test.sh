#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs CTest.
# Tests labelled `conformance` read ../shared/reference and skip cleanly
# when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
