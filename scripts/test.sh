#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs CTest.
# Tests labelled `conformance` read ../shared/reference and skip cleanly
# when it is absent.
# With VAKHUM_SANITIZE=1 it then builds build-fuzz/ (clang, ASan + UBSan,
# scripts/fuzz.sh), runs the whole suite there once more with leak detection,
# and fuzzes every reader for 30 s (issue 13); VAKHUM_FUZZ_SKIP passes through
# to fuzz.sh. Not yet on in .ci/run: measured on the 2-core machine (a clean
# clone, no ccache) the Release part takes about 17 min, the ASan build 17.4
# min and the ASan suite more than 16 min, so with the fuzzing (about 4 min)
# it would pass the 45-minute limit; the builds must get cheaper first.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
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
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [[ "${VAKHUM_SANITIZE:-}" == "1" ]]; then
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
