#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs CTest.
# Tests labelled `conformance` read ../shared/reference and skip cleanly
# when it is absent.
# With VAKHUM_SANITIZE=1 it then builds build-fuzz/ (clang, ASan + UBSan,
# scripts/fuzz.sh), runs the suite there once more with leak detection, and
# fuzzes every reader for 30 s (issue 13); VAKHUM_FUZZ_SKIP passes through to
# fuzz.sh. The Python tests (label python) run in the first pass only: the
# module is not built under the sanitizers (CPython would need the ASan
# runtime preloaded). Each step prints its wall time (docs/building.md).
set -euo pipefail
cd "$(dirname "$0")/.."
step() {  # step NAME COMMAND...: runs it, then prints its wall time
  local start=$SECONDS
  "${@:2}"
  echo "test.sh: $1 took $((SECONDS - start)) s" >&2
}
step "set-up" scripts/setup.sh
step "the Release build (build)" scripts/build.sh
# The PostgreSQL catalog's tests run against a throwaway PostgreSQL cluster
# (scripts/postgres_cluster.sh: a socket in a temporary folder), stopped and
# removed on exit, unless VAKHUM_TEST_POSTGRES already names a server. Without
# one those tests skip, and fail when CI=true.
if [[ -z "${VAKHUM_TEST_POSTGRES:-}" ]]; then
  postgres_folder=$(mktemp -d)
  trap 'scripts/postgres_cluster.sh stop "$postgres_folder"; rm -rf "$postgres_folder"' EXIT
  if url=$(scripts/postgres_cluster.sh start "$postgres_folder"); then
    export VAKHUM_TEST_POSTGRES=$url
  else
    echo "test.sh: no PostgreSQL cluster; the PostgreSQL catalog's tests skip (and fail with CI=true)" >&2
  fi
fi
step "CTest" ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [[ "${VAKHUM_SANITIZE:-0}" == "1" ]]; then
  step "the ASan+UBSan build (build-fuzz)" scripts/fuzz.sh --build-only
  step "CTest under ASan+UBSan" env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp" \
    ctest --test-dir build-fuzz --output-on-failure -j "$(nproc)" -LE python "$@"
  step "fuzzing, 30 s a reader" scripts/fuzz.sh 30
fi
