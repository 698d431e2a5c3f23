#!/usr/bin/env bash
# Committee training time against the number of areas (the first 1, 2, 4, 8 and all 27 areas of classic) on one
# and on two cores: the first training of the README's retraining command (brio train --all-areas --trials 600
# --seed 1 --area-seeds 3), without its hand-over and polish rounds, which play the whole board and so need all of
# its areas.
# usage: bench/bench_committee.sh BRIO_BINARY [REPEATS [TRAIN_OPTIONS...]]; prints one CSV row per run and a median
# table; TRAIN_OPTIONS (e.g. --set period=0.05) go to every brio train
set -euo pipefail
brio=${1:?usage: bench_committee.sh BRIO_BINARY [REPEATS [TRAIN_OPTIONS...]]}
repeats=${2:-3}
shift $(($# < 2 ? $# : 2))
options=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
classic=$(dirname "$0")/../libbrio/data/mazes/classic.maze
total=$(grep -c '^area ' "$classic")
{
echo "areas,jobs,repeat,seconds"
for n in 1 2 4 8 "$total"; do
  # the maze with only its first n areas (every other line as it is)
  awk -v n="$n" '/^area /{k++; if (k > n) next} {print}' "$classic" >"$work/classic-$n.maze"
  for ((r = 1; r <= repeats; r++)); do
    for jobs in 1 2; do
      start=$(date +%s%N)
      CI=1 "$brio" train --maze "$work/classic-$n.maze" --all-areas --trials 600 --seed 1 --area-seeds 3 \
        --handover-rounds 0 --jobs "$jobs" "${options[@]}" --out "$work/c.committee" >/dev/null
      end=$(date +%s%N)
      ms=$(((end - start) / 1000000))
      printf '%s,%s,%s,%d.%03d\n' "$n" "$jobs" "$r" $((ms / 1000)) $((ms % 1000))
    done
  done
done
} | tee "$work/times.csv"
python3 - "$work/times.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("areas | 1 core (s) | 2 cores (s) | speed-up")
for n in sorted({int(r["areas"]) for r in rows}):
    t = {j: statistics.median(float(r["seconds"]) for r in rows if int(r["areas"]) == n and r["jobs"] == j)
         for j in ("1", "2")}
    print(f"{n} | {t['1']:.1f} | {t['2']:.1f} | {t['1'] / t['2']:.2f}")
PY
