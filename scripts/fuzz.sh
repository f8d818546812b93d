#!/usr/bin/env bash
# The libFuzzer harnesses of tests/fuzz/, built with clang under ASan + UBSan
# in build-fuzz/ (VAKHUM_FUZZ=ON; the same folder runs the CTest suite under
# the sanitizers).
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]   build the library and the harnesses, replay
#                                            tests/fuzz/regressions/, then fuzz each harness
#                                            SECONDS (default 30)
#   scripts/fuzz.sh --repeatable [SECONDS] [HARNESS...]
#                                            the same, but each harness runs a fixed number of
#                                            inputs (about SECONDS on 2 cores: runs_per_second),
#                                            seed VAKHUM_FUZZ_SEED (default 1), from the seeds
#                                            alone: the same inputs on every machine (CI's run)
#   scripts/fuzz.sh --build-only             configure and build all of build-fuzz/ (the CLI
#                                            and the tests too: the sanitized suite) only
#   scripts/fuzz.sh --replay [--build DIR] [HARNESS...]
#                                            run every file of tests/fuzz/regressions/HARNESS/
#                                            through its harness once (no build; CTest's
#                                            fuzz-regression tests)
#   scripts/fuzz.sh --minimize HARNESS FILE  minimise a crash into FILE.min
#
# HARNESS is a name without its fuzz_ prefix (pgd, stl, ..., name_facts);
# none means all of them. A crash, leak, timeout (-timeout=10) or allocation
# beyond 2 GiB fails the script and leaves its reproducer in
# build-fuzz/crashes/HARNESS/; the log of each run is build-fuzz/fuzz-logs/HARNESS.log.
# The corpora, build-fuzz/corpus/HARNESS/, keep what each run found (but
# --repeatable's, build-fuzz/corpus-repeatable/, start again): every
# run adds the seeds again (scripts/fuzz.sh writes them, tests/fuzz/seeds/,
# the test fixtures and ../shared/reference).
#
# Environment:
#   VAKHUM_FUZZ_SKIP="dicom nifti"  harnesses neither fuzzed nor replayed
#                                   (known defects being fixed); default none
#   VAKHUM_FUZZ_JOBS=N              harnesses fuzzed at once (default: the cores)
#   VAKHUM_FUZZ_SEED=N              libFuzzer's -seed (default 0: a random one; 1 with
#                                   --repeatable, which scripts/test.sh runs)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

harnesses=(pgd stl surf vrml obj ply landmark_table registration_table alignment nrrd nifti dicom zip name_facts fe fiducial_table)

# Largest input per format: a few KiB for the text formats, 64 KiB where a
# valid file needs room (binary STL, DICOM, zip).
max_len() {
  case "$1" in
    stl | dicom | zip) echo 65536 ;;
    surf | ply | obj | pgd | vrml | fe) echo 16384 ;;
    nrrd | nifti | landmark_table | registration_table | fiducial_table) echo 8192 ;;
    alignment) echo 2048 ;;
    name_facts) echo 512 ;;
  esac
}

# Inputs a second each harness ran from its seeds, 2 harnesses at once on
# this project's 2-core CI machine: --repeatable's -runs are SECONDS times
# these, so that its inputs, and what they find, do not depend on the
# machine's speed.
runs_per_second() {
  case "$1" in
    fe) echo 70 ;;
    vrml | zip) echo 270 ;;
    name_facts) echo 600 ;;
    stl | nifti | dicom) echo 950 ;;
    pgd | fiducial_table) echo 1150 ;;
    surf | landmark_table | registration_table) echo 1450 ;;
    ply | obj | alignment | nrrd) echo 1800 ;;
  esac
}

skipped() { [[ " ${VAKHUM_FUZZ_SKIP:-} " == *" $1 "* ]]; }

known() {
  local h
  for h in "${harnesses[@]}"; do [[ $h == "$1" ]] && return 0; done
  echo "fuzz.sh: unknown harness '$1' (known: ${harnesses[*]})" >&2
  exit 2
}

# Sanitizer reports with stacks; UB is fatal (the build also says so).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Leaks inside third-party libraries that vakhum cannot free (each with its reproducer).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/fuzz/lsan.supp}
libfuzzer_limits=(-rss_limit_mb=2048 -timeout=10)

build_dir=build-fuzz
repeatable=0
corpus_dir=$build_dir/corpus  # what runs found, kept from run to run

build() {  # build [TARGET]: all of build-fuzz/, or one target
  scripts/setup.sh --fuzz
  local launcher=() generator=() target=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Ninja for a new folder: it compiles the harnesses' and tests' sources
  # while the library's last batches are still compiling.
  [[ -f $build_dir/CMakeCache.txt ]] || generator=(-G Ninja)
  [[ $# -gt 0 ]] && target=(--target "$1")
  # The suite's synthetic subject is written by the Release build's binary
  # when there is one (tests/CMakeLists.txt, VAKHUM_TREE_WRITER).
  local writer=()
  [[ -x build/vakhum ]] && writer=(-DVAKHUM_TREE_WRITER="$root/build/vakhum")
  # Hits with precompiled headers (docs/building.md).
  export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}
  # -O1 and line tables only: a third faster to compile than -O2 -g, stacks
  # still name file and line. No NDEBUG: assertions (Eigen's too) stay on.
  cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++-14 -DVAKHUM_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    "${launcher[@]}" "${writer[@]}" >/dev/null
  cmake --build "$build_dir" -j "$(nproc)" "${target[@]}"
}

harness_binary() { echo "$build_dir/tests/fuzz/fuzz_$1"; }

# The harnesses write their inputs under $TMPDIR/vakhum-fuzz-PID; a crash leaves its folder there.
scratch() {
  export TMPDIR=$root/$build_dir/tmp
  rm -rf "$TMPDIR"
  mkdir -p "$TMPDIR"
}

# The first error line of a libFuzzer log and the top frames of its stack,
# the sanitizer's, libFuzzer's and libc's own frames left out.
report() {
  grep -m 1 -E 'ERROR: |runtime error:|^fuzz: |Assertion|terminate called|out-of-memory|timeout' "$1" || true
  grep -E '^ *#[0-9]+ ' "$1" | grep -v -E 'fuzzer::|__sanitizer|libc[.]so|pthread_kill|in raise |in abort |__assert|libc_start|in main |in _start ' |
    head -n 8 || true
}

replay() {  # each file on its own, so that every failing one is listed
  local failed=0 ran=0 name file files log
  scratch
  for name in "$@"; do
    if skipped "$name"; then
      echo "fuzz.sh: $name skipped (VAKHUM_FUZZ_SKIP)"
      continue
    fi
    ran=$((ran + 1))
    files=()
    [[ -d tests/fuzz/regressions/$name ]] && mapfile -t files < <(find "tests/fuzz/regressions/$name" -type f | sort)
    if [[ ${#files[@]} -eq 0 ]]; then
      echo "fuzz.sh: $name: no regressions"
      continue
    fi
    for file in "${files[@]}"; do
      log=$TMPDIR/replay-$name-$(basename "$file").log
      if "$(harness_binary "$name")" "${libfuzzer_limits[@]}" "$file" >"$log" 2>&1; then
        echo "fuzz.sh: $name: $file passes"
      else
        {
          echo "fuzz.sh: $name: $file CRASHES:"
          report "$log"
        } >&2
        failed=1
      fi
    done
  done
  [[ $failed -eq 0 ]] || exit 1
  [[ $ran -gt 0 ]] || exit 77  # every one asked for was skipped: CTest's SKIP_RETURN_CODE
}

# Seeds into build-fuzz/corpus/HARNESS/: written by fuzz_seeds, the text
# seeds of tests/fuzz/seeds/, the fixtures, ../shared/reference (files under
# 256 KiB: beyond -max_len a seed only costs time).
seed_corpora() {
  local corpus=$corpus_dir generated=$build_dir/seeds reference=../shared/reference
  [[ $repeatable == 1 ]] && rm -rf "$corpus"  # the seeds alone
  local guide=../shared/seed/000_94877b2e59114233.txt name f
  rm -rf "$generated"
  "$build_dir/tests/fuzz/fuzz_seeds" "$generated"
  for name in "${harnesses[@]}"; do mkdir -p "$corpus/$name"; done
  add() {  # add HARNESS FILE...: copies the files that exist and are small
    local to=$corpus/$1 file
    shift
    for file in "$@"; do
      [[ -f $file && $(stat -c %s "$file") -le 262144 ]] || continue
      cp "$file" "$to/seed-$(basename "$(dirname "$file")")-$(basename "$file")"
    done
  }
  for name in "${harnesses[@]}"; do
    [[ -d $generated/$name ]] && add "$name" "$generated/$name"/*
    [[ -d tests/fuzz/seeds/$name ]] && add "$name" "tests/fuzz/seeds/$name"/*
  done
  add pgd data/example/*.pgd
  add landmark_table tests/data/table4.tsv tests/data/table6.tsv tests/data/table7.tsv tests/data/table8.tsv
  add registration_table tests/data/table3.tsv
  if [[ -d $reference ]]; then
    add stl "$reference"/stl/* "$reference"/bones/*/*.stl
    add surf "$reference"/surf/*
    add vrml "$reference"/vrml/*
    add dicom "$reference"/dicom/*.dcm "$reference"/dicom/*/*
  fi
  # VRML gzip-compressed too; the plain ones are compressed by the harness itself.
  for f in "$corpus"/vrml/seed-*.wrl; do
    [[ -f $f ]] && gzip -c "$f" >"$f.gz"
  done
  # The guide's tables as it prints them (the reader's printed layouts).
  if [[ -f $guide ]]; then
    for name in 4 6 7 8; do  # the block from its "N<TAB>" header line to the caption
      awk -v caption="Table $name." 'index($0, "N\t") == 1 { block = ""; open = 1 }
        open && (index($0, caption) == 1 || index($0, "**" caption) == 1) { printf "%s", block; exit }
        open { block = block $0 "\n" }' "$guide" >"$corpus/landmark_table/seed-guide-table$name.txt"
    done
    awk 'index($0, "\t\tSubject") == 1 { block = ""; open = 1 }
      open && index($0, "Table 3.") == 1 { printf "%s", block; exit }
      open { block = block $0 "\n" }' "$guide" >"$corpus/registration_table/seed-guide-table3.txt"
  fi
}

fuzz_one() {  # fuzz_one HARNESS SECONDS: 0 when clean
  local name=$1 seconds=$2 crashes=$build_dir/crashes/$1 log=$build_dir/fuzz-logs/$1.log
  rm -rf "$crashes"
  mkdir -p "$crashes"
  local start=$SECONDS status=0 budget=(-max_total_time="$seconds")
  [[ $repeatable == 1 ]] && budget=(-runs=$((seconds * $(runs_per_second "$name"))))
  "$(harness_binary "$name")" "${libfuzzer_limits[@]}" -max_len="$(max_len "$name")" -seed="${VAKHUM_FUZZ_SEED:-0}" \
    "${budget[@]}" -print_final_stats=1 -artifact_prefix="$crashes/" \
    "$corpus_dir/$name" >"$log" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if [[ $status -eq 0 ]]; then
    rmdir "$crashes"
    printf 'fuzz.sh: %-20s clean  %4ss %10s runs %6s corpus files\n' "$name" $((SECONDS - start)) "${runs:-?}" \
      "$(find "$corpus_dir/$name" -type f | wc -l)"
    return 0
  fi
  {
    printf 'fuzz.sh: %-20s CRASH  after %ss, reproducer: %s\n' "$name" $((SECONDS - start)) "$(find "$crashes" -type f | head -n 1)"
    report "$log"
  } >&2
  return 1
}

fuzz_all() {  # fuzz_all SECONDS HARNESS...: VAKHUM_FUZZ_JOBS at a time
  local seconds=$1 jobs=${VAKHUM_FUZZ_JOBS:-$(nproc)} name failed=()
  shift
  local logs=$build_dir/fuzz-logs
  mkdir -p "$logs"
  for name in "$@"; do
    rm -f "$logs/$name.failed"
    if skipped "$name"; then
      echo "fuzz.sh: $name skipped (VAKHUM_FUZZ_SKIP)"
      continue
    fi
    while [[ $(jobs -rp | wc -l) -ge $jobs ]]; do wait -n || true; done
    { fuzz_one "$name" "$seconds" || touch "$logs/$name.failed"; } &
  done
  wait
  for name in "$@"; do [[ -f $logs/$name.failed ]] && failed+=("$name"); done
  if [[ ${#failed[@]} -gt 0 ]]; then
    echo "fuzz.sh: crashes in ${failed[*]}: reproducers in $build_dir/crashes/, logs in $logs/" >&2
    echo "fuzz.sh: minimise one with: scripts/fuzz.sh --minimize HARNESS FILE" >&2
    exit 1
  fi
}

case "${1:-}" in
  --build-only)
    build
    ;;
  --replay)
    shift
    if [[ "${1:-}" == "--build" ]]; then
      build_dir=$2
      shift 2
    fi
    for name in "$@"; do known "$name"; done
    if [[ $# -eq 0 ]]; then set -- "${harnesses[@]}"; fi
    replay "$@"
    ;;
  --minimize)
    [[ $# -eq 3 ]] || { echo "usage: scripts/fuzz.sh --minimize HARNESS FILE" >&2; exit 2; }
    known "$2"
    scratch
    "$(harness_binary "$2")" "${libfuzzer_limits[@]}" -minimize_crash=1 -max_total_time=120 \
      -exact_artifact_path="$3.min" "$3"
    echo "fuzz.sh: minimised into $3.min ($(stat -c %s "$3.min") bytes)"
    ;;
  *)
    if [[ "${1:-}" == "--repeatable" ]]; then
      repeatable=1
      corpus_dir=$build_dir/corpus-repeatable
      export VAKHUM_FUZZ_SEED=${VAKHUM_FUZZ_SEED:-1}
      shift
    fi
    seconds=30
    if [[ "${1:-}" =~ ^[0-9]+$ ]]; then
      seconds=$1
      shift
    fi
    for name in "$@"; do known "$name"; done
    if [[ $# -eq 0 ]]; then set -- "${harnesses[@]}"; fi
    build fuzz_harnesses
    replay "$@"
    scratch
    seed_corpora
    fuzz_all "$seconds" "$@"
    ;;
esac
