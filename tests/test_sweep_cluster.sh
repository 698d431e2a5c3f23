#!/usr/bin/env bash
# sweeps past one process: shards merged, a killed sweep resumed from its journal, and (the mpi_ cases) mpirun ranks
# give the same outputs as one threaded sweep; one case at a time (test_sweep_cluster.sh BRIO MPI_BUILT(ON|OFF) CASE)
set -uo pipefail
brio="$1"
mpi_built="$2"
case_name="$3"
test_name="test_sweep_cluster.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
same() { cmp -s "$1" "$2" || fail "$3: $(diff "$1" "$2" | head -5)"; }
reseal=(python3 "$(dirname "$0")/reseal_checksum.py")

# a 2 x 2 sweep, short trials: the reference every other way of running it must reproduce
sweep=(sweep --param alpha --values 0.01,0.02 --runs 2 --trials 20 --steps 100)
reference() {
  expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --csv "$work/ref.csv" --summary "$work/ref-summary.csv"
  [ "$(wc -l <"$work/ref.csv")" -eq 5 ] || fail "the reference sweep CSV should hold a header and 4 runs"
}
# the three parts of the sweep, shards 1/3 to 3/3
three_parts() {
  for k in 1 2 3; do
    expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --shard "$k/3" --csv "$work/part-$k.csv"
  done
}
# mpirun as a container allows it; exits 77 (skipped) where mpirun or an MPI build is missing
mpi_setup() {
  if ! command -v mpirun >/dev/null; then
    echo "$test_name: SKIPPED: mpirun is not installed (scripts/setup-debian.sh installs openmpi-bin)"
    exit 77
  fi
  # under LeakSanitizer (scripts/sanitizer-tests.sh): Open MPI's own leaks are suppressed by library name
  # (tests/lsan.supp); its plugins stay loaded and the slow unwinder walks its frames, so each stack names them
  export OMPI_MCA_mca_base_component_disable_dlclose=1
  [ -z "${ASAN_OPTIONS:-}" ] || export ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0"
  mpirun=(mpirun --oversubscribe)
  # ... but LeakSanitizer's stop-the-world tracer itself crashes now and then at a rank's exit ("Tracer caught
  # signal 11", google/sanitizers#1353; once in the CI of 2026-12-21, -np 3 --jobs 2): the ranks run without the
  # leak check, the rest of ASan and UBSan on; the sweep's own code is leak-checked by the cases without ranks
  [ -z "${ASAN_OPTIONS:-}" ] || mpirun+=(-x "ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0")
  [ "$(id -u)" -ne 0 ] || mpirun+=(--allow-run-as-root)
  # Open MPI in a container: shared memory and loopback only
  export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_plm_rsh_agent=false
  if [ "$mpi_built" != ON ]; then
    expect 2 "this brio was built without MPI" -- "${mpirun[@]}" -np 2 "$brio" "${sweep[@]}" --csv "$work/x.csv"
    echo "$test_name: SKIPPED: brio was built without MPI (install libopenmpi-dev and reconfigure)"
    [ "$failures" -eq 0 ] || exit 1
    exit 77
  fi
}

case_shards_merge_to_one_sweep() {
  reference
  three_parts
  expect 0 "" -- "$brio" sweep merge "$work/part-3.csv" "$work/part-1.csv" "$work/part-2.csv" --csv "$work/merged.csv" \
    --summary "$work/merged-summary.csv"
  same "$work/ref.csv" "$work/merged.csv" "three shards merged differ from one sweep's CSV"
  same "$work/ref-summary.csv" "$work/merged-summary.csv" "three shards merged differ from one sweep's summary"
  # each part holds every third run, in order: cells 0 and 3 in part 1
  [ "$(grep -c '^alpha,' "$work/part-1.csv")" -eq 2 ] || fail "shard 1/3 of 4 runs should hold runs 0 and 3"
}

# a missing, overlapping, foreign, cut or tampered part is named, and nothing is written
case_merge_refusals() {
  reference
  three_parts
  # a missing shard
  expect 2 "1 of 4 runs are missing: alpha=0.01 run 1 (seed 2) (no part of shard 2/3 was given)" -- \
    "$brio" sweep merge "$work/part-1.csv" "$work/part-3.csv" --csv "$work/never.csv"
  [ ! -e "$work/never.csv" ] || fail "a refused merge wrote its CSV"
  # overlapping parts, a part of another sweep, a part cut short, a tampered row
  expect 2 "(overlapping shards)" -- "$brio" sweep merge "$work/part-1.csv" "$work/part-2.csv" "$work/part-3.csv" \
    "$work/part-1.csv" --csv "$work/never.csv"
  expect 0 "" -- "$brio" sweep --param alpha --values 0.01,0.03 --runs 2 --trials 20 --steps 100 --jobs 1 \
    --shard 2/3 --csv "$work/other-2.csv"
  expect 2 "a shard of another sweep than" -- "$brio" sweep merge "$work/part-1.csv" "$work/other-2.csv" \
    "$work/part-3.csv" --csv "$work/never.csv"
  grep -q 'values: \["0.01","0.02"\] against \["0.01","0.03"\]' "$work/err" || fail "the plan difference is not named"
  head -c -1 "$work/part-2.csv" >"$work/cut-2.csv"
  expect 2 "cut-2.csv:5: the last line has no newline" -- "$brio" sweep merge "$work/part-1.csv" "$work/cut-2.csv" \
    "$work/part-3.csv" --csv "$work/never.csv"
  # one more action in a row (the hostile run's edit): refused by the row's check, never merged into other outputs
  awk -F, -v OFS=, 'NR == 5 { $8 = $8 + 1 } 1' "$work/part-2.csv" >"$work/more-actions-2.csv"
  expect 2 "more-actions-2.csv:5: field 'check': the row hashes to" -- "$brio" sweep merge "$work/part-1.csv" \
    "$work/more-actions-2.csv" "$work/part-3.csv" --csv "$work/never.csv"
  # behind a check made to match, the row is still checked against the plan
  sed 's/^alpha,0.01,1,2,/alpha,0.01,1,7,/' "$work/part-2.csv" >"$work/bad-seed-2.csv"
  "${reseal[@]}" "$work/bad-seed-2.csv"
  expect 2 "bad-seed-2.csv:5: field 'seed': run 1 has seed 2" -- "$brio" sweep merge "$work/part-1.csv" \
    "$work/bad-seed-2.csv" "$work/part-3.csv" --csv "$work/never.csv"
  [ ! -e "$work/never.csv" ] || fail "a refused merge wrote its CSV"
  expect 2 "not a brio sweep records file" -- "$brio" sweep merge "$work/ref.csv" --csv "$work/never.csv"
  expect 2 "merge: nothing to write" -- "$brio" sweep merge "$work/part-1.csv"
}

case_run_folders() {
  reference
  three_parts
  # run folders: one sweep's runs and summary as one folder, the same from the merged parts; nothing the sweep reads
  # or writes elsewhere may lie inside it
  expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --run-dir "$work/ref-run"
  same "$work/ref.csv" "$work/ref-run/runs.csv" "the run folder's runs differ from --csv's"
  same "$work/ref-summary.csv" "$work/ref-run/summary.csv" "the run folder's summary differs from --summary's"
  [ "$(ls -A "$work/ref-run" | tr '\n' ' ')" = "result.json runs.csv summary.csv " ] ||
    fail "the run folder holds $(ls -A "$work/ref-run")"
  expect 0 "" -- "$brio" sweep merge "$work/part-1.csv" "$work/part-2.csv" "$work/part-3.csv" --run-dir "$work/merged-run"
  same "$work/ref.csv" "$work/merged-run/runs.csv" "the merged run folder's runs differ from one sweep's"
  same "$work/ref-run/result.json" "$work/merged-run/result.json" "the merged run folder's result differs"
  expect 2 "--journal $work/ref-run/j.csv lies inside it" -- "$brio" "${sweep[@]}" --run-dir "$work/ref-run" \
    --journal "$work/ref-run/j.csv"
  expect 2 "--shard: --run-dir would cover one shard only" -- "$brio" "${sweep[@]}" --shard 1/2 --csv "$work/x.csv" \
    --run-dir "$work/x-run"
}

case_shard_refusals() {
  # a shard refuses what would describe only itself, and bad shard texts
  expect 2 "--shard: --summary would cover one shard only" -- "$brio" "${sweep[@]}" --shard 1/2 --csv "$work/x.csv" \
    --summary "$work/y.csv"
  expect 2 "--shard: give --csv PART" -- "$brio" "${sweep[@]}" --shard 1/2
  for bad in 0/2 3/2 1/0 a/2 1/2/3 -1/2; do
    expect 2 "--shard: expected K/N" -- "$brio" "${sweep[@]}" --shard "$bad" --csv "$work/x.csv"
  done
  expect 2 "--values: '0.01' is given twice" -- "$brio" sweep --param alpha --values 0.01,0.01 --runs 1 --trials 1
}

case_shard_curves() {
  # curves kept in the parts merge into the curves of one sweep
  expect 0 "" -- "$brio" "${sweep[@]}" --jobs 2 --curves "$work/ref-curves.csv"
  for k in 1 2; do
    expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --shard "$k/2" --record-curves --csv "$work/cpart-$k.csv"
  done
  expect 0 "" -- "$brio" sweep merge "$work/cpart-1.csv" "$work/cpart-2.csv" --curves "$work/merged-curves.csv"
  same "$work/ref-curves.csv" "$work/merged-curves.csv" "curves merged from shards differ from one sweep's"
  three_parts
  expect 2 "the shards kept no curves" -- "$brio" sweep merge "$work/part-1.csv" "$work/part-2.csv" \
    "$work/part-3.csv" --curves "$work/never.csv"
}

# diverged runs travel through shard parts and journals as rows of their own: merged, or resumed, they give the
# sweep's CSV; journals of formats 1 (before the diverged columns) and 2 (before the checks) are resumed and written
# again in format 3
case_diverged_runs_in_records() {
  diverging=(sweep --param alpha --values 0.01,100 --runs 2 --trials 20 --steps 100 --jobs 1)
  expect 0 "" -- "$brio" "${diverging[@]}" --csv "$work/div-ref.csv" --summary "$work/div-ref-summary.csv"
  grep -q '^alpha,100,.*,[0-9][0-9]*,[0-9][0-9]*$' "$work/div-ref.csv" || fail "no diverged row in the reference"
  for k in 1 2; do
    expect 0 "" -- "$brio" "${diverging[@]}" --shard "$k/2" --csv "$work/dpart-$k.csv"
  done
  expect 0 "" -- "$brio" sweep merge "$work/dpart-1.csv" "$work/dpart-2.csv" --csv "$work/div-merged.csv" \
    --summary "$work/div-merged-summary.csv"
  same "$work/div-ref.csv" "$work/div-merged.csv" "merged parts with diverged runs differ from one sweep"
  same "$work/div-ref-summary.csv" "$work/div-merged-summary.csv" "their summary differs"
  # a row whose diverged fields disagree (its check made to match) is refused with its place
  sed 's/^\(alpha,100,0,1,.*\),\([0-9]*\),\([0-9]*\),\([0-9a-f]*\)$/\1,,\3,\4/' "$work/dpart-1.csv" >"$work/bad-div.csv"
  "${reseal[@]}" "$work/bad-div.csv"
  expect 2 "fields 'diverged_trial' and 'diverged_updates': both or neither" -- "$brio" sweep merge \
    "$work/bad-div.csv" "$work/dpart-2.csv" --csv "$work/never.csv"
  # a format 1 journal (no diverged columns, no checks) and a format 2 one (no checks) of the calm half: resumed,
  # completed, in today's format
  calm=(sweep --param alpha --values 0.01,0.02 --runs 2 --trials 20 --steps 100 --jobs 1)
  expect 0 "" -- "$brio" "${calm[@]}" --csv "$work/calm-ref.csv"
  expect 0 "" -- "$brio" "${calm[@]}" --shard 1/2 --csv "$work/calm-half.csv"
  { echo "# brio sweep records 1"; sed -n 2p "$work/calm-half.csv"; echo "# shard 1/1"
    sed -n 4p "$work/calm-half.csv" | sed 's/,diverged_trial,diverged_updates,check$//'
    grep '^alpha,' "$work/calm-half.csv" | sed 's/,,,[0-9a-f]*$//'; } >"$work/old-journal-1.csv"
  { echo "# brio sweep records 2"; sed -n 2p "$work/calm-half.csv"; echo "# shard 1/1"
    sed -n 4p "$work/calm-half.csv" | sed 's/,check$//'
    grep '^alpha,' "$work/calm-half.csv" | sed 's/,[0-9a-f]*$//'; } >"$work/old-journal-2.csv"
  for k in 1 2; do
    expect 0 "resuming from" -- "$brio" "${calm[@]}" --journal "$work/old-journal-$k.csv" --csv "$work/calm-$k.csv"
    same "$work/calm-ref.csv" "$work/calm-$k.csv" "a resumed format $k journal gives another CSV"
    head -1 "$work/old-journal-$k.csv" | grep -qx "# brio sweep records 3" || fail "the resumed journal kept format $k"
    [ "$(grep -c '^alpha,' "$work/old-journal-$k.csv")" -eq 4 ] || fail "the resumed journal should hold all 4 runs"
    expect 0 "" -- "$brio" sweep merge "$work/old-journal-$k.csv" --csv "$work/calm-merged-$k.csv"
    same "$work/calm-ref.csv" "$work/calm-merged-$k.csv" "the rewritten format $k journal merges into another CSV"
  done
}

case_journal_resume() {
  # a sweep killed with SIGKILL resumes from its journal and ends with the outputs of an uninterrupted one
  long=(sweep --param alpha --values 0.01,0.02 --runs 4 --trials 40 --steps 300 --jobs 1)
  expect 0 "" -- "$brio" "${long[@]}" --csv "$work/long-ref.csv"
  "$brio" "${long[@]}" --journal "$work/journal.csv" --csv "$work/long.csv" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do
    [ "$(grep -c '^alpha,' "$work/journal.csv" 2>/dev/null)" -ge 2 ] && break
    sleep 0.05
  done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  done_before=$(grep -c '^alpha,' "$work/journal.csv")
  { [ "$done_before" -ge 2 ] && [ "$done_before" -lt 8 ]; } || fail "the kill came at $done_before of 8 runs"
  [ ! -e "$work/long.csv" ] || fail "a killed sweep left its CSV"
  printf 'alpha,0.02,3,4,1' >>"$work/journal.csv"  # a row torn by the kill
  expect 0 "resuming from" -- "$brio" "${long[@]}" --journal "$work/journal.csv" --csv "$work/long.csv"
  same "$work/long-ref.csv" "$work/long.csv" "a resumed sweep's CSV differs from an uninterrupted one's"
  [ "$(grep -c '^alpha,' "$work/journal.csv")" -eq 8 ] || fail "the journal should end with all 8 runs"
  # a journal row changed after it was written is refused by its check when the sweep resumes
  awk -F, -v OFS=, 'NR == 6 { $8 = $8 + 1 } 1' "$work/journal.csv" >"$work/tampered-journal.csv"
  expect 2 "tampered-journal.csv:6: field 'check': the row hashes to" -- "$brio" "${long[@]}" \
    --journal "$work/tampered-journal.csv" --csv "$work/never.csv"
  [ ! -e "$work/never.csv" ] || fail "a sweep on a tampered journal wrote its CSV"
  expect 2 "it records another sweep (runs: 4 against 3)" -- "$brio" sweep --param alpha --values 0.01,0.02 --runs 3 \
    --trials 40 --steps 300 --journal "$work/journal.csv"
  expect 2 "name the same file" -- "$brio" "${long[@]}" --journal "$work/j2.csv" --csv "$work/j2.csv"
  # a journal is a records file: merging it alone gives the sweep
  expect 0 "" -- "$brio" sweep merge "$work/journal.csv" --csv "$work/from-journal.csv"
  same "$work/long-ref.csv" "$work/from-journal.csv" "a finished journal merged differs from the sweep's CSV"
}

case_mpi_ranks() {
  mpi_setup
  reference
  expect 0 "" -- "${mpirun[@]}" -np 2 "$brio" "${sweep[@]}" --jobs 1 --csv "$work/mpi.csv" \
    --summary "$work/mpi-summary.csv" --curves "$work/mpi-curves.csv" --json
  same "$work/ref.csv" "$work/mpi.csv" "2 ranks x 1 thread differ from --jobs 1"
  same "$work/ref-summary.csv" "$work/mpi-summary.csv" "2 ranks' summary differs from --jobs 1's"
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["ranks"] == 2' "$work/out" ||
    fail "the JSON of a 2-rank sweep does not say ranks 2"
  expect 0 "" -- "$brio" "${sweep[@]}" --jobs 1 --curves "$work/ref-curves.csv"
  same "$work/ref-curves.csv" "$work/mpi-curves.csv" "2 ranks' curves differ from --jobs 1's"
  expect 0 "" -- "${mpirun[@]}" -np 3 "$brio" "${sweep[@]}" --jobs 2 --csv "$work/mpi3.csv"
  same "$work/ref.csv" "$work/mpi3.csv" "3 ranks x 2 threads differ from --jobs 1"
}

case_mpi_shards_merged() {
  mpi_setup
  reference
  # ranks and shards together, then merged
  for k in 1 2; do
    expect 0 "" -- "${mpirun[@]}" -np 2 "$brio" "${sweep[@]}" --jobs 1 --shard "$k/2" --csv "$work/mpart-$k.csv"
  done
  expect 0 "" -- "$brio" sweep merge "$work/mpart-1.csv" "$work/mpart-2.csv" --csv "$work/mpi-merged.csv"
  same "$work/ref.csv" "$work/mpi-merged.csv" "shards run on 2 ranks, merged, differ from --jobs 1"
}

case_mpi_errors() {
  mpi_setup
  # bad input is said once (by rank 0) and every rank exits 2; with --fail-on-divergence a divergent run ends every
  # rank with exit 1, without it the diverged runs are rows as on one process
  expect 2 "alpha=-1" -- "${mpirun[@]}" -np 2 "$brio" sweep --param alpha --values 0.2,-1 --runs 1
  [ "$(grep -c 'alpha=-1' "$work/err")" -eq 1 ] || fail "a usage error under mpirun should be printed once"
  expect 1 "alpha=100, seed " -- "${mpirun[@]}" -np 2 "$brio" sweep --param alpha --values 100 --runs 2 --trials 50 \
    --fail-on-divergence
  diverging=(sweep --param alpha --values 0.01,100 --runs 2 --trials 20 --steps 100)
  expect 0 "" -- "$brio" "${diverging[@]}" --jobs 1 --csv "$work/div-ref.csv"
  expect 0 "" -- "${mpirun[@]}" -np 2 "$brio" "${diverging[@]}" --jobs 1 --csv "$work/div-mpi.csv"
  same "$work/div-ref.csv" "$work/div-mpi.csv" "diverged runs on 2 ranks differ from one process's"
}

case_mpi_resume() {
  mpi_setup
  reference
  # a resumed sweep on ranks: the journal is rank 0's
  "$brio" "${sweep[@]}" --jobs 1 --shard 1/2 --csv "$work/half.csv" >/dev/null 2>&1
  { head -4 "$work/half.csv" | sed 's/^# shard 1\/2$/# shard 1\/1/'; grep '^alpha,' "$work/half.csv"; } >"$work/mjournal.csv"
  expect 0 "resuming from" -- "${mpirun[@]}" -np 2 "$brio" "${sweep[@]}" --jobs 1 --journal "$work/mjournal.csv" \
    --csv "$work/mpi-resumed.csv"
  same "$work/ref.csv" "$work/mpi-resumed.csv" "a sweep resumed on 2 ranks differs from --jobs 1"
}

run_case
