#!/usr/bin/env bash
# the whole board from the command line, one case at a time (test_cli_board.sh BRIO CASE): areas along the path, the
# path-following baseline, committees trained on every area (the kept one of several), brio play, and their
# refusals. (the cases' bodies are not indented: some hold Python programs)
set -uo pipefail
brio="$1"
case_name="$2"
test_name="test_cli_board.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
areas="$(dirname "$0")/data/two-areas.maze"

# the format example cut into areas of one reachable hole each, as the committee cases train on
cut_maze() { expect 0 "" -- "$brio" maze regions "$areas" --out "$work/cut.maze" --max-holes 1; }

case_areas_along_the_path() {
# areas along the path: at most two reachable holes each, chained from the start to the goal, as shipped
expect 0 "" -- "$brio" maze regions classic --json
python3 - "$work/out" <<'PY' || fail "maze regions classic --json does not chain areas of at most two holes"
import json, sys
d = json.load(open(sys.argv[1]))
a = d["areas"]
assert len(a) >= 10 and all(len(x["holes"]) <= 2 for x in a)
assert all(a[k]["entry_m"] == a[k - 1]["subgoal_m"] for k in range(1, len(a)))
assert abs(a[-1]["path_to_m"] - d["path_length_m"]) < 2e-3
PY
expect 0 "" -- "$brio" maze regions "$areas" --out "$work/cut.maze" --max-holes 1
expect 0 "" -- "$brio" maze check "$work/cut.maze"
grep -q "^# a short corridor with a kink" "$work/cut.maze" || fail "maze regions --out lost the file's comments"
[ "$(grep -c '^area ' "$work/cut.maze")" -ge 2 ] || fail "maze regions --out wrote fewer than two areas"
expect 0 "" -- "$brio" maze regions "$work/cut.maze" --from-file
expect 2 "has no marked path" -- "$brio" maze regions two-holes
expect 2 "keeps to 0 reachable holes" -- "$brio" maze regions classic --max-holes 0 --out "$work/none.maze"
[ ! -e "$work/none.maze" ] || fail "a refused maze regions wrote its maze"
expect 2 "--from-file: maze 'two-holes' has no areas" -- "$brio" maze regions two-holes --from-file
if command -v gnuplot >/dev/null; then
  expect 0 "" -- "$brio" maze regions medium --png "$work/regions.png"
  [ -s "$work/regions.png" ] || fail "maze regions --png wrote no picture"
fi
}

case_follow_path_and_refusals() {
# a single agent (not a committee) for the refusals below
expect 0 "" -- "$brio" train --trials 1 --steps 5 --out "$work/agent1.qcon"
cut_maze
# the whole board: the path-following baseline, a committee trained on every area, refusals
expect 0 "" -- "$brio" play --follow-path --maze easy --episodes 2 --max-actions 60 --trace "$work/play.csv" --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["episodes"] == 2 and d["timeouts"] == 2 and 0 < d["mean_progress"] < 1' \
  "$work/out" || fail "play --follow-path --json is not the expected summary"
[ "$(wc -l <"$work/play.csv")" -eq 121 ] || fail "play --trace does not hold one row per action"
expect 2 "one of the two" -- "$brio" play --episodes 1
expect 2 "one of the two" -- "$brio" play --follow-path --agent "$work/agent1.qcon" --episodes 1
expect 2 "not a committee" -- "$brio" play --agent "$work/agent1.qcon" --episodes 1
expect 2 "--log: not with --all-areas" -- "$brio" train --maze "$work/cut.maze" --all-areas --out "$work/c.qcon" --log "$work/l.csv"
expect 2 "has no areas" -- "$brio" train --maze two-holes --all-areas --out "$work/c.qcon"
expect 2 "--handover-rounds: only with --all-areas" -- "$brio" train --handover-rounds 1 --trials 1
expect 2 "--handover-check: only with --all-areas" -- "$brio" train --handover-check off --trials 1
expect 2 "--committees: only with --all-areas" -- "$brio" train --committees 2 --trials 1
expect 2 "--handover-check" -- "$brio" train --maze "$work/cut.maze" --all-areas --handover-check maybe --out "$work/c.qcon"
expect 2 "--out names the committee file" -- "$brio" train --maze "$work/cut.maze" --all-areas
}

case_handover_rounds_and_play() {
cut_maze
# every round of retraining plays the board 100 times (the slow part of these runs): one round and one polish round here, none below
# (the same committee on 1 and 2 threads: test_committee_threads.sh)
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 3 --steps 40 --handover-rounds 1 --polish-rounds 1 --speed-rounds 1 --handover-play-actions 200 --jobs 1 --out "$work/c1.qcon" --json
# one play per round (0: after the first training); the committee kept is the round with the most goals, then progress
python3 - "$work/out" <<'PY' || fail "train --all-areas --json does not list the hand-over rounds' plays and the kept one"
import json, sys
d = json.load(open(sys.argv[1]))
r = d["handover_round_plays"]
assert [x["round"] for x in r] == list(range(len(r))) and 1 <= len(r) <= 3, r
assert r[0]["retrained"] == [] and all(set(x["reverted"]) <= set(x["retrained"]) for x in r), r
assert all(x["episodes"] == 100 and 0 <= x["goals"] <= 100 and 0 <= x["mean_progress"] <= 1 for x in r), r
# a speed round runs only once the best committee so far reached the goal in all 100 episodes (rare in so short a
# training), retrains one area, and is kept only with no fewer goals
plain = [i for i in range(len(r)) if not r[i]["speed"]]
best = max(plain, key=lambda i: (r[i]["goals"], r[i]["mean_progress"], -i))
assert d["speed_rounds"] == 1 and sum(x["speed"] for x in r) <= 1, r
for i in range(len(r)):
    if r[i]["speed"]:
        assert r[best]["goals"] == 100 and r[i]["from"] == best and len(r[i]["retrained"]) == 1, r
        old, new = r[i]["candidate_goals"]
        slow, fast = r[i]["candidate_mean_goal_time_s"]
        assert r[i]["goals"] == new and (r[i]["reverted"] == r[i]["retrained"]) == (new < old or fast >= slow), r
speed_kept = [i for i in range(len(r)) if r[i]["speed"] and not r[i]["reverted"]]
assert d["kept_round"] == (speed_kept[-1] if speed_kept else best) and d["handover_play_actions"] == 200, (d["kept_round"], r)
# every hand-over round starts from the round before it (--handover-from last, the default); a polish round from
# the best round before it, and it retrains one area, put back by no local test
key = lambda i: (r[i]["goals"], r[i]["mean_progress"], -i)
assert d["handover_from"] == "last" and d["polish_rounds"] == 1 and r[0]["from"] is None, r
assert all(r[i]["from"] == i - 1 for i in range(1, len(r)) if not r[i]["polish"]), r
assert all(r[i]["from"] == max(range(i), key=key) and len(r[i]["retrained"]) == 1 and r[i]["reverted"] == []
           for i in range(1, len(r)) if r[i]["polish"]), r
assert [x["polish"] for x in r if not x["speed"]] == [False, False, True][:len(plain)], r
assert d["polish_pick"] == "area" and all(x["candidate_goals"] == [] for x in r if not x["speed"]), r
# the kept committee's own plays are the kept round's; the weak areas are exactly those whose last evaluation passed
# fewer than 9 of 10 or that lost a ball they took in those plays (listed in area order)
k = d["kept_play"]
assert k["round"] == d["kept_round"] and k["goals"] == r[d["kept_round"]]["goals"] and k["episodes"] == 100, k
short = {a["area"] for a in d["areas"] if a["last_evaluation_successes"] * 10 < 9 * a["last_evaluation_starts"]}
weak = d["weak_areas"]
assert [w["area"] for w in weak] == sorted(w["area"] for w in weak), weak
assert short <= {w["area"] for w in weak}, (short, weak)
assert all(w["area"] in short or 0 < w["lost"] <= w["took"] for w in weak), weak
PY
grep -q '^kind committee' "$work/c1.qcon" || fail "train --all-areas did not write a committee file"
expect 0 "" -- "$brio" play --agent "$work/c1.qcon" --episodes 3 --max-actions 40 --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["episodes"] == 3 and d["player"] == "committee" and d["areas"][0]["entered"] == 3' \
  "$work/out" || fail "play --agent --json is not the expected summary"
cp "$work/out" "$work/play1.json"
expect 0 "" -- "$brio" play --agent "$work/c1.qcon" --episodes 3 --max-actions 40 --json
cmp -s "$work/out" "$work/play1.json" || fail "two plays of the same committee and seed differ"
}

case_speed_rounds() {
cut_maze
# --speed-rounds: this first training reaches the goal in all 100 episodes, so both speed rounds run; each retrains
# one area of the kept committee, plays old and new on the same episodes, and keeps the new one exactly when it
# reaches the goal no less often there and faster; an area is not tried twice without a gain between
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 200 --seed 1 --handover-rounds 2 --polish-rounds 1 --speed-rounds 2 --jobs 1 --out "$work/cs.qcon" --json
python3 - "$work/out" <<'PY' || fail "train --speed-rounds does not keep exactly the faster, no less safe committees"
import json, sys
d = json.load(open(sys.argv[1]))
r = d["handover_round_plays"]
speed = [x for x in r if x["speed"]]
assert d["speed_rounds"] == 2 and r[0]["goals"] == 100 and len(speed) == 2, r
kept = 0
for x in speed:
    old, new = x["candidate_goals"]
    slow, fast = x["candidate_mean_goal_time_s"]
    assert x["from"] == kept and len(x["retrained"]) == 1 and x["goals"] == new, x
    better = new >= old and fast < slow
    assert (x["reverted"] == []) == better, x
    if better:
        kept = x["round"]
if not any(x["reverted"] == [] for x in speed):
    assert speed[0]["retrained"] != speed[1]["retrained"], speed
assert d["kept_round"] == kept, (d["kept_round"], r)
PY
}

case_polish_pick_board() {
cut_maze
# --polish-pick board: a polish round's seed runs each play the board, and the one with the most goals is kept
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 3 --steps 40 --handover-rounds 1 --polish-rounds 1 --polish-pick board --area-seeds 2 --handover-play-actions 200 --jobs 2 --out "$work/c1b.qcon" --json
python3 - "$work/out" <<'PY' || fail "train --polish-pick board does not keep the seed run whose committee reached the goal most often"
import json, sys
d = json.load(open(sys.argv[1]))
r = d["handover_round_plays"]
assert d["polish_pick"] == "board" and d["area_seeds"] == 2, d
assert all(x["candidate_goals"] == [] for x in r if not x["polish"]) and r[-1]["polish"], r
for x in r:
    if x["polish"]:
        assert len(x["candidate_goals"]) == 2 and x["goals"] == max(x["candidate_goals"]), x
PY
}

case_committee_options() {
cut_maze
expect 2 "--polish-pick: only with --all-areas" -- "$brio" train --polish-pick board --trials 1
expect 2 "--handover-play-actions: expected 1 to 1000000" -- "$brio" train --maze "$work/cut.maze" --all-areas --handover-play-actions 0 --out "$work/c0.qcon"
expect 2 "--handover-play-actions: only with --all-areas" -- "$brio" train --handover-play-actions 5 --trials 1
expect 2 "--handover-from: only with --all-areas" -- "$brio" train --handover-from last --trials 1
expect 2 "--polish-rounds: only with --all-areas" -- "$brio" train --polish-rounds 2 --trials 1
expect 2 "--speed-rounds: only with --all-areas" -- "$brio" train --speed-rounds 2 --trials 1
expect 2 "--speed-rounds" -- "$brio" train --maze "$work/cut.maze" --all-areas --speed-rounds 101 --out "$work/c0.qcon"
expect 2 "--handover-from" -- "$brio" train --maze "$work/cut.maze" --all-areas --handover-from worst --out "$work/c0.qcon"
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 3 --steps 40 --handover-check off --handover-rounds 0 --out "$work/c3.qcon" --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["handover_check"] is False, d' "$work/out" \
  || fail "train --all-areas --handover-check off --json does not say so"
}

case_leave_margin() {
cut_maze
# a leave margin widens every region of the committee by as much (state units: 10 per metre), origins unchanged
quick=(train --maze "$work/cut.maze" --all-areas --trials 1 --steps 10 --handover-check off --handover-rounds 0)
expect 0 "" -- "$brio" "${quick[@]}" --set leave-margin=0 --out "$work/m0.qcon"
expect 0 "" -- "$brio" "${quick[@]}" --set leave-margin=0.004 --out "$work/m4.qcon"
python3 - "$work/m0.qcon" "$work/m4.qcon" <<'PY' || fail "a leave margin of 4 mm does not widen the regions by 0.04"
import sys
def regions(path):
    out, name = {}, None
    for line in open(path):
        w = line.split()
        if w and w[0] == "region":
            name = w[1]
            out[name] = {}
        elif name and w and w[0] in ("lo", "hi", "origin"):
            out[name][w[0]] = [float(x) for x in w[1:]]
        elif w and w[0] == "agent":
            name = None
    return out
a, b = regions(sys.argv[1]), regions(sys.argv[2])
assert a.keys() == b.keys() and len(a) >= 2, (a, b)
for n in a:
    assert all(abs(x - 0.04 - y) < 1e-12 for x, y in zip(a[n]["lo"], b[n]["lo"])), n
    assert all(abs(x + 0.04 - y) < 1e-12 for x, y in zip(a[n]["hi"], b[n]["hi"])), n
    assert a[n]["origin"] == b[n]["origin"], n
PY
}

case_handover_check_and_record() {
cut_maze
# the hand-over check's length: 20 actions unless asked, said in --json; other lengths are accepted, 0 is not
short=(train --maze "$work/cut.maze" --all-areas --trials 3 --steps 20 --handover-rounds 0)
expect 0 "" -- "$brio" "${short[@]}" --out "$work/h.qcon" --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["handover_check_actions"] == 20, d' \
  "$work/out" || fail "train --all-areas --json does not give the hand-over check's 20 actions"
expect 0 "" -- "$brio" "${short[@]}" --handover-check-actions 20 --out "$work/h20.qcon"
cmp -s "$work/h.qcon" "$work/h20.qcon" || fail "--handover-check-actions 20 is not the default"
expect 0 "" -- "$brio" "${short[@]}" --handover-check-actions 200 --out "$work/h200.qcon" --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["handover_check_actions"] == 200, d' \
  "$work/out" || fail "train --all-areas --handover-check-actions 200 --json does not say so"
expect 2 "--handover-check-actions" -- "$brio" "${short[@]}" --handover-check-actions 0 --out "$work/h0.qcon"
expect 2 "--handover-check-actions: only with --all-areas" -- "$brio" train --handover-check-actions 5 --trials 1
# a wall hold is part of the committee's task record (older records read as none); 0, the default, changes nothing
expect 0 "" -- "$brio" "${short[@]}" --set wall-hold=0 --out "$work/w0.qcon"
cmp -s "$work/h.qcon" "$work/w0.qcon" || fail "--set wall-hold=0 is not the default committee"
expect 0 "" -- "$brio" "${short[@]}" --set wall-hold=0.003 --out "$work/w3.qcon"
grep -q '^meta brio.task.wall_hold 0.003' "$work/w3.qcon" || fail "the committee's task record lacks its wall hold"
expect 2 "wall_hold" -- "$brio" "${short[@]}" --set wall-hold=0.06 --out "$work/w6.qcon"
[ ! -e "$work/w6.qcon" ] || fail "a refused wall hold left a committee file"
# the two hand-over rules are part of the task record too, on for areas unless turned off; bad values are refused
grep -q '^meta brio.task.handover_inside_next on' "$work/h.qcon" || fail "the task record lacks handover_inside_next on"
grep -q '^meta brio.task.handover_stop_margin 0.002' "$work/h.qcon" || fail "the task record lacks handover_stop_margin"
expect 0 "" -- "$brio" "${short[@]}" --set handover-inside=off --set handover-stop=off --out "$work/r.qcon"
grep -q '^meta brio.task.handover_inside_next off' "$work/r.qcon" || fail "handover-inside=off is not recorded"
grep -q '^meta brio.task.handover_stop_margin off' "$work/r.qcon" || fail "handover-stop=off is not recorded"
expect 2 "handover-inside" -- "$brio" "${short[@]}" --set handover-inside=maybe --out "$work/r2.qcon"
expect 2 "handover_stop_margin" -- "$brio" "${short[@]}" --set handover-stop=-0.001 --out "$work/r3.qcon"
}

case_committees_judged() {
cut_maze
# two committees judged on episodes of their own: the kept one is the committee its seed trains alone
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 3 --steps 40 --seed 4 --committees 2 --handover-rounds 0 --handover-play-actions 200 --out "$work/c4.qcon" --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); c=d["committees"]; assert [x["seed"] for x in c] == [4, 5] and d["seed"] in (4, 5) and all(x["episodes"] == 100 for x in c), d' \
  "$work/out" || fail "train --committees 2 --json does not list the two judged committees"
kept=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seed"])' "$work/out")
expect 0 "" -- "$brio" train --maze "$work/cut.maze" --all-areas --trials 3 --steps 40 --seed "$kept" --handover-rounds 0 --out "$work/c5.qcon"
cmp -s "$work/c4.qcon" "$work/c5.qcon" || fail "the kept committee is not the one its seed trains alone"
}

case_planner_plays_to_the_goal() {
# the path-speed planner reaches easy's goal from every start, no faster than the rolling law allows: from rest at
# most 3 deg, 5/7 g sin 3 deg, over the straight line from start to goal; the same seed plays the same episodes;
# with --rollouts it gets there sooner
local dist
dist=$(python3 - "$(dirname "$0")/../libbrio/data/mazes/easy.maze" <<'PY'
import math, sys
for line in open(sys.argv[1]):
    w = line.split()
    if w and w[0] == "start":
        start = (float(w[1]), float(w[2]))
    if w and w[0] == "goal":
        goal = (float(w[1]), float(w[2]))
print(math.dist(start, goal))
PY
)
expect 0 "" -- "$brio" plan --maze easy --episodes 3 --json
cp "$work/out" "$work/plan1.json"
python3 - "$work/out" "$dist" <<'PY' || fail "brio plan did not play easy to its goal within the physics"
import json, math, sys
d = json.load(open(sys.argv[1]))
a = 5 / 7 * 9.81 * math.sin(math.radians(3))
floor = math.sqrt(2 * float(sys.argv[2]) / a)
assert d["goals"] == 3 and d["shortcuts"] == 0, d
assert all(e["end"] == "goal" for e in d["per_episode"]), d["per_episode"]
assert d["best_goal_time_s"] > floor, (d["best_goal_time_s"], floor)
assert d["mechanism"]["tilt_limit_deg"] == 3.0 and d["control_rate_hz"] == 55.0
assert d["floors"]["stop_at_corners_s"] > d["floors"]["wall_at_corners_s"] > 0
PY
expect 0 "" -- "$brio" plan --maze easy --episodes 3 --json
cmp -s "$work/out" "$work/plan1.json" || fail "brio plan: the same seed played other episodes"
expect 0 "" -- "$brio" plan --maze easy --episodes 1 --urdf real
grep -q "real mechanism: +-8.00 deg" "$work/out" || fail "brio plan --urdf real did not play the real mechanism"
# by the thesis's four actions (0.1 deg per 25 ms, as the areas' QCONs act) the tilt turns at most 4 deg/s on each
# joint: the ball's acceleration then changes by at most sqrt(2) 5/7 g 4 deg/s per second, so from rest it needs
# at least (6 d / j)^(1/3) to cover the start-goal distance d, besides sqrt(2 d / a)
expect 0 "" -- "$brio" plan --maze easy --episodes 1 --actions discrete --control-rate 40 --braking 0.9 \
  --corner-speed 0.1 --lead 0.02 --json
python3 - "$work/out" "$dist" <<'PY' || fail "brio plan --actions discrete did not play easy to its goal within the physics"
import json, math, sys
d = json.load(open(sys.argv[1]))
dist = float(sys.argv[2])
a = 5 / 7 * 9.81 * math.sin(math.radians(3))
j = math.sqrt(2) * 5 / 7 * 9.81 * math.radians(0.1 / 0.025)
floor = max(math.sqrt(2 * dist / a), (6 * dist / j) ** (1 / 3))
assert d["actions"] == "discrete" and d["action_step_deg"] == 0.1 and d["control_rate_hz"] == 40.0, d
assert d["per_episode"][0]["end"] == "goal", d["per_episode"]
assert d["best_goal_time_s"] > floor, (d["best_goal_time_s"], floor)
PY
# looking ahead by rollouts on the model: the same start to the goal sooner than the planner's own setting alone,
# never by a shortcut, and within the rolling law's straight-line bound
expect 0 "" -- "$brio" plan --maze easy --episodes 1 --json
cp "$work/out" "$work/alone.json"
expect 0 "" -- "$brio" plan --maze easy --episodes 1 --rollouts --json
python3 - "$work/out" "$work/alone.json" "$dist" <<'PY' || fail "brio plan --rollouts did not beat the planner alone on easy"
import json, math, sys
d, alone = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
a = 5 / 7 * 9.81 * math.sin(math.radians(3))
assert d["per_episode"][0]["end"] == "goal" and d["shortcuts"] == 0, d["per_episode"]
assert alone["per_episode"][0]["end"] == "goal", alone["per_episode"]
assert math.sqrt(2 * float(sys.argv[3]) / a) < d["best_goal_time_s"] < alone["best_goal_time_s"], (d, alone)
r = d["rollouts"]
assert r["horizon_s"] == 0.8 and r["tail_s"] == 1.0 and r["replan_s"] == 0.05 and r["candidates"] == 11, r
assert r["rollout_steps_per_step"] > 1 and alone["rollouts"] is None, (r, alone["rollouts"])
PY
expect 2 "--horizon: horizon_s must be in [0.001, 60] s" -- "$brio" plan --maze easy --rollouts --horizon 0
expect 2 "--replan: replan_s must be in [0, 60] s" -- "$brio" plan --maze easy --rollouts --replan -1
expect 2 "--tail" -- "$brio" plan --maze easy --rollouts --tail nan
expect 2 "--actions" -- "$brio" plan --maze easy --actions continuous
expect 2 "--reaction: reaction must be in [0, 10]" -- "$brio" plan --maze easy --reaction -1
expect 2 "--top-speed: below every corner speed --search tries" -- "$brio" plan --maze easy --search --corner-speed 0.01 --top-speed 0.02
expect 2 "--braking: braking must be in [0.01, 1]" -- "$brio" plan --maze easy --braking 0
expect 2 "--top-speed: top_speed must be" -- "$brio" plan --maze easy --corner-speed 1 --top-speed 0.5
expect 2 "--lead: lead must be in [0, 0.2] m" -- "$brio" plan --maze easy --lead -1
expect 2 "--episodes" -- "$brio" plan --maze easy --episodes 0
expect 2 "has no marked path and goal" -- "$brio" plan --maze two-holes
expect 2 "not a built-in mechanism" -- "$brio" plan --maze easy --urdf "$work/none.urdf"
}

case_whole_board_learner() {
# the flat learner: one QCON over the whole board, written with its board task and played by brio play under it;
# the same seed trains the same agent; the commands that play areas refuse it, and brio train refuses what it
# does not take
expect 0 "" -- "$brio" train --whole-board --maze easy --trials 4 --steps 300 --seed 3 --out "$work/flat.qcon" --json
python3 - "$work/out" <<'PY' || fail "brio train --whole-board did not report its run"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["whole_board"] is True and d["trials"] == 4 and d["max_steps"] == 300, d
assert 4 <= d["actions"] <= 4 * 300 and abs(d["played_s"] - 0.025 * d["actions"]) < 1e-9, d
assert d["control_period_s"] == 0.025 and d["action_step_deg"] == 0.1 and d["evaluations"] == [], d
assert 0.0 < d["best_trial_progress"] < 1.0, d
# keep=best:3:30 by default: no evaluation ran, so the final agent is the only one judged, on 30 episodes
k = d["kept"]
assert k["after_trials"] == 4 and k["episodes"] == 30 and k["judged"] == [{"after_trials": 4, "goals": k["goals"]}], k
PY
grep -q "^brio.board.control_period" "$work/flat.qcon" || grep -q "brio.board.control_period" "$work/flat.qcon" \
  || fail "the whole-board agent lacks its board task"
expect 0 "" -- "$brio" train --whole-board --maze easy --trials 4 --steps 300 --seed 3 --out "$work/flat2.qcon"
cmp -s "$work/flat.qcon" "$work/flat2.qcon" || fail "the same seed trained another whole-board agent"
grep -q "whole board of easy, seed 3: 4 trials" "$work/out" || fail "brio train --whole-board text: $(cat "$work/out")"
expect 0 "" -- "$brio" play --agent "$work/flat.qcon" --episodes 3 --max-actions 400 --seed 5 --json
python3 - "$work/out" <<'PY' || fail "brio play did not play the whole-board agent"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["player"] == "whole-board" and d["maze"] == "easy" and d["episodes"] == 3, d
ends = [e["end"] for e in d["episode_list"]]
assert len(ends) == 3 and d["goals"] == ends.count("goal") and d["timeouts"] == ends.count("timeout"), d
assert all(e["time_s"] <= 400 * 0.025 + 1e-9 for e in d["episode_list"]), d
PY
expect 0 "" -- "$brio" play --agent "$work/flat.qcon" --episodes 1 --max-actions 400
grep -q "whole-board agent on easy" "$work/out" || fail "brio play text: $(cat "$work/out")"
expect 2 "a whole-board agent" -- "$brio" eval --agent "$work/flat.qcon"
expect 2 "--trace: not for a whole-board agent" -- "$brio" play --agent "$work/flat.qcon" --trace "$work/t.csv"
expect 2 "--set: not for a whole-board agent" -- "$brio" play --agent "$work/flat.qcon" --set alpha=0.1
expect 0 "is not the one the agent was trained on ('easy'" -- "$brio" play --agent "$work/flat.qcon" --maze medium \
  --episodes 1 --max-actions 10
expect 2 "--all-areas: not with --whole-board" -- "$brio" train --whole-board --all-areas --maze easy --out "$work/x.qcon"
expect 2 "--learner: not with --whole-board" -- "$brio" train --whole-board --learner thesis --maze easy --out "$work/x.qcon"
expect 2 "--log: not with --whole-board" -- "$brio" train --whole-board --maze easy --log "$work/x.csv"
expect 2 "has no marked path and goal" -- "$brio" train --whole-board --maze two-holes --out "$work/x.qcon"
[ ! -e "$work/x.qcon" ] || fail "a refused brio train --whole-board wrote its agent"
# a learner that diverges stops with exit 1 and writes nothing
expect 1 "(learning diverged) in trial 1 of seed 1" -- "$brio" train --whole-board --maze easy --trials 30 --steps 300 \
  --set alpha=5 --out "$work/x.qcon"
[ ! -e "$work/x.qcon" ] || fail "a diverged brio train --whole-board wrote its agent"
}

run_case
