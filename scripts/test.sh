#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs CTest.
# Tests labelled `conformance` read ../shared/reference and skip cleanly
# when it is absent.
# It then builds build-fuzz/ (clang, ASan + UBSan, scripts/fuzz.sh), runs the
# whole suite there once more with leak detection, and fuzzes every reader for
# 30 s (issue 13); VAKHUM_FUZZ_SKIP passes through to fuzz.sh. CI (.ci/run)
# runs all of it. VAKHUM_SANITIZE=0 stops after the Release suite, for a
# quick run by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [[ "${VAKHUM_SANITIZE:-1}" != "0" ]]; then
  step() {  # step NAME COMMAND...: runs it, then prints its wall time
    local start=$SECONDS
    "${@:2}"
    echo "test.sh: $1 took $((SECONDS - start)) s" >&2
  }
  step "the ASan+UBSan build (build-fuzz)" scripts/fuzz.sh --build-only
  step "CTest under ASan+UBSan" env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp" ctest --test-dir build-fuzz --output-on-failure -j "$(nproc)"
  step "fuzzing, 30 s a reader" scripts/fuzz.sh 30
fi
