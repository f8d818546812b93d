# Sourced by the CLI test scripts of this folder: a scratch folder $work,
# removed at exit, and the checks each script counts. A script ends with
#   echo "$passed passed, $failed failed"; [[ $failed -eq 0 ]]
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name" >&2; fi
}
contains() { grep -qF -- "$2" <<<"$1"; }
exits() {  # exits CODE COMMAND...: the command exits with CODE
  local code=$1
  shift
  "$@" >"$work/stdout" 2>"$work/stderr"
  local got=$?
  [[ $got -eq $code ]] || { echo "exit $got, expected $code: $*" >&2; cat "$work/stderr" >&2; return 1; }
}
magic() {  # magic FILE N: the first N bytes of FILE in hex ("89504e47..." for a PNG)
  head -c "$2" "$1" | od -An -tx1 | tr -d ' \n'
}
