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

for sub in "" "maze" "maze check" "maze info" "sim" "train" "sweep"; do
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

# training: a few seeded two holes runs learn; the same seed writes the same trial log. docs/results.md: with the
# defaults all 20 runs met the strict measure, in 221.5 +- 220.1 trials, and a random policy's first full trial
# would come after ~26 trials on average. Asked here: every one of seeds 1 to 3 lasts a full trial within 100
# trials, and at least two of them meet the strict measure within 250.
learnt=0
for seed in 1 2 3; do
  expect 0 "" -- "$brio" train --seed "$seed" --trials 250 --log "$work/log$seed.csv" --out "$work/agent$seed.qcon" --json
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["first_full_trial"] is not None and d["first_full_trial"] <= 100, d' \
    "$work/out" || fail "train --seed $seed had no full trial within 100 trials: $(cat "$work/out")"
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["greedy_learned_trial"] is not None else 1)' \
    "$work/out" && learnt=$((learnt + 1))
done
[ "$learnt" -ge 2 ] || fail "only $learnt of seeds 1 to 3 met the strict measure within 250 trials"
head -1 "$work/log1.csv" | grep -qx "trial,steps,end,total_reward,temperature,greedy_full_of_starts" ||
  fail "trial log header: $(head -1 "$work/log1.csv")"
head -2 "$work/agent1.qcon" | grep -q "qcon-agent 2" || fail "train --out did not write an agent file"
expect 0 "" -- "$brio" train --seed 2 --trials 250 --log "$work/again2.csv"
cmp -s "$work/log2.csv" "$work/again2.csv" || fail "the same seed gave a different trial log"
expect 0 "" -- "$brio" train --random-policy 20
grep -q "random policy on two-holes" "$work/out" || fail "train --random-policy printed: $(cat "$work/out")"
expect 2 "alpha" -- "$brio" train --alpha -1
expect 2 "unknown parameter 'nope'" -- "$brio" train --set nope=1
expect 2 "schedule" -- "$brio" train --schedule linear:1
expect 2 "" -- "$brio" train --trials 0
expect 2 "does not exist" -- "$brio" train --trials 5 --log "$work/none/log.csv"

# sweeps: the same CSV whatever --jobs is
expect 0 "" -- "$brio" sweep --param alpha --values 0.2,0.5 --runs 2 --trials 60 --jobs 1 --csv "$work/s1.csv"
expect 0 "" -- "$brio" sweep --param alpha --values 0.2,0.5 --runs 2 --trials 60 --jobs 2 --csv "$work/s2.csv" \
  --summary "$work/summary.csv" --json
cmp -s "$work/s1.csv" "$work/s2.csv" || fail "sweep CSVs differ between --jobs 1 and --jobs 2"
[ "$(wc -l <"$work/s1.csv")" -eq 5 ] || fail "sweep CSV should hold a header and 4 runs"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["summary"]) == 2, d' "$work/out" ||
  fail "sweep --json summary"
expect 2 "unknown parameter 'speed'" -- "$brio" sweep --param speed --values 1,2 --runs 1
# the help names every parameter docs/cli.md documents
expect 0 "" -- "$brio" sweep --help
for p in alpha hidden gamma schedule reward activation period maze replay target rolling servo start step explore; do
  grep -q "[ ,]$p[,) ]" "$work/out" || fail "brio sweep --help does not name the parameter '$p'"
done
expect 2 "alpha" -- "$brio" sweep --param alpha --values 0.2,-1 --runs 1
expect 2 "empty value" -- "$brio" sweep --param alpha --values 0.2,,0.3 --runs 1
# a value that clashes with the rest of the task is refused before any run, and nothing is written
expect 2 "step=0.003: task: action_period" -- "$brio" sweep --param step --values 0.001,0.003 --runs 1 --trials 2 \
  --csv "$work/clash.csv"
[ ! -e "$work/clash.csv" ] || fail "a refused sweep wrote its CSV"
expect 2 "step=0.05: physics parameter time_step" -- "$brio" sweep --param step --values 0.001,0.05 --runs 1
expect 2 "explore: expected 'boltzmann'" -- "$brio" sweep --param explore --values boltzmann,epsilon-greedy --runs 1
expect 2 "explore=epsilon-greedy:1.5: qcon config: epsilon must be in [0, 1]" -- "$brio" train --set explore=epsilon-greedy:1.5 --trials 1

if [ "$failures" -ne 0 ]; then
  echo "test_cli: $failures failure(s)"
  exit 1
fi
echo "test_cli: all checks passed"
