#!/usr/bin/env bash
# the brio command line: help everywhere, exit 2 with a located message on bad input, deterministic traces.
set -uo pipefail
brio="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "test_cli: FAIL: $*" >&2; failures=$((failures + 1)); }

# expect CODE PHRASE -- command...: exit status CODE and PHRASE on stderr (PHRASE may be empty)
expect() {
  local code="$1" phrase="$2"
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ "$rc" -eq "$code" ] || fail "'$*' exited $rc, expected $code; stderr: $(head -c 300 "$work/err")"
  if [ -n "$phrase" ] && ! grep -qF -- "$phrase" "$work/err"; then
    fail "'$*': stderr lacks '$phrase': $(head -c 300 "$work/err")"
  fi
}

for sub in "" "maze" "maze check" "maze info" "sim"; do
  # shellcheck disable=SC2086
  expect 0 "" -- "$brio" $sub --help
  grep -q "Usage" "$work/out" || fail "'brio $sub --help' prints no usage"
done

expect 0 "" -- "$brio" maze check classic
for name in classic medium easy two-holes; do
  expect 0 "" -- "$brio" maze info "$name" --json
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["holes"] >= 2' "$work/out" ||
    fail "maze info $name --json is not the expected JSON"
done

# bad maze files: the message names file and line
printf 'brio-maze 1\nname x\nfield 0.1 0.1\nstart 0.05 0.05\nhole 0.05 0.05\n' >"$work/start-in-hole.maze"
expect 2 "start-in-hole.maze:4:" -- "$brio" maze check "$work/start-in-hole.maze"
printf 'brio-maze 1\nname x\nfield 0.1 nan\nstart 0.05 0.05\n' >"$work/nan.maze"
expect 2 "nan.maze:3:" -- "$brio" maze info "$work/nan.maze"
printf 'brio-maze 1\nname x\nfield 0.1 0.1\nstart 0.05 0.05\nwibble 3\n' >"$work/unknown.maze"
expect 2 "unknown keyword 'wibble'" -- "$brio" sim --maze "$work/unknown.maze" --tilt 0,1 --seconds 1
expect 2 "not a built-in maze" -- "$brio" maze check no-such-maze

# bad options
expect 2 "pitch limits" -- "$brio" sim --maze classic --tilt 0,5 --seconds 1
expect 2 "--tilt" -- "$brio" sim --maze classic --tilt 1 --seconds 1
expect 2 "--tilt" -- "$brio" sim --maze classic --tilt 1,x --seconds 1
expect 2 "--seconds" -- "$brio" sim --maze classic --tilt 0,1 --seconds -1
expect 2 "--seconds" -- "$brio" sim --maze classic --tilt 0,1
expect 2 "overlaps" -- "$brio" sim --maze classic --tilt 0,1 --start 0.001,0.1 --seconds 1
expect 2 "" -- "$brio" sim --maze classic --tilt 0,1 --seconds 1 --urdf "$work/missing.urdf"
expect 2 "" -- "$brio" frobnicate

# a trace into a folder that does not exist fails and writes nothing
expect 2 "" -- "$brio" sim --maze classic --tilt 0,1 --seconds 1 --trace "$work/none/trace.csv"
[ ! -e "$work/none" ] || fail "a failed trace left files behind"

# simulations: same inputs, identical outputs; documented trace columns
expect 0 "" -- "$brio" sim --maze classic --tilt 1,-2 --seconds 3 --trace "$work/a.csv" --json
cp "$work/out" "$work/a.json"
expect 0 "" -- "$brio" sim --maze classic --tilt 1,-2 --seconds 3 --trace "$work/b.csv" --json
cmp -s "$work/a.csv" "$work/b.csv" || fail "two identical sim runs wrote different traces"
python3 -c 'import json,sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
a.pop("trace", None); b.pop("trace", None)
assert a == b' "$work/a.json" "$work/out" || fail "two identical sim runs printed different JSON"
head -1 "$work/a.csv" | grep -qx "time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event" ||
  fail "trace header: $(head -1 "$work/a.csv")"
[ "$(wc -l <"$work/a.csv")" -ge 2 ] || fail "trace has no rows"
ls "$work" | grep -q '\.tmp' && fail "temporary files left behind"

# a slow ball on the two holes corridor falls into the hole it rolls towards
expect 0 "" -- "$brio" sim --maze two-holes --tilt 0,-1 --seconds 5 --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["event"]=="hole" and d["hole"]==1, d' \
  "$work/out" || fail "two-holes pitch -1 deg did not end in hole 1: $(cat "$work/out")"

if [ "$failures" -ne 0 ]; then
  echo "test_cli: $failures failure(s)"
  exit 1
fi
echo "test_cli: all checks passed"
