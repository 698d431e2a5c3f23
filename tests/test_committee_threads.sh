#!/usr/bin/env bash
# a committee trained on every area of a two-area maze is the same file on 1 and on 2 threads (its areas train in
# parallel, each tested area beside its untested twin, and with --area-seeds each area's seeds); short enough to run
# under ThreadSanitizer; one case at a time (test_committee_threads.sh BRIO CASE)
set -uo pipefail
brio="$1"
case_name="$2"
test_name="test_committee_threads.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"

run=(train --maze "$work/cut.maze" --all-areas --trials 20 --steps 80 --handover-rounds 0)
cut_maze() {
  expect 0 "" -- "$brio" maze regions "$(dirname "$0")/data/two-areas.maze" --out "$work/cut.maze" --max-holes 1
}

case_one_and_two_threads() {
  cut_maze
  expect 0 "" -- "$brio" "${run[@]}" --jobs 1 --out "$work/c1.qcon"
  expect 0 "" -- "$brio" "${run[@]}" --jobs 2 --out "$work/c2.qcon" --json
  cmp -s "$work/c1.qcon" "$work/c2.qcon" || fail "a committee trained on 1 and on 2 threads differs"
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["jobs"] == 2 and len(d["areas"]) == 2, d' \
    "$work/out" || fail "train --all-areas --jobs 2 --json does not list two areas trained on 2 threads"
}

# hand-overs checked with two seeds per area: the untested runs fill the cores while the tested ones wait for the
# next area's kept QCON, and the committee is still the same on 1 and 2 threads
case_checked_handovers_two_seeds() {
  cut_maze
  expect 0 "" -- "$brio" "${run[@]}" --area-seeds 2 --jobs 1 --out "$work/t1.qcon"
  expect 0 "" -- "$brio" "${run[@]}" --area-seeds 2 --jobs 2 --out "$work/t2.qcon"
  cmp -s "$work/t1.qcon" "$work/t2.qcon" ||
    fail "a committee of checked hand-overs and 2 seeds per area differs on 1 and 2 threads"
}

# two seeds per area: the same on 1 and 2 threads; each area tried its own seed (the one a single seed trains) and
# that seed plus the stride, and kept the one with the most successes on the shared starts, the first on a tie
# (hand-overs unchecked, so that each area's runs do not depend on the seed its successor kept)
case_two_seeds_keep_the_better() {
  cut_maze
  expect 0 "" -- "$brio" "${run[@]}" --handover-check off --out "$work/o1.qcon" --json
  cp "$work/out" "$work/o1.json"
  expect 0 "" -- "$brio" "${run[@]}" --handover-check off --area-seeds 2 --jobs 1 --out "$work/s1.qcon" --json
  cp "$work/out" "$work/s1.json"
  expect 0 "" -- "$brio" "${run[@]}" --handover-check off --area-seeds 2 --jobs 2 --out "$work/s2.qcon"
  cmp -s "$work/s1.qcon" "$work/s2.qcon" || fail "a committee of 2 seeds per area trained on 1 and on 2 threads differs"
  python3 - "$work/o1.json" "$work/s1.json" <<'PY' || fail "--area-seeds 2 did not keep each area's more successful seed"
import json, sys
one, two = (json.load(open(p)) for p in sys.argv[1:])
assert two["area_seeds"] == 2 and one["area_seeds"] == 1
for a, b in zip(one["areas"], two["areas"]):
    assert a["seed_candidates"] is None and a["seed_successes"] is None
    tried = b["seed_candidates"]
    assert [t["seed"] for t in tried] == [a["seed"], (a["seed"] + 0x9e3779b97f4a7c15) % 2**64], (a, b)
    best = max(t["successes"] for t in tried)
    first = next(t for t in tried if t["successes"] == best)
    assert b["seed"] == first["seed"] and b["seed_successes"] == best and b["seed_starts"] == 30, b
PY
  # a seed kept is the agent that seed trains alone: where every area kept its own seed, the file of one seed per area
  if python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if all(a["seed"] == a["seed_candidates"][0]["seed"] for a in d["areas"]) else 1)' \
    "$work/s1.json"; then
    cmp -s "$work/o1.qcon" "$work/s1.qcon" || fail "every area kept its own seed, but the committee is not that of one seed"
  fi
}

case_area_seeds_need_all_areas() {
  expect 2 "--area-seeds: only with --all-areas" -- "$brio" train --area-seeds 2 --trials 1
}

run_case
