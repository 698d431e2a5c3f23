# shellcheck shell=bash
# what the command-line tests share, sourced after setting test_name: a scratch folder, fail and expect
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "$test_name: FAIL: $*" >&2; failures=$((failures + 1)); }

# expect CODE PHRASE -- command...: exit status CODE and PHRASE on stderr (PHRASE may be empty)
expect() {
  local code="$1" phrase="$2"
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ "$rc" -eq "$code" ] || fail "'$*' exited $rc, expected $code; stderr: $(head -c 400 "$work/err")"
  if [ -n "$phrase" ] && ! grep -qF -- "$phrase" "$work/err"; then
    fail "'$*': stderr lacks '$phrase': $(head -c 400 "$work/err")"
  fi
}

# runs the case the script was asked for (case_NAME, with NAME in case_name) and reports it by name: exit 2 for no
# such case, 1 when a check failed, 0 when all passed
run_case() {
  if ! declare -F "case_$case_name" >/dev/null; then
    echo "$test_name: no such case" >&2
    exit 2
  fi
  "case_$case_name"
  if [ "$failures" -gt 0 ]; then
    echo "$test_name: $failures failed" >&2
    exit 1
  fi
  echo "$test_name: passed"
}
