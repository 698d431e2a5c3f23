#!/usr/bin/env bash
# the brio command line, one case at a time (test_cli.sh BRIO CASE; ctest lists each case as test_cli.CASE): help
# everywhere, exit 2 with a located message on bad input, deterministic traces, learning that learns.
# (the cases' bodies are not indented: some hold Python programs in quotes)
set -uo pipefail
brio="$1"
case_name="$2"
test_name="test_cli.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
thesis=(--learner thesis --measure first-pass)
areas="$(dirname "$0")/data/two-areas.maze"

case_help_and_builtin_mazes() {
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
}

case_bad_maze_files() {
# bad maze files: the message names file and line
printf 'brio-maze 1\nname x\nfield 0.1 0.1\nstart 0.05 0.05\nhole 0.05 0.05\n' >"$work/start-in-hole.maze"
expect 2 "start-in-hole.maze:4:" -- "$brio" maze check "$work/start-in-hole.maze"
printf 'brio-maze 1\nname x\nfield 0.1 nan\nstart 0.05 0.05\n' >"$work/nan.maze"
expect 2 "nan.maze:3:" -- "$brio" maze info "$work/nan.maze"
printf 'brio-maze 1\nname x\nfield 0.1 0.1\nstart 0.05 0.05\nwibble 3\n' >"$work/unknown.maze"
expect 2 "unknown keyword 'wibble'" -- "$brio" sim --maze "$work/unknown.maze" --tilt 0,1 --seconds 1
expect 2 "not a built-in maze" -- "$brio" maze check no-such-maze
# the format is UTF-8: maze info --json and maze check refuse other bytes with file and line, and a byte-order mark
printf 'brio-maze 1\nname caf\xe9\nfield 0.1 0.1\nstart 0.05 0.05\n' >"$work/latin1.maze"
expect 2 "latin1.maze:2:9: error: byte 0xE9 is not valid UTF-8" -- "$brio" maze info "$work/latin1.maze" --json
expect 2 "latin1.maze:2:" -- "$brio" maze check "$work/latin1.maze"
printf '\xef\xbb\xbfbrio-maze 1\nname x\nfield 0.1 0.1\nstart 0.05 0.05\n' >"$work/bom.maze"
expect 2 "byte-order mark" -- "$brio" maze check "$work/bom.maze"
}

case_bad_options() {
# bad options
expect 2 "pitch limits" -- "$brio" sim --maze classic --tilt 0,5 --seconds 1
expect 2 "--tilt" -- "$brio" sim --maze classic --tilt 1 --seconds 1
expect 2 "--tilt" -- "$brio" sim --maze classic --tilt 1,x --seconds 1
expect 2 "--seconds" -- "$brio" sim --maze classic --tilt 0,1 --seconds -1
expect 2 "--seconds" -- "$brio" sim --maze classic --tilt 0,1
expect 2 "overlaps" -- "$brio" sim --maze classic --tilt 0,1 --start 0.001,0.1 --seconds 1
expect 2 "" -- "$brio" sim --maze classic --tilt 0,1 --seconds 1 --urdf "$work/missing.urdf"
expect 2 "fast: error: no such file, and not a built-in mechanism (built-ins: thesis, real)" -- \
  "$brio" sim --maze classic --tilt 0,1 --seconds 1 --urdf fast
# the real board tilts beyond the thesis's 3 degrees; a servo acceleration of 0 is refused with its file and line
expect 0 "" -- "$brio" sim --maze classic --tilt 0,5 --seconds 0.1 --urdf real
sed 's/acceleration="100"/acceleration="0"/' "$BRIO_DATA_DIR/brio_board_real.urdf" >"$work/stuck.urdf"
expect 2 "stuck.urdf:24: error: joint 'roll': <brio_servo acceleration> (rad/s^2) must be a number in (0, 100000], got '0'" -- \
  "$brio" sim --maze classic --tilt 0,1 --seconds 1 --urdf "$work/stuck.urdf"
expect 2 "unknown command 'frobnicate' (known: maze, sim, train, eval, play, plan, sweep, parameters, plot)" -- "$brio" frobnicate

# a trace into a folder that does not exist fails and writes nothing
expect 2 "" -- "$brio" sim --maze classic --tilt 0,1 --seconds 1 --trace "$work/none/trace.csv"
[ ! -e "$work/none" ] || fail "a failed trace left files behind"
# a symbolic link loop is named as such, not "no such file"
ln -s "$work/loop-b.maze" "$work/loop-a.maze"
ln -s "$work/loop-a.maze" "$work/loop-b.maze"
expect 2 "a symbolic link that cannot be followed: Too many levels of symbolic links" -- "$brio" maze check "$work/loop-a.maze"
# a start inside a hole is refused, naming the hole (classic's hole 1 is at 0.011, 0.216)
expect 2 "lies inside hole 1" -- "$brio" sim --maze classic --tilt 0,0 --seconds 0.1 --start 0.011,0.216
# a trace onto a folder is refused before the run, naming the option, and leaves no temporary file beside it
mkdir -p "$work/dirs/taken"
expect 2 "--trace $work/dirs/taken: is a folder, expected a file name" -- "$brio" sim --maze classic --tilt 0,1 --seconds 1 --trace "$work/dirs/taken"
[ -z "$(find "$work/dirs" -name '.*part*')" ] || fail "a failed trace left a temporary file: $(ls -a "$work/dirs")"
}

case_simulations() {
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
}

case_thesis_learner_and_eval() {
# training: seeded two holes runs of the thesis's learner learn; the same seed writes the same trial log.
# docs/results.md sections 0 and 0b': with that learner (alpha 0.2) every one of 20 runs lasted a full trial within
# 36 trials, and 13 to 15 of 20 passed once within 250 trials (the thesis's 80.4 +- 30.2 would have nearly all of
# them pass), while a random policy's first full trial would come after ~26 trials on average. Asked here: every
# one of seeds 1 to 10 lasts a full trial within 100 trials, and at least 4 of them pass once within 250 (a pass
# rate of 65 % falls below that with a probability of 3 %); the first seed that passed is used below.
learnt=0
passed=
for seed in 1 2 3 4 5 6 7 8 9 10; do
  expect 0 "" -- "$brio" train "${thesis[@]}" --seed "$seed" --trials 250 --log "$work/log$seed.csv" --out "$work/agent$seed.qcon" --json
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["first_full_trial"] is not None and d["first_full_trial"] <= 100, d' \
    "$work/out" || fail "train --seed $seed had no full trial within 100 trials: $(cat "$work/out")"
  if python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["greedy_learned_trial"] is not None else 1)' \
    "$work/out"; then
    learnt=$((learnt + 1))
    passed=${passed:-$seed}
  fi
done
[ "$learnt" -ge 4 ] || fail "only $learnt of seeds 1 to 10 met the strict measure within 250 trials"
passed=${passed:-1}
head -1 "$work/log1.csv" | grep -qx "trial,steps,end,total_reward,temperature,greedy_full_of_starts" ||
  fail "trial log header: $(head -1 "$work/log1.csv")"
head -2 "$work/agent1.qcon" | grep -q "qcon-agent 3" || fail "train --out did not write an agent file"
expect 0 "" -- "$brio" train "${thesis[@]}" --seed "$passed" --trials 250 --log "$work/again.csv"
cmp -s "$work/log$passed.csv" "$work/again.csv" || fail "the same seed gave a different trial log"
expect 0 "" -- "$brio" train --random-policy 20
grep -q "random policy on two-holes" "$work/out" || fail "train --random-policy printed: $(cat "$work/out")"
expect 2 "alpha" -- "$brio" train --alpha -1
expect 2 "unknown parameter 'nope'" -- "$brio" train --set nope=1
expect 2 "schedule" -- "$brio" train --schedule linear:1
expect 2 "" -- "$brio" train --trials 0
expect 2 "does not exist" -- "$brio" train --trials 5 --log "$work/none/log.csv"

# brio eval: the saved agent under its recorded task; the same seed gives the same output; the first plays are the
# trainer's last evaluation (train stopped there, so they all lasted)
expect 0 "" -- "$brio" eval --agent "$work/agent$passed.qcon" --starts 12 --json
cp "$work/out" "$work/eval-a.json"
expect 0 "" -- "$brio" eval --agent "$work/agent$passed.qcon" --starts 12 --json
cmp -s "$work/eval-a.json" "$work/out" || fail "brio eval of the same agent and seed printed different output"
expect 0 "" -- "$brio" train "${thesis[@]}" --seed "$passed" --trials 250 --json
python3 -c 'import json,sys
t, e = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert t["greedy_learned_trial"] is not None, t
trainer = [(p["steps"], p["end"]) for p in t["last_evaluation"]]
assert trainer == [(p["steps"], p["end"]) for p in e["plays"][:len(trainer)]], (trainer, e["plays"])
assert e["task_recorded"] and e["success"] == "lasted" and e["successes"] >= len(trainer), e' "$work/out"   "$work/eval-a.json" || fail "brio eval does not replay the trainer's evaluation: $(head -c 300 "$work/eval-a.json")"
expect 2 "--starts" -- "$brio" eval --agent "$work/agent$passed.qcon" --starts 0
expect 2 "no-such.qcon" -- "$brio" eval --agent "$work/no-such.qcon"
}

case_sweeps() {
# sweeps: the same CSV whatever --jobs is
expect 0 "" -- "$brio" sweep --param alpha --values 0.01,0.02 --runs 2 --trials 40 --jobs 1 --csv "$work/s1.csv"
expect 0 "" -- "$brio" sweep --param alpha --values 0.01,0.02 --runs 2 --trials 40 --jobs 2 --csv "$work/s2.csv" \
  --summary "$work/summary.csv" --json
cmp -s "$work/s1.csv" "$work/s2.csv" || fail "sweep CSVs differ between --jobs 1 and --jobs 2"
[ "$(wc -l <"$work/s1.csv")" -eq 5 ] || fail "sweep CSV should hold a header and 4 runs"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["summary"]) == 2, d' "$work/out" ||
  fail "sweep --json summary"
expect 2 "unknown parameter 'speed'" -- "$brio" sweep --param speed --values 1,2 --runs 1
}

case_parameter_table() {
# the parameter table: every entry is accepted by --set (with its documented example), by brio train --NAME, and
# appears in both --help texts; docs/cli.md holds the table as brio prints it
expect 0 "" -- "$brio" train --help
cp "$work/out" "$work/train-help"
expect 0 "" -- "$brio" sweep --help
cp "$work/out" "$work/sweep-help"
expect 0 "" -- "$brio" parameters --examples
cp "$work/out" "$work/examples"
[ "$(wc -l <"$work/examples")" -ge 16 ] || fail "brio parameters --examples lists $(wc -l <"$work/examples") parameters"
while IFS= read -r setting; do
  name="${setting%%=*}"
  value="${setting#*=}"
  expect 0 "" -- "$brio" train --set "$setting" --trials 1 --steps 5
  if [ "$name" != maze ]; then expect 0 "" -- "$brio" train "--$name" "$value" --trials 1 --steps 5; fi
  grep -q -- "  $name=" "$work/train-help" || fail "brio train --help does not list the parameter '$name'"
  grep -q -- "  $name=" "$work/sweep-help" || fail "brio sweep --help does not list the parameter '$name'"
  grep -q -- "[ ,]$name[,) ]" "$work/sweep-help" || fail "brio sweep --param's help does not name '$name'"
done <"$work/examples"
expect 0 "" -- "$brio" parameters --markdown
docs_cli="$(dirname "$0")/../docs/cli.md"
python3 -c 'import sys; sys.exit(0 if open(sys.argv[1]).read() in open(sys.argv[2]).read() else 1)' "$work/out" "$docs_cli" ||
  fail "docs/cli.md does not hold the parameter table as 'brio parameters --markdown' prints it"
# a library's refusal names the parameter and the value
expect 2 "rolling=0.5: physics parameter rolling_resistance" -- "$brio" train --set rolling=0.5 --trials 1
expect 2 "servo: expected 'urdf' or a rate in (0, " -- "$brio" train --set servo=0 --trials 1
expect 2 "teacher-rule: expected 'path' or 'speed', got 'fast'" -- "$brio" train --set teacher-rule=fast --trials 1
expect 2 "teacher-rule: speed follows the maze's marked path, and maze 'two-holes' has none" -- "$brio" train --set teacher-rule=speed --set teacher=3 --trials 1
expect 2 "--alpha: expected a value, got ''" -- "$brio" train --alpha '' --trials 1
expect 2 "--trace: expected a value, got ''" -- "$brio" sim --maze classic --tilt 0,1 --seconds 0.1 --trace ''
expect 2 "--out: expected a value, got ''" -- "$brio" train --trials 1 --out=
expect 2 "argument 3 is empty" -- "$brio" maze check ""
}

case_area_tasks() {
# area tasks: reaching the subgoal is a success in training, in evaluations and in brio eval
# (area 1: under the area defaults its first subgoal came within 24 trials in each of seeds 1-10, area 0's within 2
# to 211: docs/results/areas/s7-fmt-a*-runs.csv)
expect 0 "" -- "$brio" train --maze "$areas" --area 1 --seed 1 --trials 40 --measure stable --curve "$work/area-curve.csv" \
  --log "$work/area-log.csv" --out "$work/area.qcon" --json
cp "$work/out" "$work/area-train.json"
python3 -c 'import json,sys,csv
d = json.load(open(sys.argv[1]))
log = list(csv.DictReader(open(sys.argv[2])))
first = next((int(r["trial"]) for r in log if r["end"] == "subgoal"), None)
assert first is not None, "no training trial reached the subgoal"
assert d["first_full_trial"] == first, (d["first_full_trial"], first)
curve = list(csv.DictReader(open(sys.argv[3])))
assert [int(r["trial"]) for r in curve] == list(range(10, 41, 10)), curve
for r in curve:
    assert int(r["starts"]) == 10 and int(r["successes"]) == int(r["success_plays"]), r
    assert int(r["hole_plays"]) + int(r["success_plays"]) + int(r["other_plays"]) == 10, r
' "$work/out" "$work/area-log.csv" "$work/area-curve.csv" || fail "an area run does not count the subgoal as success"
# brio sweep trains the same area task: run 0 (seed 1) reaches the subgoal first at the same trial as brio train
# (alpha 0.04 is the area default, so naming it changes nothing)
expect 0 "" -- "$brio" sweep --param alpha --values 0.04 --area 1 --set maze="$areas" --runs 1 --trials 40 \
  --measure stable --csv "$work/area-sweep.csv" --json
python3 -c 'import json,sys,csv
d = json.load(open(sys.argv[1]))
row = next(csv.DictReader(open(sys.argv[2])))
assert row["first_full_trial"] != "" and int(row["first_full_trial"]) == d["first_full_trial"], (row, d)
' "$work/area-train.json" "$work/area-sweep.csv" || fail "brio sweep --area does not train the area task as brio train does"
expect 2 "--area: maze" -- "$brio" sweep --param alpha --values 0.2 --area 2 --set maze="$areas" --runs 1 --trials 1
expect 0 "" -- "$brio" eval --agent "$work/area.qcon" --starts 10 --json
python3 -c 'import json,sys
e = json.load(open(sys.argv[1]))
assert e["success"] == "subgoal" and e["area"] == 1, e
assert e["successes"] == e["outcomes"]["subgoal"] and e["outcomes"]["lasted"] == 0, e' "$work/out" ||
  fail "brio eval of an area agent does not count the subgoal: $(head -c 300 "$work/out")"
# keep=best: the same training, then the best of its final agent and the agents of its 2 best evaluations on 10
# fresh starts, which brio eval replays with the judging seed; the final agent (area.qcon) does no better there
expect 0 "" -- "$brio" train --maze "$areas" --area 1 --seed 1 --trials 40 --set keep=best:2:10 --out "$work/kept.qcon" \
  --json
cp "$work/out" "$work/kept-train.json"
judging=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["kept"]["judging_seed"])' "$work/kept-train.json")
expect 0 "" -- "$brio" eval --agent "$work/kept.qcon" --seed "$judging" --starts 10 --json
cp "$work/out" "$work/kept-eval.json"
expect 0 "" -- "$brio" eval --agent "$work/area.qcon" --seed "$judging" --starts 10 --json
python3 -c 'import json,sys
t, plain, kept, final = (json.load(open(f)) for f in sys.argv[1:5])
k = t["kept"]
assert t["first_full_trial"] == plain["first_full_trial"] and t["trials"] == plain["trials"], (t, plain)
assert k["starts"] == 10 and k["after_trials"] in (10, 20, 30, 40), k
assert kept["successes"] == k["successes"], (kept["successes"], k)
assert final["successes"] <= k["successes"], (final["successes"], k)
' "$work/kept-train.json" "$work/area-train.json" "$work/kept-eval.json" "$work/out" ||
  fail "keep=best does not keep the best agent on the starts brio eval replays"
expect 2 "keep: expected 1 to 100 candidates" -- "$brio" train --set keep=best:0:10 --trials 1
expect 2 "keep: expected 'last' or 'best:C:N'" -- "$brio" train --set keep=best:3 --trials 1
expect 2 "keep=best: its candidate agents are not kept in checkpoints" -- "$brio" train --set keep=best:3:30 --trials 1 \
  --checkpoint "$work/keep.ckpt"
expect 0 "" -- "$brio" plot --curves "$work/area-curve.csv" --png "$work/area-curve.png"
[ -s "$work/area-curve.png" ] || fail "brio plot wrote no PNG"
expect 2 "not a learning curve" -- "$brio" plot --curves "$work/area-log.csv" --png "$work/x.png"
# every column of a curve is checked, not only the four the plot draws
curve_row() {  # curve_row N SED: the curve with its row N changed by SED
  sed "$1s/$2/" "$work/area-curve.csv" >"$work/bad-curve.csv"
}
curve_row 2 '^\([0-9]*\),\([0-9]*\),/\1,0,'
expect 2 "bad-curve.csv:2: column 'starts': expected a number in [1, 1e+05], got '0'" -- "$brio" plot \
  --curves "$work/bad-curve.csv" --png "$work/x.png"
curve_row 2 ',[^,]*$/,nan'
expect 2 "bad-curve.csv:2: column 'other_mean_steps': expected a number in [0, 1e+06], got 'nan'" -- "$brio" plot \
  --curves "$work/bad-curve.csv" --png "$work/x.png"
curve_row 3 '^[0-9]*,/1,'
expect 2 "bad-curve.csv:3: column 'trial': the trials of a series must rise" -- "$brio" plot \
  --curves "$work/bad-curve.csv" --png "$work/x.png"
[ ! -e "$work/x.png" ] || fail "a refused plot wrote its PNG"
}

# passing_seed: the first of seeds 1 to 3 whose run (brio train ARGS --seed S --json) meets the Python CONDITION on
# its JSON, d (empty if none does)
first_passing_seed() {
  local condition=$1 seed
  shift
  passing_seed=
  for seed in 1 2 3; do
    expect 0 "" -- "$brio" train "$@" --seed "$seed" --json
    if python3 -c "import json,sys
d = json.load(open(sys.argv[1]))
$condition" "$work/out"; then
      passing_seed=$seed
      return
    fi
  done
}

case_lasting_learner() {
# learning that lasts: with the default learner (afterstates, uniform replay, target nets, averaged nets;
# docs/results.md §S3: 8 of 10 selection seeds learnt by trial 300, 18 of 20 held-out seeds within the cap) one of
# seeds 1 to 3 reaches the stable measure by trial 300, and 50 trials after its stable window its agent lasts from
# at least 45 of 50 fresh starts (a rate of 80 % misses all three seeds with a probability of 1 %)
first_passing_seed 'assert d["measure"] == "stable" and d["learner"] == "lasting", d
sys.exit(0 if d["stable_learned_trial"] is not None and d["stable_learned_trial"] + 200 + 50 <= d["trials"] else 1)' \
  --trials 550 --keep-going --out "$work/lasting.qcon"
stable_seed=$passing_seed
[ -n "$stable_seed" ] || fail "none of seeds 1 to 3 reached the stable measure by trial 300"
expect 0 "" -- "$brio" eval --agent "$work/lasting.qcon" --starts 50 --seed 99 --json
python3 -c 'import json,sys
e = json.load(open(sys.argv[1]))
assert e["successes"] >= 45, e["outcomes"]' "$work/out" ||
  fail "the stable agent lasts from fewer than 45 of 50 fresh starts"
}

case_areas_learn() {
# areas learn too: under the area defaults (actions every 0.025 s, gamma 0.985, a lesson every 10th trial) both areas
# of the format example with their entries are stable within 300 trials on 49 of 50 seeds each (docs/results.md
# S20), so in each area one of seeds 1 to 3 reaches the stable measure by trial 300 (a rate of 80 % misses all three
# with a probability of 1 %), and its agent succeeds from at least 45 of 50 fresh starts
entries="$(dirname "$0")/data/two-areas-entries.maze"
for area in 0 1; do
  first_passing_seed 'assert d["measure"] == "stable" and d["area"] == '"$area"', d
sys.exit(0 if d["stable_learned_trial"] is not None and d["stable_learned_trial"] <= 300 else 1)' \
    --maze "$entries" --area "$area" --trials 500 --out "$work/area-stable.qcon"
  area_seed=$passing_seed
  [ -n "$area_seed" ] || fail "area $area: none of seeds 1 to 3 reached the stable subgoal measure by trial 300"
  expect 0 "" -- "$brio" eval --agent "$work/area-stable.qcon" --starts 50 --seed 99 --json
  python3 -c 'import json,sys
e = json.load(open(sys.argv[1]))
assert e["success"] == "subgoal" and e["successes"] >= 45, e["outcomes"]' "$work/out" ||
    fail "area $area: the stable agent reaches the subgoal from fewer than 45 of 50 fresh starts"
done
expect 2 "--measure" -- "$brio" train --measure sometimes --trials 1
expect 2 "--learner: expected 'lasting' or 'thesis', got 'mine'" -- "$brio" train --learner mine --trials 1
expect 2 "--learner" -- "$brio" sweep --param alpha --values 0.2 --runs 1 --trials 1 --learner mine
}

case_seeds_and_divergence() {
# seeds are whole numbers from 0 to 2^64 - 1: no wrap of -1, no clamp of 2^64
expect 2 "expected a whole number from 0 to 18446744073709551615, got '-1'" -- "$brio" train --seed -1 --trials 1
expect 2 "got '18446744073709551616'" -- "$brio" train --seed 18446744073709551616 --trials 1
expect 2 "--seed" -- "$brio" sweep --param alpha --values 0.2 --runs 1 --trials 1 --seed 1.5
expect 0 "" -- "$brio" train --seed 18446744073709551615 --trials 1 --json
python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["seed"] == 18446744073709551615' "$work/out" ||
  fail "the largest seed did not arrive intact"
# a learner that diverges is an unstable run (exit 1) that says so and names the learning rate, not bad input
expect 1 "learning diverged" -- "$brio" train --alpha 100 --trials 50
grep -q "alpha 100" "$work/err" || fail "the divergence message does not name the learning rate: $(cat "$work/err")"
# in a sweep a diverged run is a result: its row says in which trial and after how many updates, the summary counts
# it, the text says so, the plot marks it, and the sweep goes on (exit 0); --fail-on-divergence stops it (exit 1)
expect 0 "" -- "$brio" sweep --param alpha --values 0.01,100 --runs 2 --trials 30 --steps 100 --csv "$work/div.csv" \
  --summary "$work/div-summary.csv" --plot "$work/div.png"
grep -q "2 run(s) diverged" "$work/out" || fail "the sweep's text does not count the diverged runs: $(cat "$work/out")"
python3 - "$work/div.csv" "$work/div-summary.csv" <<'PY' || fail "the diverged runs are not recorded as such"
import csv, sys
runs = list(csv.DictReader(open(sys.argv[1])))
summary = {r["value"]: r for r in csv.DictReader(open(sys.argv[2]))}
assert len(runs) == 4, runs
for r in runs:
    if r["value"] == "100":
        # alpha 100 overflows within its first trials: the trial it diverged in ends the run
        t = int(r["diverged_trial"])
        assert 1 <= t <= 30 and r["trials"] == r["diverged_trial"] and int(r["diverged_updates"]) >= 1, r
        assert r["greedy_learned_trial"] == "" and r["stable_learned_trial"] == "", r
    else:
        assert r["diverged_trial"] == "" and r["diverged_updates"] == "", r
assert summary["100"]["diverged"] == "2" and summary["0.01"]["diverged"] == "0", summary
# never having learnt, both count as the cap
assert float(summary["100"]["stable_mean"]) == 30.0, summary["100"]
PY
[ -s "$work/div.png" ] || fail "the plot of a sweep with diverged runs was not written"
expect 1 "alpha=100, seed 1" -- "$brio" sweep --param alpha --values 100 --runs 1 --trials 50 --fail-on-divergence
# a sweep without a diverged run writes the columns it always wrote
expect 0 "" -- "$brio" sweep --param alpha --values 0.01 --runs 1 --trials 5 --steps 50 --csv "$work/calm.csv" \
  --summary "$work/calm-summary.csv"
head -1 "$work/calm.csv" | grep -qx "param,value,run,seed,first_full_trial,greedy_learned_trial,trials,actions,physics_steps,stable_learned_trial" ||
  fail "a calm sweep's runs CSV has other columns: $(head -1 "$work/calm.csv")"
! grep -q diverged "$work/calm-summary.csv" || fail "a calm sweep's summary counts diverged runs"
}

# a run that does not learn within its cap is a result: exit 0, "not learnt", and its best evaluation, which the
# trial log's greedy column shows too (the most plays passed, the first such evaluation on a tie)
case_not_learnt_reports_best() {
expect 0 "" -- "$brio" train --trials 40 --steps 300 --log "$work/short.csv" --json
python3 - "$work/out" "$work/short.csv" <<'PY' || fail "--json's best_evaluation is not the trial log's best evaluation"
import csv, json, sys
d = json.load(open(sys.argv[1]))
rows = [r for r in csv.DictReader(open(sys.argv[2])) if r["greedy_full_of_starts"] != ""]
best = max(rows, key=lambda r: (int(r["greedy_full_of_starts"]), -int(r["trial"])))
assert d["stable_learned_trial"] is None, d
assert d["best_evaluation"] == {"after_trials": int(best["trial"]), "successes": int(best["greedy_full_of_starts"]),
                                "starts": 10}, (d["best_evaluation"], best)
PY
best=$(python3 -c 'import json,sys; b=json.load(open(sys.argv[1]))["best_evaluation"]
print(b["successes"], "of 10 starts after trial", b["after_trials"])' "$work/out")
# the same run as text
expect 0 "" -- "$brio" train --trials 40 --steps 300
grep -qx "stable: not learnt within 40 trials; best evaluation: $best" "$work/out" ||
  fail "the text does not say 'not learnt' with the best evaluation ($best): $(tail -2 "$work/out")"
expect 0 "" -- "$brio" train --trials 3 --steps 300 --measure first-pass
grep -q "^first-pass: not learnt within 3 trials; no greedy evaluation ran" "$work/out" ||
  fail "a first-pass run without evaluations does not say so: $(tail -2 "$work/out")"
}

case_stalled_seed_restarts() {
# seed 9 is one of the choice seeds that never reached the stable measure (docs/results.md §S21: its greedy policy
# passed 4 of 10 starts from trial 10 to 380, then none to the cap): with averaging from the initial nets and no
# restarts it has not learnt by trial 250; the defaults (bias-corrected averaging, a restart after 100 trials
# without a passing evaluation, §S23) start it again at trial 100 and it reaches the stable measure within the cap
expect 0 "" -- "$brio" train --seed 9 --trials 250 --set average=0.000003 --set restart=off --json
python3 -c 'import json,sys; d = json.load(open(sys.argv[1]))
assert d["stable_learned_trial"] is None and "restarts" not in d, d
assert d["best_evaluation"]["successes"] < 9, d["best_evaluation"]' "$work/out" ||
  fail "seed 9 learnt without the fix, or its best evaluation passed: $(grep -A4 best_evaluation "$work/out" | tr -d ' \n')"
expect 0 "" -- "$brio" train --seed 9 --json
python3 -c 'import json,sys; d = json.load(open(sys.argv[1]))
assert d["stable_learned_trial"] is not None, d
# no evaluation of the first attempt passed, so it started again after exactly 100 trials
assert d["restarts"] and d["restarts"][0] == 100, d["restarts"]
assert d["stable_learned_trial"] > d["restarts"][-1], d' "$work/out" ||
  fail "seed 9 under the defaults: $(grep -E 'stable_learned|restarts' -A2 "$work/out" | tr -d ' \n')"
}

case_outputs_not_inputs() {
# an output that is an input, or another output, is refused before anything is written (compared by device and
# inode, so a link or another spelling of the path is caught too), and the input is left as it was
cp "$(dirname "$0")/../libbrio/data/mazes/two-holes.maze" "$work/in.maze"
cp "$work/in.maze" "$work/in.orig"
ln -s "$work/in.maze" "$work/link.csv"
expect 2 "--trace $work/in.maze is the same file as --maze" -- "$brio" sim --maze "$work/in.maze" --tilt 0,1 --seconds 1 \
  --trace "$work/in.maze"
expect 2 "is the same file as --maze" -- "$brio" sim --maze "$work/in.maze" --tilt 0,1 --seconds 1 --trace "$work/link.csv"
expect 2 "is the same file as --maze" -- "$brio" sim --maze "$work/in.maze" --tilt 0,1 --seconds 1 \
  --trace "$work/../$(basename "$work")/in.maze"
expect 2 "--out $work/in.maze is the same file as --maze" -- "$brio" train --maze "$work/in.maze" --trials 2 \
  --out "$work/in.maze"
expect 2 "--log $work/in.maze is the same file as --maze" -- "$brio" train --maze "$work/in.maze" --trials 2 \
  --log "$work/in.maze"
expect 2 "is the same file as --values" -- "$brio" sweep --param maze --values "$work/in.maze" --runs 1 --trials 2 \
  --csv "$work/in.maze"
expect 2 "name the same file" -- "$brio" train --trials 2 --out "$work/same" --log "$work/same"
expect 2 "name the same file" -- "$brio" sweep --param alpha --values 0.2 --runs 1 --trials 2 --csv "$work/s.csv" \
  --summary "$work/s.csv"
cmp -s "$work/in.maze" "$work/in.orig" || fail "a refused command changed its input"
[ ! -e "$work/same" ] && [ ! -e "$work/s.csv" ] || fail "a refused command wrote an output"
}

case_fifo_inputs() {
# a FIFO given as a maze is refused at once instead of blocking
mkfifo "$work/f.maze"
expect 2 "not a regular file" -- timeout 20 "$brio" maze check "$work/f.maze"
expect 2 "not a regular file" -- timeout 20 "$brio" sim --maze "$work/f.maze" --tilt 0,1 --seconds 1
}

case_agent_records() {
# an agent of the thesis's learner for the changed-file cases below
expect 0 "" -- "$brio" train "${thesis[@]}" --seed 1 --trials 20 --out "$work/agent1.qcon"
# an agent remembers its maze: a changed maze file is refused, --maze plays it anyway with a warning
cp "$(dirname "$0")/../libbrio/data/mazes/two-holes.maze" "$work/mine.maze"
expect 0 "" -- "$brio" train --maze "$work/mine.maze" --seed 1 --trials 3 --out "$work/mine.qcon"
sed -i 's/^name .*/name changed/' "$work/mine.maze"
expect 2 "is not the one the agent was trained on" -- "$brio" eval --agent "$work/mine.qcon" --starts 1
expect 0 "playing on it as asked" -- "$brio" eval --agent "$work/mine.qcon" --maze "$work/mine.maze" --starts 1
# an area agent played on a maze without its area: the file's record is named, not an --area never given
expect 0 "" -- "$brio" train --maze classic --area 5 --seed 1 --trials 2 --steps 20 --out "$work/a5.qcon"
expect 2 "a5.qcon: the area it was trained on is not there: maze 'two-holes' has 0 areas (0-based), no area 5; pass --area K" -- \
  "$brio" eval --agent "$work/a5.qcon" --maze two-holes --starts 1
! grep -q -- "--area 5" "$work/err" || fail "the refusal blames an --area that was never given: $(cat "$work/err")"
expect 2 "--area: maze 'two-holes' has 0 areas (0-based), no area 3" -- "$brio" eval --agent "$work/a5.qcon" \
  --maze two-holes --area 3 --starts 1
# an agent file of format 1 has no task record: it still plays, with a warning
sed -e 's/^qcon-agent 3$/qcon-agent 1/' -e '/^metadata /d' -e '/^meta /d' -e '/^checksum /d' "$work/agent1.qcon" >"$work/old.qcon"
expect 0 "its task is unknown" -- "$brio" eval --agent "$work/old.qcon" --starts 1
# a digit changed in a saved agent: refused by its checksum, with file and line
awk '/^net 0 layer 0 weights/ && !done {
  c = substr($0, length($0), 1); $0 = substr($0, 1, length($0) - 1) (c == "9" ? "8" : c + 1); done = 1 } { print }' \
  "$work/agent1.qcon" >"$work/flipped.qcon"
cmp -s "$work/agent1.qcon" "$work/flipped.qcon" && fail "the flipped agent is the same as the saved one"
expect 2 "flipped.qcon:$(wc -l <"$work/agent1.qcon"): error: checksum" -- "$brio" eval --agent "$work/flipped.qcon" --starts 1
}

case_value_clashes() {
expect 2 "alpha" -- "$brio" sweep --param alpha --values 0.2,-1 --runs 1
expect 2 "empty value" -- "$brio" sweep --param alpha --values 0.2,,0.3 --runs 1
# a value that clashes with the rest of the task is refused before any run, and nothing is written
expect 2 "step=0.003: task: action_period" -- "$brio" sweep --param step --values 0.001,0.003 --runs 1 --trials 2 \
  --set max-step=0 --csv "$work/clash.csv"
[ ! -e "$work/clash.csv" ] || fail "a refused sweep wrote its CSV"
# ... and so is a step that the default longest adaptive step (10 ms) is no whole multiple of
expect 2 "step=0.003: physics parameter max_time_step" -- "$brio" sweep --param step --values 0.001,0.003 --runs 1 \
  --trials 2 --csv "$work/clash.csv"
[ ! -e "$work/clash.csv" ] || fail "a refused sweep wrote its CSV"
expect 2 "step=0.05: physics parameter time_step" -- "$brio" sweep --param step --values 0.001,0.05 --runs 1
expect 2 "explore: expected 'boltzmann'" -- "$brio" sweep --param explore --values boltzmann,epsilon-greedy --runs 1
expect 2 "explore=epsilon-greedy:1.5: qcon config: epsilon must be in [0, 1]" -- "$brio" train --set explore=epsilon-greedy:1.5 --trials 1
expect 2 "epsilon-persistent:EPSILON:LONGEST', got 'epsilon-persistent:0.1'" -- "$brio" train --set explore=epsilon-persistent:0.1 --trials 1
expect 2 "persistence must be in 1..10000" -- "$brio" train --set explore=epsilon-persistent:0.1:0 --trials 1
expect 0 "" -- "$brio" train --set explore=epsilon-persistent:0.1:50 --trials 2 --steps 20
# the physics' bound on solver work (at most 100000 solver steps per simulated second) and the servo's (100 rad/s)
expect 2 "step=1e-9: physics parameter time_step = 1e-09 s is finer than 1e-05 s, the bound of 100000 solver steps" \
  -- "$brio" train --set step=1e-9 --trials 1
expect 2 "--servo: expected 'urdf' or a rate in (0, 5729.5779513082325] deg/s (100 rad/s), got '1e9'" -- \
  "$brio" train --servo 1e9 --trials 1
expect 2 "servo: expected 'urdf' or a rate in" -- "$brio" sweep --param servo --values 60,-1 --runs 1
expect 0 "" -- "$brio" train --servo 5000 --trials 1 --steps 20
# a parameter's flag is named as the user typed it, with the value a library refused
expect 2 "--advantage 1e308: qcon config: advantage_scale must be in [0.001, 1]" -- "$brio" train --advantage 1e308 \
  --trials 1
expect 2 "--alpha: '-inf' is not a finite number" -- "$brio" train --alpha -inf --trials 1
# the stable measure needs 9 successes per evaluation: fewer starts could never meet it
expect 2 "--eval-starts: the stable measure needs 9 successes per evaluation" -- "$brio" train --eval-starts 5 --trials 1
expect 0 "" -- "$brio" train --eval-starts 5 --measure first-pass --trials 1 --steps 20
expect 2 "--trials: expected 1 to 1000000, got 0" -- "$brio" train --trials 0
}

# typed options read numbers as --set does: decimal only (CLI11 alone reads 0x10 as 16), finite; a swept parameter
# is not --set too; the random baseline writes no agent, log or curve, so it takes none of their options
case_options_mean_what_they_say() {
for bad in 0x10 0b11 0o7 1e1 +5; do
  expect 2 "--trials: expected a whole decimal number, got '$bad'" -- "$brio" train --trials "$bad"
done
for bad in nan inf 0x1p3; do
  expect 2 "expected a finite decimal number, got '$bad'" -- "$brio" sim --maze classic --seconds "$bad"
done
expect 2 "--set alpha=0.5: alpha is the swept parameter" -- "$brio" sweep --param alpha --values 0.1,0.2 --runs 1 \
  --set alpha=0.5
for option in --out --log --curve; do
  expect 2 "--random-policy: learns nothing, so it takes no $option" -- "$brio" train --random-policy 5 \
    "$option" "$work/never"
  [ ! -e "$work/never" ] || fail "train --random-policy $option wrote its file"
done
expect 2 "--random-policy: learns nothing, so it takes no --run-dir" -- "$brio" train --random-policy 5 \
  --run-dir "$work/never-run"
expect 0 "" -- "$brio" train --trials 2 --steps 20 --seed 12
# the value that failed, as given, beside limits printed as they are
expect 2 "--tilt: 3.0000001 deg is outside the roll limits [-3, 3] deg" -- "$brio" sim --maze classic \
  --tilt 3.0000001,0 --seconds 1
# an advantage so small that 1/K overflows is a bad value (exit 2), not a divergence found after the work
expect 2 "advantage_scale must be in [0.001, 1]" -- "$brio" train --set advantage=1e-320 --trials 5
}

run_case
