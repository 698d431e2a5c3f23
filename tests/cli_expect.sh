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
