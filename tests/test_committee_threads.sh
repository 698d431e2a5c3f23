#!/usr/bin/env bash
# a committee trained on every area of a two-area maze is the same file on 1 and on 2 threads (its areas train in
# parallel, each tested area beside its untested twin); short enough to run under ThreadSanitizer
# usage: test_committee_threads.sh BRIO
set -uo pipefail
brio="$1"
test_name=test_committee_threads
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"

expect 0 "" -- "$brio" maze regions "$(dirname "$0")/data/two-areas.maze" --out "$work/cut.maze" --max-holes 1
run=(train --maze "$work/cut.maze" --all-areas --trials 30 --steps 100 --handover-rounds 0)
expect 0 "" -- "$brio" "${run[@]}" --jobs 1 --out "$work/c1.qcon"
expect 0 "" -- "$brio" "${run[@]}" --jobs 2 --out "$work/c2.qcon" --json
cmp -s "$work/c1.qcon" "$work/c2.qcon" || fail "a committee trained on 1 and on 2 threads differs"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["jobs"] == 2 and len(d["areas"]) == 2, d' \
  "$work/out" || fail "train --all-areas --jobs 2 --json does not list two areas trained on 2 threads"

if [ "$failures" -ne 0 ]; then
  echo "$test_name: $failures failure(s)"
  exit 1
fi
echo "$test_name: all checks passed"
