#!/usr/bin/env bash
# a brio train run (about 3.5 s) killed with SIGKILL at random moments (each within 1 s) and resumed from its
# checkpoint ends with the agent, log and curve of the run that was never killed, byte for byte; resuming refuses
# what it cannot continue; a run folder is replaced whole. One case at a time: test_train_resume.sh BRIO CASE
set -uo pipefail
brio="$1"
case_name="$2"
test_name="test_train_resume.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
same() { cmp -s "$1" "$2" || fail "$3"; }

run=(train --seed 2 --trials 120 --steps 200 --keep-going)
# the run never killed: its agent, log, curve and counts
reference_run() {
expect 0 "" -- "$brio" "${run[@]}" --out "$work/ref.qcon" --log "$work/ref.csv" --curve "$work/ref-curve.csv" --json
grep -E '"(actions|physics_steps|trials)"' "$work/out" >"$work/ref-counts"
}

case_killed_and_resumed() {
reference_run
# kills at random moments (printed, to replay a failure): the first run once its first checkpoint exists, the
# second (resumed) run at any moment, then a resume to the end
k="$work/k.ckpt"
"$brio" "${run[@]}" --checkpoint "$k" --checkpoint-every 4 --curve "$work/a-curve.csv" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [ -f "$k" ] && break; sleep 0.05; done
[ -f "$k" ] || fail "no checkpoint was written within 30 s"
d1="0.$((RANDOM % 10))$((RANDOM % 10))"
sleep "$d1"
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
first=$(sed -n 's/^trainer \([0-9]*\) .*/\1/p' "$k")
"$brio" "${run[@]}" --resume "$k" --checkpoint-every 4 --curve "$work/a-curve.csv" >/dev/null 2>&1 &
pid=$!
d2="0.$((RANDOM % 10))$((RANDOM % 10))"
sleep "$d2"
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
second=$(sed -n 's/^trainer \([0-9]*\) .*/\1/p' "$k")
echo "$test_name: killed after ${d1} s past the first checkpoint (resumed at trial $first), then after ${d2} s" \
  "(resumed at trial $second)"
expect 0 "" -- "$brio" "${run[@]}" --resume "$k" --checkpoint-every 4 --out "$work/a.qcon" --log "$work/a.csv" \
  --curve "$work/a-curve.csv" --json
grep -E '"(actions|physics_steps|trials)"' "$work/out" >"$work/a-counts"
same "$work/ref.qcon" "$work/a.qcon" "the resumed run's agent differs from the uninterrupted run's"
same "$work/ref.csv" "$work/a.csv" "the resumed run's log differs: $(diff "$work/ref.csv" "$work/a.csv" | head -4)"
same "$work/ref-curve.csv" "$work/a-curve.csv" "the resumed run's curve differs"
same "$work/ref-counts" "$work/a-counts" "the resumed run counts other actions: $(cat "$work/a-counts")"
# a kill while a checkpoint was being written leaves a temporary file; the next write removes it
ls -A "$work" | grep -q '\.part\.' && fail "temporary files left behind: $(ls -A "$work" | grep '\.part\.')"
}

case_restarts_resumed() {
# a run that starts again with fresh nets after every 10 trials without a passing evaluation (seed 2 at 200 actions
# and 240 trials: after trials 10, 20, ... while no attempt passes within its 10 trials), killed once its
# checkpoint is past the fourth restart and resumed, restarts where the run never killed does and ends with its
# agent, log and curve byte for byte: the restarts and the current attempt's start are in the checkpoint; a run
# saved at its cap and resumed with a higher one restarts at once, as the longer run did
local r=(train --seed 2 --trials 240 --steps 200 --keep-going --set restart=10)
expect 0 "" -- "$brio" "${r[@]}" --out "$work/ref.qcon" --log "$work/ref.csv" --curve "$work/ref-curve.csv" --json
python3 -c 'import json,sys; d = json.load(open(sys.argv[1])); r = d["restarts"]
# every restart 10 trials after the last (no attempt passing within 10 trials), some after trial 50
assert len(r) >= 6 and r[0] == 10 and r[-1] > 50, r
print("restarted with fresh nets after trials " + ", ".join(map(str, r)) + " ")' "$work/out" >"$work/ref-restarts" ||
  fail "seed 2 did not restart after trial 10 and again after trial 50: $(grep -A3 restarts "$work/out" | tr -d ' \n')"
k="$work/k.ckpt"
"$brio" "${r[@]}" --checkpoint "$k" --checkpoint-every 5 --curve "$work/k-curve.csv" >/dev/null 2>&1 &
pid=$!
# (within 120 s: sanitizer builds run many times slower)
for _ in $(seq 6000); do
  at=$(sed -n 's/^trainer \([0-9]*\) .*/\1/p' "$k" 2>/dev/null)
  [ -n "$at" ] && [ "$at" -ge 45 ] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
at=$(sed -n 's/^trainer \([0-9]*\) .*/\1/p' "$k")
[ -n "$at" ] && [ "$at" -ge 45 ] || fail "no checkpoint past trial 45 was written within 120 s"
echo "$test_name: killed with the checkpoint at trial $at"
expect 0 "" -- "$brio" "${r[@]}" --resume "$k" --out "$work/a.qcon" --log "$work/a.csv" --curve "$work/a-curve.csv"
grep -qF "$(cat "$work/ref-restarts")" "$work/out" ||
  fail "the resumed run does not report the restarts of the run never killed: $(grep restarted "$work/out")"
same "$work/ref.qcon" "$work/a.qcon" "the resumed run's agent differs from the uninterrupted run's"
same "$work/ref.csv" "$work/a.csv" "the resumed run's log differs: $(diff "$work/ref.csv" "$work/a.csv" | head -4)"
same "$work/ref-curve.csv" "$work/a-curve.csv" "the resumed run's curve differs"
# saved at a cap of 30 (the restart after trial 30 would leave no trial), resumed to 240: the same run
local short=("${r[@]/240/30}")
expect 0 "" -- "$brio" "${short[@]}" --checkpoint "$work/s.ckpt" --checkpoint-every 30 --curve "$work/s-curve.csv"
expect 0 "" -- "$brio" "${r[@]}" --resume "$work/s.ckpt" --out "$work/s.qcon" --log "$work/s.csv" \
  --curve "$work/s-curve.csv"
same "$work/ref.qcon" "$work/s.qcon" "a run saved at its cap of 30 and resumed to 240 ends with another agent"
same "$work/ref.csv" "$work/s.csv" "a run saved at its cap of 30 and resumed to 240 has another log"
}

case_refusals() {
# a checkpoint of the run with --curve, at trial 16
k="$work/k.ckpt"
expect 0 "" -- "$brio" train --seed 2 --trials 16 --steps 200 --keep-going --curve "$work/k-curve.csv" \
  --checkpoint "$k" --checkpoint-every 8
# what cannot be resumed is refused, naming the option, and nothing is written
expect 2 "the checkpoint is of another run: brio.run.curve is 'on' there and 'off' here" -- "$brio" "${run[@]}" \
  --resume "$k" --out "$work/never.qcon"
expect 2 "the checkpoint is of another run: brio.agent" -- "$brio" "${run[@]}" --curve "$work/c.csv" --alpha 0.02 \
  --resume "$k" --out "$work/never.qcon"
expect 2 "brio.run.teacher_rule is 'path' there and 'speed' here" -- "$brio" "${run[@]}" --curve "$work/c.csv" \
  --set teacher-rule=speed --resume "$k" --out "$work/never.qcon"
expect 2 "brio.seed is '2' there and '3' here" -- "$brio" train --seed 3 --trials 120 --steps 200 --keep-going \
  --curve "$work/c.csv" --resume "$k" --out "$work/never.qcon"
expect 2 "trials, so a budget of 8 trials leaves none to run" -- "$brio" train --seed 2 --trials 8 --steps 200 --keep-going \
  --curve "$work/c.csv" --resume "$k"
expect 2 "--checkpoint-every: needs --checkpoint F" -- "$brio" "${run[@]}" --checkpoint-every 3
expect 2 "--checkpoint-every: expected 1 to 1000000 trials" -- "$brio" "${run[@]}" --checkpoint "$work/c" \
  --checkpoint-every 0
expect 2 "no such checkpoint file" -- "$brio" "${run[@]}" --resume "$work/none.ckpt"
expect 2 "is the same file as --resume" -- "$brio" "${run[@]}" --resume "$k" --out "$k"
mkfifo "$work/fifo"
expect 2 "not a regular file" -- timeout 20 "$brio" "${run[@]}" --resume "$work/fifo"
sed 's/^trainer \([0-9]*\) /trainer 1\1 /' "$k" >"$work/damaged.ckpt"
expect 2 "damaged.ckpt:" -- "$brio" "${run[@]}" --resume "$work/damaged.ckpt"
grep -q "checksum" "$work/err" || fail "a changed checkpoint is not refused by its checksum: $(cat "$work/err")"
head -c 20000 "$k" >"$work/cut.ckpt"
expect 2 "cut short" -- "$brio" "${run[@]}" --resume "$work/cut.ckpt"
[ ! -e "$work/never.qcon" ] || fail "a refused resume wrote its agent"
}

# a crafted checkpoint whose checksum matches (tests/reseal_checksum.py) reaches the range checks behind it: every
# counter and index read back lies in what a run can reach and agrees with the rows it sums; a file larger than a
# checkpoint of the run can be is refused before it is read
case_crafted_checkpoints() {
k="$work/k.ckpt"
expect 0 "" -- "$brio" train --seed 2 --trials 16 --steps 200 --keep-going --curve "$work/k-curve.csv" \
  --checkpoint "$k" --checkpoint-every 8
resume=(train --seed 2 --trials 40 --steps 200 --keep-going --curve "$work/k-curve.csv" --out "$work/never.qcon")
crafted() {  # crafted NAME SED-EXPRESSION PHRASE
  sed "$2" "$k" >"$work/$1.ckpt"
  cmp -s "$k" "$work/$1.ckpt" && fail "$1: the edit '$2' changed nothing"
  python3 "$(dirname "$0")/reseal_checksum.py" "$work/$1.ckpt"
  expect 2 "$1.ckpt: checkpoint payload row $3" -- "$brio" "${resume[@]}" --resume "$work/$1.ckpt"
}
# the hostile run's counters -5: the resumed run reported 595 actions instead of 694
crafted negative 's/^row counters [0-9]*/row counters -5/' "1 (counters) value -5 is below 0"
crafted more-actions 's/^row counters \([0-9]*\)/row counters 1\1/' "1 (counters) count 1"
crafted few-steps 's/^row counters \(.*\) [0-9]*$/row counters \1 3/' "1 (counters) count fewer solver steps (3)"
crafted late-pass 's/^row counters \([0-9]*\) \([0-9]*\) \([0-9]*\) -1 /row counters \1 \2 \3 99 /' \
  "1 (counters) name a trial after the 16 trials"
crafted end 's/^row trial 3 \([0-9]*\) [0-9]* /row trial 3 \1 12 /' "4 (trial) value 12 is above"
crafted temperature 's/^row trial 2 \([0-9]*\) \([0-9]*\) \([^ ]*\) [^ ]* /row trial 2 \1 \2 \3 nan /' \
  "3 (trial) value nan is not a number"
crafted curve 's/^row curve \([0-9]*\) 10 [0-9]*/row curve \1 10 99/' "18 (curve) value 99 is above 10"
crafted play 's/^row play 3 [0-9]*/row play 3 -2/' "22 (play) value -2 is below 0"
# a sparse 1.5 GB file: refused by its size before any byte is read (the hostile run met std::bad_alloc)
truncate -s 1500M "$work/huge.ckpt"
expect 2 "--resume $work/huge.ckpt: 1572864000 bytes, more than a checkpoint of this run can hold" -- \
  "$brio" "${resume[@]}" --resume "$work/huge.ckpt"
[ ! -e "$work/never.qcon" ] || fail "a refused resume wrote its agent"
# the checkpoint as written still resumes
expect 0 "" -- "$brio" "${resume[@]/never.qcon/resumed.qcon}" --resume "$k"
}

case_run_folder() {
reference_run
# a run folder: the agent, log, curve and result of one run, replaced whole by the next run, never a folder
# holding anything else
rd="$work/run"
expect 0 "" -- "$brio" "${run[@]}" --curve "$work/c.csv" --run-dir "$rd"
same "$work/ref.qcon" "$rd/agent.qcon" "the run folder's agent differs from --out's"
same "$work/ref.csv" "$rd/log.csv" "the run folder's log differs from --log's"
same "$work/ref-curve.csv" "$rd/curve.csv" "the run folder's curve differs from --curve's"
grep -q '"seed": 2' "$rd/result.json" || fail "the run folder's result.json does not name seed 2"
expect 0 "" -- "$brio" train --seed 3 --trials 10 --steps 100 --run-dir "$rd"
grep -q '"seed": 3' "$rd/result.json" || fail "the second run did not replace the run folder's result"
grep -q "meta brio.seed 3" "$rd/agent.qcon" || fail "the second run did not replace the run folder's agent"
[ "$(ls -A "$rd" | wc -l)" -eq 4 ] || fail "the run folder holds $(ls -A "$rd")"
ls -A "$work" | grep -q '^\.run\.' && fail "temporary folders left behind: $(ls -A "$work")"
echo mine >"$rd/notes.txt"
expect 2 "--run-dir $rd: exists and holds 'notes.txt', which this command does not write" -- "$brio" train --seed 4 \
  --trials 10 --steps 100 --run-dir "$rd"
[ -f "$rd/notes.txt" ] && grep -q '"seed": 3' "$rd/result.json" || fail "a refused run folder was changed"
expect 2 "exists and is not a folder" -- "$brio" train --seed 4 --trials 10 --steps 100 --run-dir "$work/ref.qcon"
expect 2 "does not exist" -- "$brio" train --seed 4 --trials 10 --steps 100 --run-dir "$work/no/such/run"
expect 2 "--checkpoint $rd/c.ckpt lies inside it" -- "$brio" train --seed 4 --trials 10 --steps 100 --run-dir "$rd" \
  --checkpoint "$rd/c.ckpt"
}

run_case
