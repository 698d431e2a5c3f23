#!/usr/bin/env bash
# a disk that fills up (tests/full_disk.c, preloaded: writes under one folder get a budget of bytes, then ENOSPC):
# every command ends with exit 2 naming the file, from the main thread or a worker, nothing it replaced is lost, and
# what it kept (a journal's rows, a checkpoint) carries on once there is room. One case at a time:
# test_full_disk.sh BRIO FULL_DISK_LIBRARY CASE
set -uo pipefail
brio="$1"
full_disk="$2"
case_name="$3"
test_name="test_full_disk.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
same() { cmp -s "$1" "$2" || fail "$3: $(diff "$1" "$2" | head -5)"; }
mkdir -p "$work/full"

# on_full_disk BYTES command...: the command with BYTES bytes left for writes under $work/full
on_full_disk() {
  local bytes="$1"
  shift
  # under AddressSanitizer (scripts/sanitizer-tests.sh) the runtime need not come first among preloaded libraries
  BRIO_TEST_FULL_DIR="$work/full" BRIO_TEST_FULL_BYTES="$bytes" LD_PRELOAD="$full_disk${LD_PRELOAD:+:$LD_PRELOAD}" \
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" "$@"
}

# the hostile run's abort ("terminate called without an active exception", exit 134, also with --jobs 1): a journal
# that fills up while worker threads finish runs
case_journal_fills_up() {
  sweep=(sweep --param alpha --values 0.01,0.02 --runs 10 --trials 5 --steps 50)
  expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --csv "$work/ref.csv"
  for jobs in 1 2; do
    j="$work/full/j$jobs.csv"
    # room for the header and a few rows
    expect 2 "$j: error: cannot append: No space left on device" -- \
      on_full_disk 1000 "$brio" "${sweep[@]}" --jobs "$jobs" --journal "$j" --csv "$work/full/s$jobs.csv"
    [ ! -e "$work/full/s$jobs.csv" ] || fail "--jobs $jobs: a sweep that could not keep its journal wrote its CSV"
    rows=$(grep -c '^alpha,' "$j")
    { [ "$rows" -ge 1 ] && [ "$rows" -lt 20 ]; } || fail "--jobs $jobs: the journal holds $rows of 20 runs"
    # the rows it kept are whole: with room again the sweep resumes and ends as one that never stopped
    expect 0 "resuming from" -- "$brio" "${sweep[@]}" --jobs "$jobs" --journal "$j" --csv "$work/s$jobs.csv"
    same "$work/ref.csv" "$work/s$jobs.csv" "--jobs $jobs: the sweep resumed after a full disk differs"
  done
}

# outputs written atomically: a full disk leaves the old file whole (exit 2), never an empty or cut one
case_outputs_on_a_full_disk() {
  expect 0 "" -- "$brio" train --trials 5 --steps 50 --out "$work/full/a.qcon" --log "$work/full/log.csv"
  cp "$work/full/a.qcon" "$work/a-before.qcon"
  cp "$work/full/log.csv" "$work/log-before.csv"
  expect 2 "No space left on device" -- on_full_disk 0 "$brio" train --trials 6 --steps 50 --out "$work/full/a.qcon"
  same "$work/a-before.qcon" "$work/full/a.qcon" "a train on a full disk changed the agent it would replace"
  expect 2 "No space left on device" -- on_full_disk 0 "$brio" train --trials 6 --steps 50 --log "$work/full/log.csv"
  same "$work/log-before.csv" "$work/full/log.csv" "a train on a full disk changed the log it would replace"
  sweep=(sweep --param alpha --values 0.01,0.02 --runs 2 --trials 5 --steps 50 --jobs 2)
  for output in --csv --summary --curves; do
    expect 2 "No space left on device" -- on_full_disk 0 "$brio" "${sweep[@]}" "$output" "$work/full/out.csv"
    [ ! -e "$work/full/out.csv" ] || fail "$output on a full disk left a file"
  done
  # gnuplot exits 0 when it cannot write its picture: an empty PNG is refused, not renamed into place. gnuplot's
  # writes go through libc's stdio, which the preloaded library cannot see: a real full disk, a small tmpfs, where
  # this machine lets the test mount one
  if command -v gnuplot >/dev/null && mkdir -p "$work/tiny" && mount -t tmpfs -o size=64k tmpfs "$work/tiny" 2>/dev/null
  then
    head -c 65536 /dev/zero >"$work/tiny/fill" 2>/dev/null
    expect 2 "gnuplot could not write the whole picture (is the disk full?)" -- \
      "$brio" "${sweep[@]}" --plot "$work/tiny/p.png"
    [ ! -e "$work/tiny/p.png" ] || fail "--plot on a full disk left $(wc -c <"$work/tiny/p.png") bytes"
    umount "$work/tiny"
  else
    echo "$test_name: the plot on a full disk is not tried: gnuplot missing, or no tmpfs may be mounted here (root)"
  fi
  expect 2 "No space left on device" -- on_full_disk 0 "$brio" train --maze "$(dirname "$0")/data/two-areas.maze" \
    --all-areas --trials 3 --steps 40 --handover-rounds 0 --out "$work/full/e.committee"
  [ ! -e "$work/full/e.committee" ] || fail "a committee on a full disk left a file"
}

# a checkpoint that cannot be written stops the run (exit 2); the last whole one resumes to the run's end
case_checkpoint_fills_up() {
  run=(train --seed 2 --trials 24 --steps 200 --keep-going)
  expect 0 "" -- "$brio" "${run[@]}" --out "$work/ref.qcon"
  k="$work/full/k.ckpt"
  expect 0 "" -- "$brio" train --seed 2 --trials 8 --steps 200 --keep-going --checkpoint "$k" --checkpoint-every 8
  cp "$k" "$work/k-before.ckpt"
  expect 2 "$k: error: cannot write" -- on_full_disk 0 "$brio" "${run[@]}" --resume "$k" --checkpoint-every 4
  same "$work/k-before.ckpt" "$k" "a checkpoint that could not be written changed the one before it"
  expect 0 "" -- "$brio" "${run[@]}" --resume "$k" --out "$work/resumed.qcon"
  same "$work/ref.qcon" "$work/resumed.qcon" "the run resumed after a full disk differs from one never stopped"
}

run_case
