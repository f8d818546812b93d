#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs CTest, then
# fuzzes every reader (issue 13): scripts/fuzz.sh builds the library and the
# libFuzzer harnesses in build-fuzz/ (clang, ASan + UBSan), replays
# tests/fuzz/regressions/ and runs each harness for 30 s. Tests labelled
# `conformance` read ../shared/reference and skip cleanly when it is absent.
# With VAKHUM_SANITIZE=1 it then builds the rest of build-fuzz/ (the CLI and
# the tests) and runs the suite there once more with leak detection; the
# Python tests (label python) run in the first pass only: the module is not
# built under the sanitizers (CPython would need the ASan runtime
# preloaded). VAKHUM_FUZZ_SECONDS sets the seconds a reader (0 leaves the
# fuzzing out, for a quick local run); VAKHUM_FUZZ_SKIP passes through to
# fuzz.sh. Each step prints its wall time (docs/building.md).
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
# Repeatable fuzzing: a fixed libFuzzer seed (VAKHUM_FUZZ_SEED, 1 unless
# told), the seeds alone as corpus, and a fixed number of inputs a harness
# (about 30 s here) instead of a time: the same code fuzzes the same inputs,
# so that what fails here fails again on the next run and on the
# developer's machine (`scripts/fuzz.sh --repeatable 30`); scripts/fuzz.sh
# alone fuzzes for a time, from a random seed.
fuzz_seconds=${VAKHUM_FUZZ_SECONDS:-30}
if [[ $fuzz_seconds != 0 ]]; then
  step "fuzzing: the harnesses' build (build-fuzz), the regressions, about $fuzz_seconds s a reader" \
    scripts/fuzz.sh --repeatable "$fuzz_seconds"
fi
if [[ "${VAKHUM_SANITIZE:-0}" == "1" ]]; then
  step "the ASan+UBSan build of the CLI and the tests (build-fuzz)" scripts/fuzz.sh --build-only
  step "CTest under ASan+UBSan" env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp" \
    ctest --test-dir build-fuzz --output-on-failure -j "$(nproc)" -LE python "$@"
fi
