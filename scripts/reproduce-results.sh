#!/usr/bin/env bash
# regenerates the tables and figures of docs/results.md, one section per study of docs/results/ (about two hours
# on 2 cores for all of them); run from the repository root after building the default preset. Results are
# bit-identical from run to run.
#   scripts/reproduce-results.sh                 every section, in the order the studies were run
#   scripts/reproduce-results.sh --list          the sections, one per line: name and what it reproduces
#   scripts/reproduce-results.sh --section S20   one section (repeat --section for several)
set -euo pipefail
brio_bin=./build/default/apps/brio

# The one pinning mechanism. Each study ran under the default sets of its day; `era ERA COMMAND ARGS...` runs brio
# with the settings that take today's default sets back to that era first, so that a setting the command names
# itself (--set, --param) comes later and wins (a flag changes only its own value: docs/cli.md). Eras, oldest first,
# each with the pins of the eras after it:
#   thesis   the thesis learner judged by its first pass (--learner thesis, and --measure first-pass unless the
#            command names --measure): sections 1 to 7, 0, 0b and 0c
#   fixed    the fixed 1 ms physics step (the default until adaptive steps, 2026-12-15) and no averaged nets (the
#            default until later that day): max-step=0 average=off for train and sweep, max-step=0 for play; the
#            two holes studies under adaptive steps from before averaging name average=off themselves, and those
#            from before the rising rule (docs/physics.md) give other runs now, the same within noise
#   pre-s7   runs that train areas get the area task and learner of before section S7: the thesis's inputs, starts
#            up to 0.05 m/s and 0.5 deg without the hand-over rule, the lasting learner's 4 replayed updates per
#            action at alpha 0.01 with epsilon-greedy 0.05 and the nets' own greedy play, committees without
#            hand-over rounds
#   pre-s20  the lasting learner's area runs get the area set of before section S20: actions every 0.05 s,
#            gamma 0.95, no lessons from the path-following rule
#   pre-s23  the lasting learner's two holes runs average the nets from the initial ones and never restart
#            (average=0.000003 restart=off; a command that sweeps either parameter keeps its own)
#   pre-s25  runs that train areas start anywhere the area's draw puts them, savable or not (start-stop=off; a
#            command that sweeps it keeps its own)
#   now      today's default sets
# The area studies between sections S7 and S12 (S8 to S11) trained before the hand-over rules of S12 became the area
# set and are not pinned to it: their committees differ from the ones those sections report (their commands, at the
# commits they name, give them).
era_pins() {
  local era=$1 command=$2 areas=0 thesis=0 all=0 measure=0 a previous="" swept=""
  shift 2
  for a in "$@"; do
    case "$a" in
    --area | --all-areas) areas=1 ;;
    thesis) thesis=1 ;;
    --measure) measure=1 ;;
    esac
    [ "$a" = --all-areas ] && all=1
    [ "$previous" = --param ] && swept=$a
    previous=$a
  done
  case "$era" in
  now) return 0 ;;
  thesis)
    thesis=1
    if [ "$command" = train ] || [ "$command" = sweep ]; then
      printf '%s\n' --learner thesis
      [ "$measure" = 1 ] || printf '%s\n' --measure first-pass
    fi
    ;;
  fixed | pre-s7 | pre-s20 | pre-s23 | pre-s25) ;;
  *)
    echo "era: unknown era '$era'" >&2
    return 2
    ;;
  esac
  if [ "$command" = play ] && { [ "$era" = thesis ] || [ "$era" = fixed ]; }; then printf '%s\n' --set max-step=0; fi
  [ "$command" = train ] || [ "$command" = sweep ] || return 0
  if [ "$areas" = 1 ] && [ "$swept" != start-stop ]; then printf '%s\n' --set start-stop=off; fi
  [ "$era" != pre-s25 ] || return 0
  if [ "$areas" = 0 ] && [ "$thesis" = 0 ]; then
    [ "$swept" = average ] || printf '%s\n' --set average=0.000003
    [ "$swept" = restart ] || printf '%s\n' --set restart=off
  fi
  [ "$era" != pre-s23 ] || return 0
  if [ "$areas" = 1 ] && [ "$thesis" = 0 ]; then printf '%s\n' --set period=0.05 --set gamma=0.95 --set teacher=0; fi
  [ "$era" != pre-s20 ] || return 0
  [ "$era" = pre-s7 ] || printf '%s\n' --set max-step=0 --set average=off
  [ "$areas" = 1 ] || return 0
  printf '%s\n' --set inputs=thesis --set handover=off --set start-speed=0.05 --set start-tilt=0.5
  [ "$thesis" = 1 ] ||
    printf '%s\n' --set replay=uniform:100000:4 --set alpha=0.01 --set explore=epsilon-greedy:0.05 --set average=off
  [ "$all" = 0 ] || printf '%s\n' --handover-rounds 0
}
era() {
  local era=$1 command=$2 pins
  shift 2
  pins=$(era_pins "$era" "$command" "$@")
  mapfile -t pins <<<"$pins"
  [ -n "${pins[0]}" ] || pins=()
  "$brio_bin" "$command" "${pins[@]}" "$@"
}

# the stable runs of a sweep's runs CSV ($1), each trained again to its learnt trial + 100 (the same run, by the train
# command given after the two files) and played by brio eval from 50 fresh starts: one line each into the CSV $2
lasting_check() {
  local runs=$1 csv=$2
  shift 2
  echo "seed,learnt_trial,trained_to,eval_starts,eval_successes,eval_holes" >"$csv"
  tail -n +2 "$runs" | awk -F, '$10 != "" {print $4, $10}' | while read -r seed learnt; do
    "$@" --seed "$seed" --trials $((learnt + 100)) --keep-going --out "$st/a.qcon" >/dev/null
    era pre-s20 eval --agent "$st/a.qcon" --starts 50 --seed 1000 --json |
      python3 -c "import json, sys; e = json.load(sys.stdin); print(f\"$seed,$learnt,$((learnt + 100)),{e['starts']},{e['successes']},{e['outcomes']['hole']}\")" \
        >>"$csv"
  done
  rm -f "$st/a.qcon"
}
out=docs/results
mkdir -p "$out" "$out/mazes"
# sections 1 to 7 of docs/results.md ran with the thesis's temperature floor (0.0002), the default before section 0
thesis="--set schedule=exponential:1:0.0002:0.91"

# the folders, settings and helpers the sections share
st=docs/results/stable
rel="--set explore=boltzmann-relative --set schedule=exponential:1:0.5:0.91 --set alpha=0.05"
dqn=(--set replay=uniform:100000:4 --set target=1000 --set gamma=0.95 --set alpha=0.02)
cand=(--set architecture=afterstate --set replay=uniform:100000:4 --set target=1000 --set gamma=0.95
  --set alpha=0.01 --set activation=tanh --set hidden=40)
one() { era thesis sweep --runs 5 --jobs 1 --measure stable "$@"; }
ar=docs/results/areas
mkdir -p "$ar"
area=(--area 0 --set maze=tests/data/two-areas.maze --runs 5 --trials 300)
s4b() { local name=$1; shift; era fixed sweep "$@" "${area[@]}" --csv "$ar/s4b-$name-runs.csv" --curves "$ar/s4b-$name-curves.csv"; }
sel=(--runs 10 --seed 1 --trials 1000 --set average=off)
fixed_area=(--area 0 --set maze=tests/data/two-areas.maze --runs 5 --trials 300)
fa=(--set maze=tests/data/two-areas.maze --runs 10 --trials 300 --keep-going)
s8="$ar/s8"
mkdir -p "$s8"
mkdir -p "$s8/step-cost"
s9=docs/results/areas/s9
mkdir -p "$s9"
s11=docs/results/areas/s11
mkdir -p "$s11"
s12=docs/results/areas/s12
mkdir -p "$s12"
s13=docs/results/areas/s13
mkdir -p "$s13"
mkdir -p "$s13/a26"
s15=docs/results/areas/s15
mkdir -p "$s15"
s16=docs/results/areas/s16
mkdir -p "$s16"
s17=docs/results/areas/s17
mkdir -p "$s17"
fmt=docs/results/areas/s9/two-areas-entries.maze
s18=docs/results/areas/s18
mkdir -p "$s18"
s20=docs/results/areas/s20
mkdir -p "$s20"
successes() { era pre-s20 eval "$@" --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["successes"])'; }
stable() { era pre-s20 sweep --trials 500 --keep-going "$@" >/dev/null; }
mkdir -p "$s20/committee"
# the two holes mazes of other hole radii (section 1), which later sections train on too
for r in 0.0075 0.0085 0.009 0.0095 0.010; do
  sed "s/^hole-radius .*/hole-radius $r/; s/^name .*/name two-holes-r$r/" libbrio/data/mazes/two-holes.maze >"$out/mazes/two-holes-r$r.maze"
done

section_1_1() {
  # the two holes geometry: a random policy's survival, and QCON's trials to learn, against the hole radius
  for r in 0.0075 0.0085 0.009 0.0095 0.010; do
    era thesis train --maze "$out/mazes/two-holes-r$r.maze" --random-policy 500 --seed 7
  done
  era thesis sweep $thesis --param maze --runs 10 --trials 300 \
    --values "$(ls "$out"/mazes/two-holes-r*.maze | paste -sd,)" \
    --csv "$out/geometry-runs.csv" --summary "$out/geometry-summary.csv" --plot "$out/geometry.png"
}

section_2_1() {
  # the thesis's tables 4.1 (learning rate) and 4.2 (hidden units), 20 runs each
  era thesis sweep $thesis --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 300 \
    --csv "$out/alpha-runs.csv" --summary "$out/alpha-summary.csv" --plot "$out/alpha.png"
}

section_3_1() {
  era thesis sweep $thesis --param hidden --values 2,3,4,10,20,40 --runs 20 --trials 300 \
    --csv "$out/hidden-runs.csv" --summary "$out/hidden-summary.csv" --plot "$out/hidden.png"
}

section_4_1() {
  # discount, temperature schedule (both readings of the thesis), action period
  era thesis sweep $thesis --param gamma --values 0.5,0.8,0.9,0.95 --runs 10 --trials 300 \
    --csv "$out/gamma-runs.csv" --summary "$out/gamma-summary.csv" --plot "$out/gamma.png"
  era thesis sweep --param schedule --values exponential:1:0.0002:0.91,linear:1:0.0002:0.09 --runs 10 --trials 300 \
    --csv "$out/schedule-runs.csv" --summary "$out/schedule-summary.csv" --plot "$out/schedule.png"
  era thesis sweep $thesis --param period --values 0.02,0.05,0.1 --runs 10 --trials 300 \
    --csv "$out/period-runs.csv" --summary "$out/period-summary.csv" --plot "$out/period.png"
}

section_5_1() {
  # beyond the thesis: Lin's lesson replay and target nets
  era thesis sweep $thesis --param replay --values off,5,20 --runs 10 --trials 300 \
    --csv "$out/replay-runs.csv" --summary "$out/replay-summary.csv" --plot "$out/replay.png"
  era thesis sweep $thesis --param target --values off,100,1000 --runs 10 --trials 300 \
    --csv "$out/target-runs.csv" --summary "$out/target-summary.csv" --plot "$out/target.png"
}

section_6_1() {
  # the blocking 10 mm holes: can a shorter action period or a longer horizon make them learnable?
  era thesis sweep $thesis --param period --values 0.02,0.05 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set gamma=0.95 \
    --csv "$out/blocking-period-runs.csv" --summary "$out/blocking-period-summary.csv" --plot "$out/blocking-period.png"
  era thesis sweep $thesis --param gamma --values 0.8,0.9,0.95 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set period=0.02 \
    --csv "$out/blocking-gamma-runs.csv" --summary "$out/blocking-gamma-summary.csv" --plot "$out/blocking-gamma.png"
}

section_7_1() {
  # Table 4.1 on the candidate default (blocking holes, gamma 0.95, actions every 0.02 s), 10 runs
  era thesis sweep $thesis --param alpha --values 0.01,0.1,0.2,0.3,0.5,0.7 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set period=0.02 --set gamma=0.95 \
    --csv "$out/candidate-alpha-runs.csv" --summary "$out/candidate-alpha-summary.csv" --plot "$out/candidate-alpha.png"
}

section_7_2() {
  # the baseline that "first full trial" must beat: nets that do not learn (alpha = 1e-9), same seeds
  era thesis sweep $thesis --param alpha --values 1e-9 --runs 20 --trials 300 \
    --csv "$out/frozen-runs.csv" --summary "$out/frozen-summary.csv"
  era thesis sweep $thesis --param alpha --values 1e-9 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set period=0.02 --set gamma=0.95 \
    --csv "$out/candidate-frozen-runs.csv" --summary "$out/candidate-frozen-summary.csv"
  era thesis sweep $thesis --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set period=0.02 --set gamma=0.95 \
    --csv "$out/candidate-table41-runs.csv" --summary "$out/candidate-table41-summary.csv" --plot "$out/candidate-table41.png"
}

section_6_2() {
  # physics and set-up knobs: rolling resistance, servo rate, random training starts (10 runs each)
  era thesis sweep $thesis --param rolling --values 0,1e-4,1e-3,3e-3,1e-2 --runs 10 --trials 300 \
    --csv "$out/rolling-runs.csv" --summary "$out/rolling-summary.csv" --plot "$out/rolling.png"
  era thesis sweep $thesis --param rolling --values 1e-4,1e-3,3e-3,1e-2 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" \
    --csv "$out/blocking-rolling-runs.csv" --summary "$out/blocking-rolling-summary.csv" --plot "$out/blocking-rolling.png"
  era thesis sweep $thesis --param servo --values 6,20,60,600 --runs 10 --trials 300 \
    --csv "$out/servo-runs.csv" --summary "$out/servo-summary.csv" --plot "$out/servo.png"
  era thesis sweep $thesis --param start --values fixed,random --runs 10 --trials 300 \
    --csv "$out/start-runs.csv" --summary "$out/start-summary.csv"
  era thesis sweep $thesis --param start --values fixed,random --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set period=0.02 --set gamma=0.95 \
    --csv "$out/candidate-start-runs.csv" --summary "$out/candidate-start-summary.csv"
  for r in 1e-3 3e-3 1e-2; do
    era thesis train --random-policy 500 --seed 7 --set rolling=$r
    era thesis train --maze "$out/mazes/two-holes-r0.010.maze" --random-policy 500 --seed 7 --set rolling=$r
  done
}

section_6_3() {
  # blocking holes with more rolling resistance: nets that cannot learn, against learning ones (same seeds)
  era thesis sweep $thesis --param alpha --values 1e-9,0.2 --runs 10 --trials 300 \
    --set maze="$out/mazes/two-holes-r0.010.maze" --set rolling=3e-3 \
    --csv "$out/blocking-rolling-frozen-runs.csv" --summary "$out/blocking-rolling-frozen-summary.csv"
}

section_2_2() {
  # Table 4.1 with a trial cap of 1000: does the strict measure catch up given more trials?
  era thesis sweep $thesis --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 \
    --csv "$out/alpha-cap1000-runs.csv" --summary "$out/alpha-cap1000-summary.csv" --plot "$out/alpha-cap1000.png"
}

section_0_1() {
  # the temperature's floor: exploration that never quite stops
  era thesis sweep --param schedule --values exponential:1:0.0002:0.91,exponential:1:0.002:0.91,exponential:1:0.01:0.91,exponential:1:0.05:0.91,exponential:1:0.1:0.91 \
    --runs 10 --trials 1000 --csv "$out/floor-runs.csv" --summary "$out/floor-summary.csv" --plot "$out/floor.png"
  # Table 4.1 again with the temperature's floor at 0.1 (exploration never stops), cap 1000
  era thesis sweep --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 \
    --set schedule=exponential:1:0.1:0.91 \
    --csv "$out/floor-alpha-runs.csv" --summary "$out/floor-alpha-summary.csv" --plot "$out/floor-alpha.png"
}

section_0b2_1() {
  # section 0b': the same sweep with adaptive steps of up to 10 ms (2026-12-15)
  era thesis sweep --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 \
    --set schedule=exponential:1:0.1:0.91 --set max-step=0.01 \
    --csv "$out/adaptive-alpha-runs.csv" --summary "$out/adaptive-alpha-summary.csv"
  # ... and again once a ball rising out of the floor took long steps too (2026-12-15, later)
  era thesis sweep --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 \
    --set schedule=exponential:1:0.1:0.91 --set max-step=0.01 \
    --csv "$out/rising-alpha-runs.csv" --summary "$out/rising-alpha-summary.csv"
}

section_0_2() {
  # section 0: the default (floor 0.1), cap 1000
  era thesis sweep --param hidden --values 2,3,4,10,20,40 --runs 20 --trials 1000 \
    --csv "$out/floor-hidden-runs.csv" --summary "$out/floor-hidden-summary.csv" --plot "$out/floor-hidden.png"
  era thesis sweep --param alpha --values 1e-9 --runs 10 --trials 1000 \
    --csv "$out/floor-frozen-runs.csv" --summary "$out/floor-frozen-summary.csv"
  for p in "gamma 0.5,0.8,0.9,0.95" "period 0.02,0.05,0.1" "replay off,5,20" "target off,100,1000"; do
    set -- $p
    era thesis sweep --param "$1" --values "$2" --runs 10 --trials 1000 \
      --csv "$out/floor-$1-runs.csv" --summary "$out/floor-$1-summary.csv" --plot "$out/floor-$1.png"
  done
}

section_0b_1() {
  # section 0b: the same Table 4.1 at a 2 ms physics step
  era thesis train --random-policy 500 --seed 7 --set step=0.002
  era thesis sweep --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 --set step=0.002 \
    --csv "$out/step2ms-alpha-runs.csv" --summary "$out/step2ms-alpha-summary.csv" --plot "$out/step2ms-alpha.png"
}

section_0_3() {
  # section 0: floors above the default, and random training starts, 10 runs each
  era thesis sweep --param schedule --values exponential:1:0.1:0.91,exponential:1:0.2:0.91,exponential:1:0.3:0.91,exponential:1:0.5:0.91 \
    --runs 10 --trials 1000 --csv "$out/floor-high-runs.csv" --summary "$out/floor-high-summary.csv" --plot "$out/floor-high.png"
  era thesis sweep --param start --values random --runs 10 --trials 1000 \
    --csv "$out/floor-start-runs.csv" --summary "$out/floor-start-summary.csv"
}

section_0c_1() {
  # section 0c: epsilon-greedy exploration instead of Boltzmann
  era thesis sweep --param explore --values boltzmann,epsilon-greedy:0.02,epsilon-greedy:0.05,epsilon-greedy:0.1,epsilon-greedy:0.2 \
    --runs 10 --trials 1000 --csv "$out/explore-runs.csv" --summary "$out/explore-summary.csv" --plot "$out/explore.png"
  era thesis sweep --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 1000 \
    --set explore=epsilon-greedy:0.1 \
    --csv "$out/eps-alpha-runs.csv" --summary "$out/eps-alpha-summary.csv" --plot "$out/eps-alpha.png"
  era thesis sweep --param hidden --values 2,3,4,10,20,40 --runs 20 --trials 1000 --set explore=epsilon-greedy:0.1 \
    --csv "$out/eps-hidden-runs.csv" --summary "$out/eps-hidden-summary.csv" --plot "$out/eps-hidden.png"
}

section_S1_1() {
  # section S: the stable measure (issue "learning that lasts"), seeds 1-10 or 1-5; nothing chosen yet
  era thesis sweep --param gamma --values 0.8,0.9,0.95,0.98 --runs 10 --trials 600 --measure stable \
    --csv "$st/gamma-runs.csv" --curves "$st/gamma-curves.csv"
  era thesis sweep --param alpha --values 0.02,0.05,0.1,0.2 --runs 5 --trials 400 --measure stable \
    --csv "$st/a-runs.csv" --curves "$st/a-curves.csv"
  era thesis sweep --param schedule --values exponential:1:0.0002:0.99,exponential:1:0.01:0.99,constant:0.02,exponential:1:0.1:0.91 \
    --runs 5 --trials 400 --measure stable --csv "$st/s-runs.csv" --curves "$st/s-curves.csv"
  era thesis sweep --param architecture --values single-net,net-per-action --runs 5 --trials 400 --measure stable \
    --csv "$st/arch-runs.csv" --curves "$st/arch-curves.csv"
  era thesis sweep --param architecture --values single-net --set gamma=0.95 --set alpha=0.05 --runs 5 --trials 400 \
    --measure stable --csv "$st/arch2-runs.csv" --curves "$st/arch2-curves.csv"
  era thesis sweep --param motor-scale --values 0.333 --runs 5 --trials 400 --measure stable \
    --csv "$st/m-runs.csv" --curves "$st/m-curves.csv"
  era thesis sweep --param schedule --values exponential:1:0.2:0.91,exponential:1:0.5:0.91 --set explore=boltzmann-relative \
    --runs 5 --trials 400 --measure stable --csv "$st/rel-runs.csv" --curves "$st/rel-curves.csv"
  era thesis sweep --param gamma --values 0.8,0.95 $rel --runs 5 --trials 1000 --measure stable \
    --csv "$st/long-runs.csv" --summary "$st/long-sum.csv" --curves "$st/long-curves.csv" --plot "$st/long.png"
  era thesis sweep --param hidden --values 40 $rel --runs 5 --trials 400 --measure stable \
    --csv "$st/h40-runs.csv" --curves "$st/h40-curves.csv"
  era thesis sweep --param start --values random $rel --runs 5 --trials 400 --measure stable \
    --csv "$st/rs-runs.csv" --curves "$st/rs-curves.csv"
  era thesis sweep --param action-step --values 0.3,0.5 $rel --runs 5 --trials 400 --measure stable \
    --csv "$st/st-runs.csv" --curves "$st/st-curves.csv"
  era thesis sweep --param action-step --values 0.3 --runs 5 --trials 400 --measure stable \
    --csv "$st/st0-runs.csv" --curves "$st/st0-curves.csv"
  era thesis plot --curves "$st/gamma-curves.csv" --value 0.8 --value 0.98 --png "$st/stable-gamma-curves.png" \
    --title "Two holes, greedy plays every 10th trial from 10 starts, 10 runs (seeds 1-10): discount 0.8 and 0.98"
  era thesis plot --curves "$st/long-curves.csv" --png "$st/long-curves.png" \
    --title "Two holes, relative Boltzmann (T 1 to 0.5), alpha 0.05, 5 runs (seeds 1-5), cap 1000: discount 0.8 and 0.95"
  era thesis sweep --param advantage --values 0.3,0.1 --runs 5 --trials 400 --measure stable \
    --csv "$st/adv-runs.csv" --curves "$st/adv-curves.csv"
  era thesis sweep --param advantage --values 0.3,0.1 $rel --runs 5 --trials 400 --measure stable \
    --csv "$st/advrel-runs.csv" --curves "$st/advrel-curves.csv"
  era thesis sweep --param advantage --values 0.1 --runs 5 --trials 1000 --measure stable \
    --csv "$st/advlong-runs.csv" --curves "$st/advlong-curves.csv"
}

section_S2_1() {
  # section S, afterstates: one net valuing the commanded motor positions, uniform replay (10 runs, seeds 1-10)
  era thesis sweep --param architecture --values net-per-action,afterstate "${dqn[@]}" --runs 10 --trials 400 \
    --measure stable --csv "$st/as-runs.csv" --curves "$st/as-curves.csv"
  era thesis sweep --param architecture --values afterstate --runs 10 --trials 400 --measure stable \
    --csv "$st/asd-runs.csv" --curves "$st/asd-curves.csv"
  era thesis sweep --param activation --values tanh --set architecture=afterstate "${dqn[@]}" --runs 10 --trials 400 \
    --measure stable --csv "$st/ast-runs.csv" --curves "$st/ast-curves.csv"
  era thesis sweep --param activation --values tanh --set architecture=afterstate --runs 10 --trials 400 \
    --measure stable --csv "$st/asdt-runs.csv" --curves "$st/asdt-curves.csv"
  era thesis plot --curves "$st/as-curves.csv" --value net-per-action --value afterstate --png "$st/afterstate-curves.png" \
    --title "greedy plays every 10th trial, uniform replay, target nets, gamma 0.95, alpha 0.02 (seeds 1-10)"
}

section_S3_1() {
  # section S3, the candidate for learning that lasts, chosen on seeds 1-5, reported on seeds 11-30
  era thesis sweep --param architecture --values afterstate "${dqn[@]}" --set explore=boltzmann-relative \
    --set temperature=1:0.5 --set start=random --runs 10 --trials 400 --measure stable \
    --csv "$st/asr-runs.csv" --curves "$st/asr-curves.csv"
  one --param activation --values tanh "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-e1-runs.csv" --curves "$st/cand-e1-curves.csv"
  one --param activation --values lin "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-e2-runs.csv" --curves "$st/cand-e2-curves.csv"
  one --param hidden --values 40 "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 800 \
    --csv "$st/cand-f1-runs.csv" --curves "$st/cand-f1-curves.csv"
  one --param hidden --values 64 "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-f2-runs.csv" --curves "$st/cand-f2-curves.csv"
  one --param gamma --values 0.98 "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-v1-runs.csv" --curves "$st/cand-v1-curves.csv"
  one --param alpha --values 0.005 "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-v2-runs.csv" --curves "$st/cand-v2-curves.csv"
  one --param target --values 5000 "${cand[@]}" --set explore=epsilon-greedy:0.1 --trials 400 \
    --csv "$st/cand-w1-runs.csv" --curves "$st/cand-w1-curves.csv"
  one --param explore --values epsilon-greedy:0.05 "${cand[@]}" --trials 400 \
    --csv "$st/cand-w2-runs.csv" --curves "$st/cand-w2-curves.csv"
  one --param gamma --values 0.95 "${cand[@]}" --set explore=epsilon-greedy:0.1 --area 0 \
    --set maze=tests/data/two-areas.maze --trials 300 --csv "$st/cand-area0-runs.csv" --curves "$st/cand-area0-curves.csv"
  era thesis sweep --param explore --values epsilon-greedy:0.05 "${cand[@]}" --runs 20 --seed 11 --trials 800 \
    --measure stable --csv "$st/cand-val-runs.csv" --summary "$st/cand-val-summary.csv" --curves "$st/cand-val-curves.csv"
}

section_S3_2() {
  # does it last? each stable run of the validation trained to its learnt trial + 100, then 50 fresh starts
  while IFS=, read -r seed learnt _; do
    era thesis train --seed "$seed" "${cand[@]}" --set explore=epsilon-greedy:0.05 --measure stable \
      --trials $((learnt + 100)) --keep-going --out "$st/last-$seed.qcon" --json > /dev/null
    era thesis eval --agent "$st/last-$seed.qcon" --starts 50 --seed 1000 --json > "$st/last-$seed.json"
    rm -f "$st/last-$seed.qcon"
  done < <(awk -F, 'NR > 1 && $10 != "" {print $4 "," $10}' "$st/cand-val-runs.csv")
}

section_S3_3() {
  # seeds 6-10: the candidate, and 8 replay draws per step
  for draws in 4 8; do
    era thesis sweep --param replay --values uniform:100000:$draws "${cand[@]}" --set explore=epsilon-greedy:0.05 --runs 5 \
      --seed 6 --trials 800 --measure stable --csv "$st/cand-h$((draws / 4))-runs.csv" --curves "$st/cand-h$((draws / 4))-curves.csv"
  done
  era thesis sweep --param schedule --values exponential:0.1:0.02:0.99 "${cand[@]}" --set explore=epsilon-annealed --runs 5 \
    --seed 6 --trials 800 --measure stable --csv "$st/cand-h3-runs.csv" --curves "$st/cand-h3-curves.csv"
}

section_S4_1() {
  # section S4, the format example's area 0 with the default learner (seeds 1-5, cap 300)
  era fixed sweep --param gamma --values 0.95,0.98,0.99 "${area[@]}" --csv "$ar/gamma-runs.csv" --curves "$ar/gamma-curves.csv"
  era fixed sweep --param explore --values epsilon-greedy:0.2,epsilon-annealed,boltzmann-relative \
    --set schedule=exponential:0.5:0.05:0.99 "${area[@]}" --csv "$ar/explore-runs.csv" --curves "$ar/explore-curves.csv"
  era fixed sweep --param explore --values epsilon-persistent:0.02:100,epsilon-persistent:0.05:100,epsilon-persistent:0.1:100 \
    "${area[@]}" --csv "$ar/persistent-runs.csv" --curves "$ar/persistent-curves.csv"
  era fixed sweep --param period --values 0.025,0.1 "${area[@]}" --csv "$ar/period-runs.csv" --curves "$ar/period-curves.csv"
}

section_S4_2() {
  # section S4's addendum: larger motor steps, settings on top of 0.3 deg, and lessons from the path-following rule
  s4b step --param action-step --values 0.3,1
  s4b step-b --param action-step --values 0.2,0.5
  s4b pers --param explore --values epsilon-persistent:0.05:100 --set action-step=0.3
  s4b gamma --param gamma --values 0.98,0.9 --set action-step=0.3
  s4b period --param period --values 0.1 --set action-step=0.3
  s4b arch --param architecture --values net-per-action,single-net --set action-step=0.3
  s4b thesis --param action-step --values 0.1,0.3 --learner thesis
  s4b hidden --param hidden --values 80 --set action-step=0.3
  s4b teach --param teacher --values 2,5
  s4b teach3 --param teacher --values 2,5 --set action-step=0.3
  era pre-s20 plot --curves "$ar/gamma-curves.csv" --value 0.95 --png "$ar/area0-curves.png" \
    --title "format example, area 0: greedy plays every 10th trial, the default learner (seeds 1-5)"
}

section_S5_1() {
  # section S5, Tables 4.1 and 4.2 on the stable measure with the thesis learner (20 runs, cap 400)
  era fixed sweep --learner thesis --param alpha --values 0.01,0.1,0.2,0.25,0.3,0.4,0.5,0.7 --runs 20 --trials 400 \
    --csv "$st/table41-runs.csv" --summary "$st/table41-summary.csv"
  python3 scripts/plot-thesis-table.py "$st/table41-summary.csv" 4.1 "$st/table41.png" \
    "Table 4.1 on the stable measure: the thesis learner, 20 runs per value, cap 400"
  era fixed sweep --learner thesis --param hidden --values 2,3,4,10,20,40 --runs 20 --trials 400 \
    --csv "$st/table42-runs.csv" --summary "$st/table42-summary.csv"
  python3 scripts/plot-thesis-table.py "$st/table42-summary.csv" 4.2 "$st/table42.png" \
    "Table 4.2 on the stable measure: the thesis learner, 20 runs per value, cap 400"
}

section_S3_4() {
  # section S3's last paragraph: the default and persistent epsilon-greedy on seeds 1-10, cap 800
  era fixed sweep --param explore --values epsilon-greedy:0.05,epsilon-persistent:0.05:100 --runs 10 --trials 800 \
    --csv "$st/persistent-runs.csv" --summary "$st/persistent-summary.csv" --curves "$st/persistent-curves.csv"
}

section_S3_5() {
  # section S3, the defaults at the default cap (1000) on seeds 11-30, and three tries on seeds 1-10 (cap 800) against
  # the forgetting that is left (the first two were stopped after 5 and 4 runs: their journals are kept)
  era fixed sweep --param explore --values epsilon-greedy:0.05 --runs 20 --seed 11 --trials 1000 --csv "$st/def-val-runs.csv" \
    --summary "$st/def-val-summary.csv" --curves "$st/def-val-curves.csv"
  era fixed sweep --param explore --values epsilon-greedy:0.05 --runs 20 --seed 11 --trials 1000 --set max-step=0.01 \
    --csv "$st/adaptive-def-val-runs.csv" --summary "$st/adaptive-def-val-summary.csv" --curves "$st/adaptive-def-val-curves.csv"
  # ... and its stable agents 100 trials after their learnt trial, from 50 fresh starts
  lasting_check "$st/adaptive-def-val-runs.csv" "$st/adaptive-lasting.csv" era fixed train --set max-step=0.01
  era fixed train --seed 22 --trials 770 --keep-going --out "$st/last-22.qcon" --json >/dev/null
  era pre-s20 eval --agent "$st/last-22.qcon" --starts 50 --seed 1000 --json >"$st/last-22.json"
  rm -f "$st/last-22.qcon"
  era fixed sweep --param replay --values uniform:1000000:4 --runs 10 --trials 800 --journal "$st/cap1m-partial-records.csv"
  era fixed sweep --param alpha-schedule --values exponential:0.01:0.002:0.995,exponential:0.01:0.002:0.998 --runs 10 \
    --trials 800 --journal "$st/adecay-partial-records.csv"
  era fixed sweep --param target --values 3000 --runs 10 --trials 800 --csv "$st/t3k-runs.csv" --curves "$st/t3k-curves.csv"
}

section_S6_1() {
  # S6. the whole labyrinth: areas, committees, start-to-goal play (2026-12-15)
  era fixed play --follow-path --maze classic --episodes 100 --max-actions 6000 >"$ar/classic-follow.txt"
  for m in easy classic; do
    era fixed train --maze "$m" --all-areas --trials 300 --seed 1 --out "$ar/$m.committee" >"$ar/$m-train.txt"
    era fixed play --agent "$ar/$m.committee" --episodes 100 >"$ar/$m-play.txt"
  done
  # S6, the thesis's Figures 4.7 and 4.8 on classic's first two areas: 10 runs of 300 trials each, every run to the cap
  for k in 0 1; do
    name=$([ "$k" = 0 ] && echo fig47-a1 || echo fig48-a2)
    era fixed sweep --param maze --values classic --area "$k" --runs 10 --trials 300 --keep-going \
      --csv "$ar/$name-runs.csv" --summary "$ar/$name-summary.csv" --curves "$ar/$name-curves.csv" >/dev/null
  done
  era pre-s20 plot --curves "$ar/fig47-a1-curves.csv" --png "$ar/fig47-a1-curves.png" \
    --title "classic area a1: 10 runs of 300 trials (thesis Figure 4.7)"
  era pre-s20 plot --curves "$ar/fig48-a2-curves.csv" --png "$ar/fig48-a2-curves.png" \
    --title "classic area a2: 10 runs of 300 trials (thesis Figure 4.8)"
  # the same with 0.3 deg action steps
  for k in 0 1; do
    name=$([ "$k" = 0 ] && echo step03-a1 || echo step03-a2)
    era fixed sweep --param action-step --values 0.3 --set maze=classic --area "$k" --runs 10 --trials 300 --keep-going \
      --csv "$ar/$name-runs.csv" --summary "$ar/$name-summary.csv" --curves "$ar/$name-curves.csv" >/dev/null
  done
}

section_S3_6() {
  # S3, three more tries under the new defaults (adaptive steps, 2026-12-15): seeds 1-10 to choose, 11-30 to report
  era pre-s20 sweep --param start --values fixed,random "${sel[@]}" --csv "$st/start-sel-runs.csv" \
    --summary "$st/start-sel-summary.csv" --curves "$st/start-sel-curves.csv"
  era pre-s20 sweep --param start-span --values 0.5 --set start=random "${sel[@]}" --csv "$st/span-sel-runs.csv" \
    --summary "$st/span-sel-summary.csv" --curves "$st/span-sel-curves.csv"
  era pre-s20 sweep --param average --values off,0.0001,0.00001 "${sel[@]}" --csv "$st/avg-sel-runs.csv" \
    --summary "$st/avg-sel-summary.csv" --curves "$st/avg-sel-curves.csv"
  era pre-s20 sweep --param advantage --values 0.5 "${sel[@]}" --csv "$st/adv-sel-runs.csv" \
    --summary "$st/adv-sel-summary.csv" --curves "$st/adv-sel-curves.csv"
  era pre-s20 sweep --param gamma --values 0.98 "${sel[@]}" --csv "$st/g98-sel-runs.csv" \
    --summary "$st/g98-sel-summary.csv" --curves "$st/g98-sel-curves.csv"
  era pre-s20 sweep --param average --values off,0.00001 --runs 20 --seed 11 --trials 1000 --csv "$st/avg-val-runs.csv" \
    --summary "$st/avg-val-summary.csv" --curves "$st/avg-val-curves.csv"
  era pre-s20 plot --curves "$st/avg-val-curves.csv" --png "$st/avg-val-curves.png" \
    --title "two holes, seeds 11-30, cap 1000: the default against greedy play from averaged nets (rate 1e-5)"
}

section_S4_3() {
  # S4's addendum, a cost per action on top of 0.3 deg (2026-12-15, adaptive steps)
  era pre-s7 sweep --param reward --values -0.5/-0.01,-0.5/-0.03 --set action-step=0.3 "${fixed_area[@]}" \
    --csv "$ar/s4b-cost-runs.csv" --summary "$ar/s4b-cost-summary.csv" --curves "$ar/s4b-cost-curves.csv"
}

section_S3_7() {
  # S3 under the rising rule (2026-12-15, later): the defaults of then (average off) on seeds 11-30, averaging chosen
  # on seeds 1-10, and the new default (average 3e-6) on 11-30 with its stable agents 100 trials on
  era pre-s20 sweep --param average --values off --runs 20 --seed 11 --trials 1000 --csv "$st/rising-def-val-runs.csv" \
    --summary "$st/rising-def-val-summary.csv" --curves "$st/rising-def-val-curves.csv"
  era pre-s20 sweep --param average --values off,0.00001,0.000003 --runs 10 --seed 1 --trials 1000 \
    --csv "$st/rising-avg-sel-runs.csv" --summary "$st/rising-avg-sel-summary.csv" --curves "$st/rising-avg-sel-curves.csv"
  era pre-s20 sweep --param average --values 0.000003 --runs 20 --seed 11 --trials 1000 --csv "$st/rising-avg-val-runs.csv" \
    --summary "$st/rising-avg-val-summary.csv" --curves "$st/rising-avg-val-curves.csv"
  lasting_check "$st/rising-avg-val-runs.csv" "$st/rising-avg-lasting.csv" era pre-s20 train
}

section_S4_4() {
  # S4's addendum: averaged nets on the format example's areas, 10 seeds each (2026-12-15, later)
  for k in 0 1; do
    era pre-s7 sweep --param average --values off,0.000003 --set maze=tests/data/two-areas.maze --area "$k" --runs 10 \
      --trials 300 --csv "$ar/avg-a$k-runs.csv" --summary "$ar/avg-a$k-summary.csv" --curves "$ar/avg-a$k-curves.csv"
  done
  era pre-s7 sweep --param explore --values epsilon-persistent:0.05:100,epsilon-persistent:0.1:100 --area 0 "${fa[@]}" \
    --csv "$ar/pers10-pers01-runs.csv" --curves "$ar/pers10-pers01-curves.csv"
  era pre-s7 sweep --param explore --values epsilon-greedy:0.05,epsilon-persistent:0.1:100 --area 1 "${fa[@]}" \
    --csv "$ar/pers10-fa1-runs.csv" --curves "$ar/pers10-fa1-curves.csv"
}

section_S3_8() {
  # S3, the same defaults with a cap of 2000 trials
  era pre-s20 sweep --param explore --values epsilon-greedy:0.05 --runs 10 --seed 1 --trials 2000 --set average=off \
    --csv "$st/cap2k-sel-runs.csv" --summary "$st/cap2k-sel-summary.csv" --curves "$st/cap2k-sel-curves.csv"
  era pre-s20 sweep --param explore --values epsilon-greedy:0.05 --runs 20 --seed 11 --trials 2000 --set average=off \
    --csv "$st/cap2k-val-runs.csv" --summary "$st/cap2k-val-summary.csv" --curves "$st/cap2k-val-curves.csv"
}

section_S7_1() {
  # S7, areas that learn and committees that reach the goal (2026-12-15, later). The tuning runs in s7-tune/ were made
  # with the settings of their values on top of the area defaults of the day (classic a1 and a2, seeds 1-10, cap 300),
  # e.g. for the 64 replayed updates:
  #   brio sweep --param replay --values uniform:100000:32,uniform:100000:64 --set maze=classic --set inputs=path \
  #     --area K --runs 10 --trials 300 --keep-going --csv s7-tune/r32-cK-runs.csv --curves s7-tune/r32-cK-curves.csv
  # the area defaults now, seeds 1-10 (the choice of inputs) and 11-30 (held out), and the format example
  for k in 0 1; do
    n=$([ "$k" = 0 ] && echo a1 || echo a2)
    era pre-s20 sweep --param inputs --values thesis,path --set maze=classic --area "$k" --runs 10 --seed 1 --trials 500 \
      --keep-going --csv "$ar/s7-sel-$n-runs.csv" --summary "$ar/s7-sel-$n-summary.csv" --curves "$ar/s7-sel-$n-curves.csv"
    era pre-s20 sweep --param maze --values classic --area "$k" --runs 20 --seed 11 --trials 500 --keep-going \
      --csv "$ar/s7-val-$n-runs.csv" --summary "$ar/s7-val-$n-summary.csv" --curves "$ar/s7-val-$n-curves.csv"
    era pre-s20 sweep --param maze --values tests/data/two-areas.maze --area "$k" --runs 10 --seed 1 --trials 500 --keep-going \
      --csv "$ar/s7-fmt-a$k-runs.csv" --summary "$ar/s7-fmt-a$k-summary.csv" --curves "$ar/s7-fmt-a$k-curves.csv"
  done
  era pre-s20 plot --curves "$ar/s7-val-a1-curves.csv" --png "$ar/s7-val-a1-curves.png" \
    --title "classic area a1: 20 held-out runs (seeds 11-30), the area defaults of section S7 (thesis Figure 4.7)"
  era pre-s20 plot --curves "$ar/s7-val-a2-curves.csv" --png "$ar/s7-val-a2-curves.png" \
    --title "classic area a2: 20 held-out runs (seeds 11-30), the area defaults of section S7 (thesis Figure 4.8)"
  for m in medium easy classic; do
    era pre-s20 train --maze "$m" --all-areas --trials 600 --seed 1 --out "$ar/s7-$m.committee" >"$ar/s7-$m-train.txt"
    era pre-s20 play --agent "$ar/s7-$m.committee" --episodes 100 >"$ar/s7-$m-play.txt"
  done
}

section_S7_2() {
  # S7, the committees' spread over seeds
  for m in medium easy classic; do
    for s in 2 3; do
      era pre-s20 train --maze "$m" --all-areas --trials 600 --seed "$s" --out "$ar/s7-tune/$m-seed$s.committee" \
        >"$ar/s7-tune/committee-$m-seed$s-train.txt"
      era pre-s20 play --agent "$ar/s7-tune/$m-seed$s.committee" --episodes 100 >"$ar/s7-tune/committee-$m-seed$s-play.txt"
    done
  done
}

section_S8_1() {
  # S8, hand-overs checked by the next area's policy (2026-12-16): the committees of seeds 1-3 (the default
  # --handover-check on), and seed 1 of medium with the check off (section S7's committee, bit for bit)
  era pre-s20 train --maze medium --all-areas --trials 600 --seed 1 --handover-check off --out "$s8/medium-off-1.committee" \
    >"$s8/medium-off-1-train.txt"
  era pre-s20 play --agent "$s8/medium-off-1.committee" --episodes 100 >"$s8/medium-off-1-play.txt"
  for m in medium easy classic; do
    for s in 1 2 3; do
      era pre-s20 train --maze "$m" --all-areas --trials 600 --seed "$s" --out "$s8/$m-on-$s.committee" >"$s8/$m-on-$s-train.txt"
      era pre-s20 play --agent "$s8/$m-on-$s.committee" --episodes 100 >"$s8/$m-on-$s-play.txt"
    done
  done
  for s in 7 8 12345; do era pre-s20 play --agent "$s8/easy-on-3.committee" --episodes 100 --seed "$s"; done
  # apps/agents/easy.committee was $s8/easy-on-3.committee (byte for byte on the build of 2026-12-16) until 2026-12-19
}

section_S8_2() {
  # S8, several committees with the best kept, and a cost per action (2026-12-16)
  for m in easy medium; do
    era pre-s20 train --maze "$m" --all-areas --trials 600 --seed 1 --committees 3 --out "$s8/$m-best3.committee" \
      >"$s8/$m-best3-train.txt"
    era pre-s20 play --agent "$s8/$m-best3.committee" --episodes 100 >"$s8/$m-best3-play.txt"
    era pre-s20 play --agent "$s8/$m-best3.committee" --episodes 100 --seed 7 >"$s8/$m-best3-play7.txt"
  done
  for s in 1 2 3; do
    for m in easy medium; do
      era pre-s20 train --maze "$m" --all-areas --trials 600 --seed "$s" --set reward=-0.5/-0.005 \
        --out "$s8/step-cost/$m-$s-0.005.committee" >"$s8/step-cost/$m-$s-0.005-train.txt"
      era pre-s20 play --agent "$s8/step-cost/$m-$s-0.005.committee" --episodes 100 >"$s8/step-cost/$m-$s-0.005-play.txt"
    done
  done
  era pre-s20 train --maze medium --all-areas --trials 600 --seed 4 --committees 3 --jobs 1 --out "$s8/medium-best456.committee" \
    >"$s8/medium-best456-train.txt"
  era pre-s20 play --agent "$s8/medium-best456.committee" --episodes 100 >"$s8/medium-best456-play.txt"
}

section_S9_1() {
  # S9: the format example's areas with their entries declared, start clearance (not kept), keep=best (2026-12-16)
  for k in 0 1; do
    era pre-s20 sweep --param maze --values "$s9/two-areas-entries.maze" --area "$k" --runs 10 --seed 1 --trials 500 \
      --keep-going --csv "$s9/fmt-entries-a$k-runs.csv" --summary "$s9/fmt-entries-a$k-summary.csv" \
      --curves "$s9/fmt-entries-a$k-curves.csv"
    era pre-s20 plot --curves "$s9/fmt-entries-a$k-curves.csv" --png "$s9/fmt-entries-a$k-curves.png" \
      --title "format example area $k, its entry declared: 10 runs (seeds 1-10), the area defaults (thesis Figures 4.7/4.8)"
  done
  era pre-s20 train --maze tests/data/two-areas.maze --area 0 --seed 1 --trials 500 --keep-going --out "$s9/fmt-a0-seed1.qcon"
  era pre-s20 eval --agent "$s9/fmt-a0-seed1.qcon" --starts 40 --log "$s9/fmt-a0-seed1-eval.csv" >"$s9/fmt-a0-seed1-eval.txt"
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --set keep=best:3:30 --out "$s9/classic-keep-1.committee" \
    >"$s9/classic-keep-1-train.txt"
  era pre-s20 play --agent "$s9/classic-keep-1.committee" --episodes 100 >"$s9/classic-keep-1-play.txt"
  era pre-s20 train --maze classic --area 8 --seed 1 --trials 600 --keep-going --out "$s9/a9-seed1.qcon"
  era pre-s20 eval --agent "$s9/a9-seed1.qcon" --starts 30 --log "$s9/a9-seed1-eval.csv" >"$s9/a9-seed1-eval.txt"
  for m in classic "$s9/classic-a9-west2mm.maze"; do
    tag=$([ "$m" = classic ] && echo a9 || echo a9-west2mm)
    era pre-s20 sweep --param maze --values "$m" --area 8 --runs 10 --seed 1 --trials 600 --keep-going \
      --csv "$s9/$tag-runs.csv" --curves "$s9/$tag-curves.csv"
  done
}

section_S11_1() {
  # section S11: classic's areas alone, where the chain breaks, the hand-over check's length and a wall hold
  for a in $(seq 0 26); do
    era pre-s20 train --maze classic --area "$a" --trials 600 --seed 1 --keep-going --out "$s11/alone-a$a.qcon" >/dev/null
    era pre-s20 eval --agent "$s11/alone-a$a.qcon" --starts 30 --seed 1000 >"$s11/alone-a$a-eval.txt"
  done
  for hold in 0 0.003; do
    for seed in 1 2 3; do
      era pre-s20 train --maze classic --area 8 --trials 600 --seed "$seed" --keep-going --set wall-hold="$hold" \
        --out "$s11/a9-hold$hold-seed$seed.qcon" >/dev/null
      era pre-s20 eval --agent "$s11/a9-hold$hold-seed$seed.qcon" --starts 30 --seed 1000 >"$s11/a9-hold$hold-seed$seed-eval.txt"
    done
  done
  for run in "cl1:" "cl1-h120:--handover-check-actions 120" "cl1-wh3:--set wall-hold=0.003"; do
    tag="${run%%:*}"
    # shellcheck disable=SC2086
    era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 ${run#*:} --out "$s11/$tag.committee" >"$s11/$tag-train.txt"
    era pre-s20 play --agent "$s11/$tag.committee" --episodes 100 --trace "$s11/$tag-trace.csv" >"$s11/$tag-play.txt"
  done
}

section_S12_1() {
  # section S12: the two hand-over rules, alone and together, one seed per area and three; plays at 60 s and 240 s
  for run in "cl1-hs:--set handover-stop=0.002" "cl1-hi:--set handover-inside=on" \
    "cl1-his:--set handover-inside=on --set handover-stop=0.002" \
    "cl1-both-s3:--area-seeds 3 --set handover-inside=on --set handover-stop=0.002"; do
    tag="${run%%:*}"
    # shellcheck disable=SC2086
    era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 ${run#*:} --out "$s12/$tag.committee" >"$s12/$tag-train.txt"
    era pre-s20 play --agent "$s12/$tag.committee" --episodes 100 >"$s12/$tag-play.txt"
  done
  for seed in 1 7 8; do
    era pre-s20 play --agent "$s12/cl1-both-s3.committee" --episodes 100 --seed "$seed" --max-actions 4800 \
      >"$s12/cl1-both-s3-play-240s-seed$seed.txt"
  done
}

section_S13_1() {
  # section S13: hand-over rounds that play to 240 s, the best round kept (6 rounds, the defaults since); with 3 rounds
  # the best of seed 1's rounds is its last, so "--handover-rounds 3" gives the row "3, at 240 s"; the row "6, the last
  # kept" came from a build between the two changes and is not reproduced here
  for run in "cl1-r240:1:--handover-rounds 3" "cl1-best6:1:--handover-rounds 6" "cl2-best6:2:--handover-rounds 6"; do
    tag="${run%%:*}"
    rest="${run#*:}"
    # shellcheck disable=SC2086
    era pre-s20 train --maze classic --all-areas --trials 600 --seed "${rest%%:*}" --area-seeds 3 ${rest#*:} --polish-rounds 0 \
      --out "$s13/$tag.committee" >"$s13/$tag-train.txt"
    for seed in 1 7 8; do
      era pre-s20 play --agent "$s13/$tag.committee" --episodes 100 --seed "$seed" >"$s13/$tag-play$seed.txt"
    done
  done
}

section_S14_1() {
  # section S14: the format example's areas under the area defaults of 2026-12-17 (outputs beside S13's)
  for k in 0 1; do
    era pre-s20 sweep --param maze --values docs/results/areas/s9/two-areas-entries.maze --area "$k" --runs 10 --seed 1 \
      --trials 500 --keep-going --csv "$s13/fmt500-a$k-runs.csv" --summary "$s13/fmt500-a$k-summary.csv" \
      --curves "$s13/fmt500-a$k-curves.csv"
    era pre-s20 plot --curves "$s13/fmt500-a$k-curves.csv" --png "$s13/fmt500-a$k-curves.png" \
      --title "format example area $k, its entry declared: 10 runs (seeds 1-10), the area defaults of 2026-12-17 (thesis Figures 4.7/4.8)"
    era pre-s20 train --maze docs/results/areas/s9/two-areas-entries.maze --area "$k" --seed 6 --trials 500 --keep-going \
      --curve "$s13/s6-a$k.csv" --out "$s13/s6-a$k.qcon" >/dev/null
  done
}

section_S13_2() {
  # section S13: a26 alone, 600 and 1200 trials, seeds 1-3
  for t in 600 1200; do
    for seed in 1 2 3; do
      era pre-s20 train --maze classic --area 25 --trials "$t" --seed "$seed" --keep-going --out "$s13/a26/a26-t$t-s$seed.qcon" >/dev/null
      era pre-s20 eval --agent "$s13/a26/a26-t$t-s$seed.qcon" --starts 30 --seed 1000 >"$s13/a26/a26-t$t-s$seed-eval.txt"
    done
  done
  era pre-s20 eval --agent "$s13/a26/a26-t600-s1.qcon" --starts 30 --seed 1000 --log "$s13/a26/a26-log.csv" >/dev/null
}

section_S15_1() {
  # section S15: rounds from the best committee, and polish rounds (the default since then) on classic seeds 1 and 2
  # and on easy seed 3
  for run in "cl1-fb:classic:1:--area-seeds 3 --polish-rounds 0 --handover-from best" "cl1-pol:classic:1:--area-seeds 3" \
    "cl2-pol:classic:2:--area-seeds 3" "easy3-pol:easy:3:"; do
    tag="${run%%:*}"
    rest="${run#*:}"
    maze="${rest%%:*}"
    rest="${rest#*:}"
    # shellcheck disable=SC2086
    era pre-s20 train --maze "$maze" --all-areas --trials 600 --seed "${rest%%:*}" ${rest#*:} --out "$s15/$tag.committee" \
      >"$s15/$tag-train.txt"
    for seed in 1 7 8; do
      era pre-s20 play --agent "$s15/$tag.committee" --episodes 100 --seed "$seed" >"$s15/$tag-play$seed.txt"
    done
  done
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --area-seeds 3 --polish-rounds 0 \
    --out "$s15/cl1-nopolish.committee" >"$s15/cl1-nopolish-train.txt"
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --area-seeds 3 --handover-rounds 0 \
    --out "$s15/cl1-rounds0.committee" >"$s15/cl1-rounds0-train.txt"
}

section_S16_1() {
  # section S16: the default classic committee (seed 1) trained again by this build, and polish rounds that pick by the
  # board on classic seeds 1 and 2, with the shipped committee played on the same fresh play seeds
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --area-seeds 3 --handover-rounds 6 \
    --out "$s16/cl1-area.committee" >"$s16/cl1-area-train-fast.txt"
  for seed in 1 2; do
    era pre-s20 train --maze classic --all-areas --trials 600 --seed "$seed" --area-seeds 3 --handover-rounds 6 \
      --polish-pick board --out "$s16/cl$seed-board.committee" >"$s16/cl$seed-board-train.txt"
  done
  for play in 1 7 8 21 22 23 24 25; do
    era pre-s20 play --agent "$s16/cl1-board.committee" --episodes 100 --seed "$play" >"$s16/cl1-board-play$play.txt"
  done
  for play in 1 7 8; do
    era pre-s20 play --agent "$s16/cl2-board.committee" --episodes 100 --seed "$play" >"$s16/cl2-board-play$play.txt"
  done
  # the committee shipped then: the default command's, cl1-area.committee byte for byte
  for play in 21 22 23 24 25; do
    era pre-s20 play --agent "$s16/cl1-area.committee" --episodes 100 --seed "$play" >"$s16/shipped-play$play.txt"
  done
  mapfile -t pins < <(era_pins pre-s20 train --all-areas)
  bash bench/bench_committee.sh "$brio_bin" 1 "${pins[@]}" >"$s16/bench-committee.txt"
  # a26 cut in two by hand (the file is kept with the outputs)
  era pre-s20 train --maze "$s16/classic-a26-split.maze" --all-areas --trials 600 --seed 1 --area-seeds 3 --handover-rounds 6 \
    --out "$s16/split-cl1.committee" >"$s16/split-cl1-train.txt"
  for play in 1 7 8; do
    era pre-s20 play --agent "$s16/split-cl1.committee" --maze "$s16/classic-a26-split.maze" --episodes 100 --seed "$play" \
      >"$s16/split-cl1-play$play.txt"
  done
}

section_S17_1() {
  # section S17: the format example's areas (entries declared) under twelve settings, seeds 1-10, then replayed trial
  # endings on seeds 11-30 and on classic's a1 and a2 (the ensemble rows came from a scratch build and are not here)
  for a in 0 1; do
    area_sweep() { era pre-s20 sweep --area "$a" --trials 500 --keep-going "$@" >/dev/null; }
    area_sweep --param gamma --values 0.9,0.98 --set maze=$fmt --runs 10 --seed 1 --run-dir "$s17/g-a$a"
    area_sweep --param explore --values epsilon-persistent:0.1:100,epsilon-persistent:0.02:100 --set maze=$fmt \
      --runs 10 --seed 1 --run-dir "$s17/e-a$a"
    area_sweep --param average --values 0.000003,0.00003 --set maze=$fmt --runs 10 --seed 1 --run-dir "$s17/av-a$a"
    area_sweep --param period --values 0.1,0.025 --set maze=$fmt --runs 10 --seed 1 --run-dir "$s17/p-a$a"
    area_sweep --param gamma --values 0.975 --set period=0.025 --set maze=$fmt --runs 10 --seed 1 --run-dir "$s17/p25-a$a"
    for k in 4 16; do
      area_sweep --param replay --values uniform:100000:64:$k --set maze=$fmt --runs 10 --seed 1 --run-dir "$s17/t$k-a$a"
    done
    for k in 0 4; do
      area_sweep --param replay --values uniform:100000:64:$k --set maze=$fmt --runs 20 --seed 11 --run-dir "$s17/v$k-a$a"
      area_sweep --param replay --values uniform:100000:64:$k --set maze=classic --runs 10 --seed 1 --run-dir "$s17/c$k-a$a"
    done
  done
}

section_S18_1() {
  # section S18: sixteen polish rounds that pick by the board, classic seeds 1 and 2 (seed 1's is the shipped
  # committee), each played on fresh play seeds
  for seed in 1 2; do
    era pre-s20 train --maze classic --all-areas --trials 600 --seed "$seed" --area-seeds 3 --handover-rounds 6 \
      --polish-rounds 16 --polish-pick board --out "$s18/p16b-s$seed.committee" --json >"$s18/p16b-s$seed.json"
  done
  for play in 1 7 8 21 22 23 24 25 31 32 33 34 35; do
    era pre-s20 play --agent "$s18/p16b-s1.committee" --episodes 100 --seed "$play" >"$s18/p16b-s1-play$play.txt"
  done
  # four hand-over rounds; with 4 polish rounds the same committee as with 16
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --area-seeds 3 --handover-rounds 4 --polish-rounds 16 \
    --polish-pick board --out "$s18/h4p16b-s1.committee" --json >"$s18/h4p16b-s1.json"
  era pre-s20 train --maze classic --all-areas --trials 600 --seed 1 --area-seeds 3 --handover-rounds 4 --polish-rounds 4 \
    --polish-pick board --out "$s18/h4p4b-s1.committee" --json >"$s18/h4p4b-s1.json"
  for play in 1 7 8 21 22 23 24 25; do
    era pre-s20 play --agent "$s18/h4p16b-s1.committee" --episodes 100 --seed "$play" >"$s18/h4p16b-s1-play$play.txt"
  done
  for play in 31 32 33 34 35; do
    era pre-s20 play --agent "$s18/h4p4b-s1.committee" --episodes 100 --seed "$play" >"$s18/h4p4b-s1-play$play.txt"
  done
  for play in 21 22 23 24 25; do
    era pre-s20 play --agent "$s18/p16b-s2.committee" --episodes 100 --seed "$play" >"$s18/p16b-s2-play$play.txt"
  done
}

section_S20_1() {
  # section S20: per-start success of every seed's agent after 300 trials, the evaluation starts no agent passes, the
  # braking rule for starts and a finer action period (the start replay rows came from a scratch build, not kept)
  agents=$(mktemp -d)
  # fresh-starts.csv: setting, area, seed, the agent's successes from its own 10 evaluation starts (the defaults only)
  # and from 200 fresh ones; the setting is its --set options (none: the defaults)
  fresh_row() {
    local a=$1 seed=$2
    shift 2
    local name="$*" file="$agents/a$a-s$seed-$(echo "$*" | tr ' =' '_-').qcon" own=""
    era pre-s20 train --maze $fmt --area "$a" --seed "$seed" --trials 300 --keep-going "$@" --out "$file" >/dev/null
    [ -z "$name" ] && own=$(successes --agent "$file" --starts 10)
    name=$(echo "${name:-defaults}" | sed 's/--set //g')
    echo "\"$name\",$a,$seed,$own,$(successes --agent "$file" --starts 200 --seed 1000)"
  }
  {
    echo "setting,area,seed,evaluation_successes_of_10,fresh_successes_of_200"
    for a in 0 1; do for seed in $(seq 1 30); do fresh_row "$a" "$seed"; done; done
    for a in 0 1; do
      for seed in $(seq 1 10); do
        fresh_row "$a" "$seed" --set gamma=0.98
        fresh_row "$a" "$seed" --set gamma=0.985
        for g in 0.975 0.98 0.985 0.99; do fresh_row "$a" "$seed" --set period=0.025 --set gamma=$g; done
      done
    done
    for seed in $(seq 1 10); do
      fresh_row 1 "$seed" --set hidden=64
      fresh_row 1 "$seed" --set alpha=0.02
    done
  } >"$s20/fresh-starts.csv"
  # hard-starts.csv: how many of the 30 default agents succeed from each of the evaluation starts of seeds 30 and 18
  # (area 1) and 6, 1, 21 and 18 (area 0), without and with the braking rule for starts
  {
    echo "area,evaluation_seed,start_stop,start,agents_succeeding_of_30"
    for pair in 1:30 1:18 0:6 0:1 0:21 0:18 1:30:0.005 1:18:0.005 0:6:0.005; do
      IFS=: read -r a e stop <<<"$pair"
      stop=${stop:-off}
      for seed in $(seq 1 30); do
        era pre-s20 eval --agent "$agents/a$a-s$seed-.qcon" --starts 10 --seed "$e" --set start-stop=$stop --json |
          python3 -c 'import json, sys; print("".join("1" if p["success"] else "." for p in json.load(sys.stdin)["plays"]))'
      done | python3 -c 'import sys; r = sys.stdin.read().split(); [print(f"'"$a,$e,$stop"',{i + 1},{sum(x[i] == chr(49) for x in r)}") for i in range(10)]'
    done
  } >"$s20/hard-starts.csv"
  rm -r "$agents"
  for a in 0 1; do
    stable --param start-stop --values 0.002,0.005 --set maze=$fmt --area $a --runs 10 --seed 1 --csv "$s20/ks-a$a-runs.csv" --summary "$s20/ks-a$a-summary.csv"
    stable --param start-stop --values 0.005 --set maze=$fmt --area $a --runs 20 --seed 11 --csv "$s20/ksv-a$a-runs.csv" --summary "$s20/ksv-a$a-summary.csv"
    stable --param start-stop --values off --set maze=$fmt --set period=0.025 --set gamma=0.985 --area $a --runs 10 --seed 1 --csv "$s20/pv-a$a-s1-runs.csv" --summary "$s20/pv-a$a-s1-summary.csv"
    stable --param gamma --values 0.985 --set maze=$fmt --set period=0.025 --steps 1200 --area $a --runs 10 --seed 1 --csv "$s20/st-a$a-runs.csv" --summary "$s20/st-a$a-summary.csv"
  done
  stable --param start-stop --values off --set maze=$fmt --set period=0.025 --set gamma=0.985 --area 1 --runs 20 --seed 11 --csv "$s20/pv-a1-s11-runs.csv" --summary "$s20/pv-a1-s11-summary.csv"
  stable --param gamma --values 0.985 --set maze=$fmt --set period=0.025 --area 0 --runs 20 --seed 11 --csv "$s20/pv-a0-s11-runs.csv" --summary "$s20/pv-a0-s11-summary.csv"
  for sd in 1:10 11:20; do
    stable --param start-stop --values off --set maze=$fmt --set gamma=0.985 --area 0 --runs ${sd##*:} --seed ${sd%%:*} --csv "$s20/gv-a0-s${sd%%:*}-runs.csv" --summary "$s20/gv-a0-s${sd%%:*}-summary.csv"
  done
  stable --param reward --values -0.5/-0.001,-0.5/-0.003 --set maze=$fmt --area 0 --runs 10 --seed 1 --csv "$s20/rw-a0-runs.csv" --summary "$s20/rw-a0-summary.csv"
  stable --param gamma --values 0.985 --set maze=classic --set period=0.025 --area 0 --runs 10 --seed 1 --csv "$s20/cl-a0-runs.csv" --summary "$s20/cl-a0-summary.csv"
  # lessons from the path-following rule: the area defaults since this section (period 0.025, gamma 0.985, teacher 10)
  for a in 0 1; do
    stable --param teacher --values 10 --set maze=$fmt --set gamma=0.985 --area $a --runs 30 --seed 1 --csv "$s20/tg-a$a-runs.csv" --summary "$s20/tg-a$a-summary.csv"
    stable --param teacher --values 10 --set maze=$fmt --set gamma=0.985 --set period=0.025 --area $a --runs 30 --seed 1 --csv "$s20/tp-a$a-runs.csv" --summary "$s20/tp-a$a-summary.csv"
    stable --param teacher --values 10 --set maze=$fmt --set gamma=0.985 --set period=0.025 --area $a --runs 20 --seed 31 --csv "$s20/tph-a$a-runs.csv" --summary "$s20/tph-a$a-summary.csv"
  done
  stable --param teacher --values 10 --set maze=classic --set gamma=0.985 --set period=0.025 --area 0 --runs 10 --seed 1 --csv "$s20/tp-cl-a0-runs.csv" --summary "$s20/tp-cl-a0-summary.csv"
  stable --param teacher --values 10 --set maze=classic --set gamma=0.985 --set period=0.025 --area 1 --runs 10 --seed 1 --csv "$s20/tp-cl-a1-runs.csv" --summary "$s20/tp-cl-a1-summary.csv"
  # the committees of these areas (seed 1's is the shipped apps/agents/classic.committee), each played on fresh seeds;
  # (the brio binary itself, not the pinning wrapper: these train under the area defaults of this section)
  for seed in 1 2; do
    era pre-s25 train --maze classic --all-areas --trials 600 --seed "$seed" --area-seeds 3 \
      --out "$s20/committee/classic-s$seed.committee" --json >"$s20/committee/classic-s$seed.json"
  done
  for play in 1 7 8 21 22 23 24 25 31 32 33 34 35; do
    era pre-s20 play --agent "$s20/committee/classic-s1.committee" --episodes 100 --seed "$play" >"$s20/committee/classic-s1-play$play.txt"
  done
  for play in 1 7 8; do
    era pre-s20 play --agent "$s20/committee/classic-s2.committee" --episodes 100 --seed "$play" >"$s20/committee/classic-s2-play$play.txt"
  done
  rm "$s20/committee/classic-s1.committee" "$s20/committee/classic-s2.committee"
}

# the sections: name, what it reproduces; each runs its parts in the order the studies ran them
# section S23 (2026-12-21, issue "any seed"): the two holes defaults of before and after, their two changes alone,
# and restarts after 60 and 200 trials, on the choice seeds 1-30; the chosen defaults on the fresh block 1001-1020,
# each stable run trained again to its learnt trial + 100 and played from 50 fresh starts (seeds 900000 + seed)
section_S23_1() {
  local d=docs/results/two-holes/s23 seed learnt
  mkdir -p "$d"
  local c=(--runs 30 --seed 1 --trials 1000)
  era pre-s25 sweep --param restart --values off,100 --set average=0.000003 "${c[@]}" --csv "$d/choice-cold-runs.csv" \
    --summary "$d/choice-cold.csv"
  era pre-s25 sweep --param restart --values off,60,100,200 "${c[@]}" --csv "$d/choice-corrected-runs.csv" \
    --summary "$d/choice-corrected.csv"
  era pre-s25 sweep --param restart --values 100 --runs 20 --seed 1001 --trials 1000 --csv "$d/fresh-runs.csv" \
    --summary "$d/fresh.csv"
  echo "seed,learnt_trial,trained_to,eval_starts,eval_successes" >"$d/fresh-lasting.csv"
  tail -n +2 "$d/fresh-runs.csv" | awk -F, '$10 != "" {print $4, $10}' | while read -r seed learnt; do
    era pre-s25 train --seed "$seed" --trials $((learnt + 100)) --keep-going --out "$d/a.qcon" >/dev/null
    era pre-s25 eval --agent "$d/a.qcon" --starts 50 --seed $((900000 + seed)) --json |
      python3 -c "import json, sys; e = json.load(sys.stdin); print(f\"$seed,$learnt,$((learnt + 100)),{e['starts']},{e['successes']}\")" \
        >>"$d/fresh-lasting.csv"
  done
  rm -f "$d/a.qcon"
}

# section S24 (2026-12-21, issue "any seed"): classic's a2 under the area defaults of its day, with restarts, with its
# rectangle reaching the frame (the pocket with hole 1 inside it), and as a three-hole cut of the whole board
section_S24_1() {
  local d=docs/results/areas/s24 c=(--runs 10 --seed 1 --trials 500)
  era pre-s25 sweep --param restart --values off,100 --set maze=classic --area 1 "${c[@]}" --csv "$d/a2-defaults-runs.csv"
  era pre-s25 sweep --param restart --values off --set maze=$d/classic-a2-pocket.maze --area 1 "${c[@]}" \
    --csv "$d/a2-pocket-runs.csv"
  "$brio_bin" maze regions classic --max-holes 3 --out "$st/classic-three-holes.maze" >/dev/null
  era pre-s25 sweep --param restart --values off --set maze="$st/classic-three-holes.maze" --area 1 "${c[@]}" \
    --csv "$d/a2-three-hole-cut-runs.csv"
  rm -f "$st/classic-three-holes.maze"
}

# section S25 (2026-12-21, issue "any seed"): starts that braking keeps 5 mm clear of holes on classic's a1 and a2 and
# the format example's areas (choice seeds 1-30), then the area defaults with it on the fresh block 2001-2010; the
# shipped committees trained again under them and played; the default committee command on fresh seeds 5001-5005
section_S25_1() {
  local d=docs/results/areas/s25 m s seed c=(--trials 500 --param start-stop)
  era now sweep "${c[@]}" --values off,0.002,0.005 --set maze=classic --area 1 --runs 10 --seed 1 \
    --csv "$d/a2-s1-10-runs.csv" --summary "$d/a2-s1-10.csv"
  era now sweep "${c[@]}" --values off,0.005 --set maze=classic --area 1 --runs 20 --seed 11 \
    --csv "$d/a2-s11-30-runs.csv" --summary "$d/a2-s11-30.csv"
  era now sweep "${c[@]}" --values off,0.005 --set maze=classic --area 0 --runs 30 --seed 1 \
    --csv "$d/a1-s1-30-runs.csv" --summary "$d/a1-s1-30.csv"
  for a in 0 1; do
    era now sweep "${c[@]}" --values off,0.005 --set maze=tests/data/two-areas-entries.maze --area $a --runs 10 \
      --seed 1 --csv "$d/format-a$a-runs.csv" --summary "$d/format-a$a.csv"
    era now sweep "${c[@]}" --values 0.005 --set maze=classic --area $a --runs 10 --seed 2001 \
      --csv "$d/a$((a + 1))-2001-2010-runs.csv" --summary "$d/a$((a + 1))-2001-2010.csv"
  done
  # the shipped committees (apps/agents/agents.json gives each one's command and plays)
  for m in classic:1:--area-seeds:3 medium:2:--area-seeds:3 easy:1; do
    IFS=: read -r name seed extra <<<"$m"
    era now train --maze "$name" --all-areas --trials 600 --seed "$seed" ${extra//:/ } --out "$st/$name.committee" >/dev/null
    cmp "$st/$name.committee" "apps/agents/$name.committee"
    rm "$st/$name.committee"
  done
  echo "maze,seed,train_seconds,episodes,goals,mean_goal_time_s,weak_areas" >"$d/committees-5001-5005.csv"
  for seed in 5001 5002 5003 5004 5005; do
    for m in classic medium easy; do
      era now train --maze $m --all-areas --trials 600 --seed $seed --area-seeds 3 --out "$st/c.committee" --json >"$st/c.json"
      era now play --agent "$st/c.committee" --episodes 100 --seed 1 --json >"$st/p.json"
      python3 -c "import json, sys; t = json.load(open(sys.argv[1])); p = json.load(open(sys.argv[2])); print(f\"$m,$seed,{t['wall_seconds']:.1f},{p['episodes']},{p['goals']},{p['mean_goal_time_s']:.2f},{' '.join(w['name'] for w in t['weak_areas'])}\")" \
        "$st/c.json" "$st/p.json" >>"$d/committees-5001-5005.csv"
    done
  done
  rm -f "$st/c.committee" "$st/c.json" "$st/p.json"
}

# section S26 (2026-12-21, issue "fast play"): the path-speed planner on classic, medium and easy with both
# mechanisms, its defaults and its settings searched on the model, 10 episodes each
section_S26_1() {
  local d=docs/results/planner/s26 m u
  mkdir -p "$d"
  for m in classic medium easy; do
    for u in thesis real; do
      "$brio_bin" plan --maze $m --urdf $u --episodes 10 --json >"$d/$m-$u-defaults.json"
      "$brio_bin" plan --maze $m --urdf $u --episodes 10 --search --json >"$d/$m-$u-search.json"
    done
  done
}

# appends one committee's row to $4/committees.csv (the row's head $3, then the training's wall time from $1 and
# what brio play reported in $2; with $6 = shortcuts also its shortcuts and the outcome "trained") and one row per
# area to $4/committee-areas.csv, keyed by the head's first $5 fields (default 3)
committee_rows() {
  python3 - "$@" <<'PY'
import json, sys
t, p, head, d = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3], sys.argv[4]
keys = int(sys.argv[5]) if len(sys.argv) > 5 else 3
tail = f",{p['shortcuts']},trained" if len(sys.argv) > 6 and sys.argv[6] == "shortcuts" else ""
holes = " ".join(f"{h['hole']}:{h['episodes']}" for h in p["holes"])
mean = f"{p['mean_goal_time_s']:.2f}" if p["goals"] else ""
best = f"{p['best_goal_time_s']:.3f}" if p["goals"] else ""
with open(f"{d}/committees.csv", "a") as f:
    f.write(f"{head},{t['wall_seconds']:.1f},{p['episodes']},{p['goals']},{mean},{best},{holes},{p['timeouts']}{tail}\n")
key = ",".join(head.split(",")[:keys])
with open(f"{d}/committee-areas.csv", "a") as f:
    for a in p["areas"]:
        f.write(f"{key},{a['name']},{a['entered']},{a['passed']},{a['mean_time_s']:.3f}\n")
PY
}

# section S27 (2026-12-21, issue "fast play"): the planner by the committee's own discrete actions at five action
# steps, and committees trained with larger action steps and faster hand-overs (choice seeds 1-3, play seed 77)
section_S27_1() {
  local d=docs/results/planner/s27 m st
  mkdir -p "$d"
  for st in 0.1 0.2 0.3 0.5 1; do
    for m in classic easy; do
      "$brio_bin" plan --maze $m --actions discrete --action-step $st --control-rate 40 --episodes 10 --search \
        --search-episodes 10 --json >"$d/$m-thesis-discrete-$st-search.json"
    done
  done
}

section_S27_2() {
  local d=docs/results/fast/s27 st row board seed name sets
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "board,seed,setting,action_step_deg,handover,start_speed_m_s,start_tilt_deg,speed_rounds,train_wall_s,episodes,goals,mean_goal_time_s,best_goal_time_s,holes,timeouts" >"$d/committees.csv"
  echo "board,seed,setting,area,entered,passed,mean_time_s" >"$d/committee-areas.csv"
  # board seed name action-step handover start-speed start-tilt speed-rounds
  for row in "easy 1 base 0.1 0.1:1 0.1 1 0" "easy 1 step0.2 0.2 0.1:1 0.1 1 0" "easy 1 step0.3 0.3 0.1:1 0.1 1 0" \
    "easy 1 ho0.2 0.1 0.2:2 0.2 2 0" "easy 1 ho0.25 0.1 0.25:3 0.25 3 0" "easy 1 step0.3-ho0.15 0.3 0.15:2 0.15 2 0" \
    "easy 1 step0.3-ho0.25 0.3 0.25:3 0.25 3 0" "easy 1 step0.3-ho0.4 0.3 0.4:3 0.4 3 0" \
    "easy 1 step0.5-ho0.25 0.5 0.25:3 0.25 3 0" "easy 1 step0.3-ho0.25-speed8 0.3 0.25:3 0.25 3 8" "easy 2 base 0.1 0.1:1 0.1 1 0" "easy 2 step0.3-ho0.25 0.3 0.25:3 0.25 3 0" \
    "easy 3 base 0.1 0.1:1 0.1 1 0" "easy 3 step0.3-ho0.25 0.3 0.25:3 0.25 3 0" \
    "classic 1 base 0.1 0.1:1 0.1 1 0" "classic 1 step0.3 0.3 0.1:1 0.1 1 0" "classic 1 step0.5 0.5 0.1:1 0.1 1 0" \
    "classic 1 step0.3-ho0.15 0.3 0.15:2 0.15 2 0" "classic 1 step0.3-ho0.25 0.3 0.25:3 0.25 3 0" \
    "classic 2 step0.3-ho0.25 0.3 0.25:3 0.25 3 0" \
    "classic 1 step0.3-speed12 0.3 0.1:1 0.1 1 12"; do
    read -r board seed name step handover speed tilt rounds <<<"$row"
    sets=(--set "action-step=$step" --set "handover=$handover" --set "start-speed=$speed" --set "start-tilt=$tilt")
    local more=(--speed-rounds "$rounds")
    [ "$board" = classic ] && more+=(--area-seeds 3)
    era now train --maze $board --all-areas --trials 600 --seed $seed "${more[@]}" "${sets[@]}" --jobs 2 \
      --out "$st/c.committee" --json >"$st/t.json"
    "$brio_bin" play --agent "$st/c.committee" --episodes 100 --seed 77 --json >"$st/p.json"
    committee_rows "$st/t.json" "$st/p.json" "$board,$seed,$name,$step,$handover,$speed,$tilt,$rounds" "$d"
  done
  rm -rf "$st"
}

# section S28 (2026-12-22, issue "fast play"): the rollout planner (--rollouts) beside the path-speed planner alone,
# classic, medium and easy with both mechanisms, after --search, on play seeds 301-310; how classic on the real
# board moves with the tilt range and the servo acceleration (the mechanisms in docs/results/planner/s28/urdf); both
# by the committee's own discrete actions on easy and classic
section_S28_1() {
  local d=docs/results/planner/s28 m u v
  mkdir -p "$d"
  for m in classic medium easy; do
    for u in thesis real; do
      "$brio_bin" plan --maze $m --urdf $u --episodes 10 --seed 301 --search --json >"$d/$m-$u-alone.json"
      "$brio_bin" plan --maze $m --urdf $u --episodes 10 --seed 301 --search --rollouts --json >"$d/$m-$u-rollouts.json"
    done
  done
  for v in real-6deg real-11deg real-acc30; do
    "$brio_bin" plan --maze classic --urdf "$d/urdf/$v.urdf" --episodes 10 --seed 301 --search --rollouts --json \
      >"$d/classic-$v-rollouts.json"
  done
  # at 1000 rad/s^2 no setting of the search's grid reaches the goal from all its starts: the 8 deg board's is given
  "$brio_bin" plan --maze classic --urdf "$d/urdf/real-acc1000.urdf" --braking 0.7 --lead 0.02 --gain 8 \
    --tilt-limit 5 --episodes 10 --seed 301 --rollouts --json >"$d/classic-real-acc1000-rollouts.json"
  for m in easy classic; do
    "$brio_bin" plan --maze $m --actions discrete --control-rate 40 --episodes 10 --seed 301 --search \
      --search-episodes 10 --json >"$d/$m-thesis-discrete-alone.json"
    "$brio_bin" plan --maze $m --actions discrete --control-rate 40 --episodes 10 --seed 301 --search \
      --search-episodes 10 --rollouts --json >"$d/$m-thesis-discrete-rollouts.json"
  done
}

# the first real-board committees on easy and classic (choice seed 1, play seed 77; part 2 of S28): train, play
# 100 episodes
section_S28_2() {
  local d=docs/results/fast/s28 st row name step handover speed tilt alpha start wall sets board more h1 h2
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "board,mechanism,seed,setting,action_step_deg,handover,start_speed_m_s,start_tilt_deg,alpha,train_wall_s,episodes,goals,mean_goal_time_s,best_goal_time_s,holes,shortcuts,timeouts,outcome" >"$st/rows.csv"
  for row in base:0.1:0.1:1:0.1:1:0.04 s03:0.3:0.1:1:0.1:1:0.04 s03ho25a02:0.3:0.25:3:0.25:3:0.02 \
    s05ho25a02:0.5:0.25:3:0.25:3:0.02 s05ho40a02:0.5:0.4:5:0.4:5:0.02 s03ho25:0.3:0.25:3:0.25:3:0.04 \
    s05ho25:0.5:0.25:3:0.25:3:0.04 s10ho25:1:0.25:3:0.25:3:0.04 cbase:0.1:0.1:1:0.1:1:0.04 \
    cs03a02:0.3:0.1:1:0.1:1:0.02; do
    IFS=: read -r name step h1 h2 speed tilt alpha <<<"$row"
    handover="$h1:$h2"
    sets=(--set "action-step=$step" --set "handover=$handover" --set "start-speed=$speed" --set "start-tilt=$tilt"
      --set "alpha=$alpha")
    start=$(date +%s.%N)
    board=easy more=()
    if [[ $name == c* ]]; then board=classic more=(--area-seeds 3); fi
    if "$brio_bin" train --maze $board --all-areas --trials 600 --seed 1 "${more[@]}" --urdf real "${sets[@]}" \
      --jobs 1 --out "$st/$name.committee" --json >"$st/$name.train.json" 2>"$st/$name.train.err"; then
      wall=$(python3 -c "import sys; print(round(float(sys.argv[2]) - float(sys.argv[1])))" "$start" "$(date +%s.%N)")
      "$brio_bin" play --agent "$st/$name.committee" --episodes 100 --seed 77 --json >"$st/$name.play.json"
      python3 - "$st/$name.play.json" "$name,$step,$handover,$speed,$tilt,$alpha,$wall" >>"$st/rows.csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
holes = ";".join(str(h) for h in j["holes"])
print(f"{j['maze']},real,1,{sys.argv[2]},{j['episodes']},{j['goals']},{j['mean_goal_time_s']:.2f},"
      f"{j['best_goal_time_s']:.3f},{holes},{j['shortcuts']},{j['timeouts']},trained")
PY
    else
      echo "$board,real,1,$name,$step,$handover,$speed,$tilt,$alpha,,,,,,,,,diverged" >>"$st/rows.csv"
    fi
  done
  mv "$st/rows.csv" "$d/real-board-committees.csv"
  rm -rf "$st"
}

# one row of S29's CSVs: learner, board, seed, setting, trials, train_wall_s, the flat run's own counts (empty for a
# committee) and brio play's 100 episodes; outcome "diverged" when training stopped with exit 1
s29_row() {
  python3 - "$@" <<'PY'
import json, sys
learner, board, seed, setting, trials, wall, train, play = sys.argv[1:9]
head = f"{learner},{board},{seed},{setting},{trials},{wall}"
try:
    t = json.load(open(train))
except (OSError, ValueError):
    print(head + ",,,,,,,,,,,,diverged")
    sys.exit()
if learner == "flat":
    first = "" if t["first_goal_trial"] is None else t["first_goal_trial"]
    own = f"{t['played_s'] / 3600:.2f},{first},{t['best_trial_progress']:.3f}"
else:
    own = ",,"
p = json.load(open(play))
mean = "" if p["mean_goal_time_s"] is None else f"{p['mean_goal_time_s']:.2f}"
best = "" if p["best_goal_time_s"] is None else f"{p['best_goal_time_s']:.2f}"
holes = sum(h["episodes"] for h in p["holes"])
print(f"{head},{own},{p['episodes']},{p['goals']},{mean},{best},{p['mean_progress']:.3f},{holes},{p['timeouts']},"
      f"{p['shortcuts']},trained")
PY
}

s29_header="learner,board,seed,setting,trials,train_wall_s,played_h,first_goal_trial,best_trial_progress,episodes,goals,mean_goal_time_s,best_goal_time_s,mean_progress,holes,timeouts,shortcuts,outcome"

# trains one run of S29 (flat: brio train --whole-board; committee: the default command on one core) into $st and
# appends its row to $st/rows.csv
s29_run() {
  local learner=$1 board=$2 seed=$3 setting=$4 trials=$5 start wall name
  shift 5
  name="$learner-$board-$seed-$setting-$trials"
  start=$(date +%s.%N)
  if [ "$learner" = flat ]; then
    "$brio_bin" train --whole-board --maze "$board" --trials "$trials" --seed "$seed" "$@" --out "$st/$name.qcon" \
      --json >"$st/$name.train.json" 2>"$st/$name.train.err" || true
  else
    local more=()
    if [ "$board" = classic ]; then more=(--area-seeds 3); fi
    "$brio_bin" train --maze "$board" --all-areas --trials "$trials" --seed "$seed" "${more[@]}" --jobs 1 "$@" \
      --out "$st/$name.qcon" --json >"$st/$name.train.json" 2>"$st/$name.train.err" || true
  fi
  wall=$(python3 -c "import sys; print(round(float(sys.argv[2]) - float(sys.argv[1])))" "$start" "$(date +%s.%N)")
  if [ -f "$st/$name.qcon" ]; then
    "$brio_bin" play --agent "$st/$name.qcon" --episodes 100 --seed 77 --json >"$st/$name.play.json"
  else
    rm -f "$st/$name.train.json"
  fi
  s29_row "$learner" "$board" "$seed" "$setting" "$trials" "$wall" "$st/$name.train.json" "$st/$name.play.json" \
    >>"$st/rows.csv"
}

# the flat learner's choices on easy (choice seeds 1-3) and a first look at classic (seed 1)
section_S29_1() {
  local d=docs/results/fast/s29 st
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "$s29_header" >"$st/rows.csv"
  s29_run flat easy 1 a04-last 1000 --set alpha=0.04 --set keep=last
  s29_run flat easy 2 a04-last 1000 --set alpha=0.04 --set keep=last
  s29_run flat easy 1 a01-last 1000 --set keep=last
  s29_run flat easy 2 a01-last 1000 --set keep=last
  s29_run flat easy 1 a01-last-price 1000 --set keep=last --set reward=-0.5/-0.002
  s29_run flat easy 2 a01-last-price 1000 --set keep=last --set reward=-0.5/-0.002
  s29_run flat easy 1 a01-last-g995 1000 --set keep=last --set gamma=0.995
  s29_run flat easy 1 defaults 1000
  s29_run flat easy 2 defaults 1000
  s29_run flat easy 3 defaults 1000
  s29_run flat classic 1 defaults 1000
  s29_run flat classic 1 defaults 3000
  mv "$st/rows.csv" "$d/flat-choices.csv"
  rm -rf "$st"
}

# the flat learner beside the committee on the fresh block 8001-8003 (used once): easy both, classic the flat one
section_S29_2() {
  local d=docs/results/fast/s29 st seed
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "$s29_header" >"$st/rows.csv"
  for seed in 8001 8002 8003; do s29_run flat easy $seed defaults 1000; done
  for seed in 8001 8002 8003; do s29_run committee easy $seed defaults 600; done
  for seed in 8001 8002 8003; do s29_run flat classic $seed defaults 1000; done
  mv "$st/rows.csv" "$d/flat-vs-committee.csv"
  rm -rf "$st"
}

# section S30 (2026-12-25, issue "fast play"): lessons from the path-speed planner's law (teacher-rule=speed) beside
# the path-following rule's, in committees with the thesis's and with larger steps and faster hand-overs (choice
# seeds 1-3, play seed 77); also a price on time
s30_header="board,seed,setting,action_step_deg,handover,teacher_rule,teacher_every,step_reward,train_wall_s,episodes,goals,mean_goal_time_s,best_goal_time_s,holes,timeouts"

# trains one committee of S30 (the README's command on one core, with the row's settings) and plays it: a row into
# $d/committees.csv and one per area into $d/committee-areas.csv
s30_run() {
  local board=$1 seed=$2 name=$3 step=$4 handover=$5 rule=$6 every=$7 price=$8 speed tilt more=()
  speed=${handover%%:*}
  tilt=${handover##*:}
  [ "$board" = classic ] && more=(--area-seeds 3)
  "$brio_bin" train --maze "$board" --all-areas --trials 600 --seed "$seed" "${more[@]}" --jobs 1 \
    --set "action-step=$step" --set "handover=$handover" --set "start-speed=$speed" --set "start-tilt=$tilt" \
    --set "teacher-rule=$rule" --set "teacher=$every" --set "reward=-0.5/$price" --out "$st/c.committee" \
    --json >"$st/t.json"
  "$brio_bin" play --agent "$st/c.committee" --episodes 100 --seed 77 --json >"$st/p.json"
  committee_rows "$st/t.json" "$st/p.json" "$board,$seed,$name,$step,$handover,$rule,$every,$price" "$d"
}

section_S30_1() {
  local d=docs/results/fast/s30 st row
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "$s30_header" >"$d/committees.csv"
  echo "board,seed,setting,area,entered,passed,mean_time_s" >"$d/committee-areas.csv"
  # board seed name action-step handover teacher-rule teacher step-reward
  for row in "easy 1 base-speed 0.1 0.1:1 speed 10 0" "easy 1 base-speed-t2 0.1 0.1:1 speed 2 0" \
    "easy 1 fast-path 0.3 0.25:3 path 10 0" "easy 1 fast-speed 0.3 0.25:3 speed 10 0" \
    "easy 1 fast-speed-t2 0.3 0.25:3 speed 2 0" "easy 2 fast-speed 0.3 0.25:3 speed 10 0" \
    "easy 3 fast-speed 0.3 0.25:3 speed 10 0" "easy 1 fast-price 0.3 0.25:3 path 10 -0.01" \
    "easy 1 fast-speed-price 0.3 0.25:3 speed 10 -0.01" "classic 1 base-speed 0.1 0.1:1 speed 10 0" \
    "classic 1 step0.3-speed 0.3 0.1:1 speed 10 0" "classic 1 step0.3-speed-t2 0.3 0.1:1 speed 2 0" \
    "classic 1 fast-speed 0.3 0.25:3 speed 10 0" "classic 1 step0.3-path-t2 0.3 0.1:1 path 2 0" \
    "classic 2 step0.3-path 0.3 0.1:1 path 10 0" "classic 2 step0.3-speed-t2 0.3 0.1:1 speed 2 0"; do
    read -r board seed name step handover rule every price <<<"$row"
    s30_run "$board" "$seed" "$name" "$step" "$handover" "$rule" "$every" "$price"
  done
  rm -rf "$st"
}

# the setting chosen on classic's choice seeds (0.3 deg steps, lessons from the planner's law every 2nd trial) on the
# fresh block 8101-8103, used once (2026-12-25)
section_S30_2() {
  local d=docs/results/fast/s30/held-out st seed
  st=$(mktemp -d)
  mkdir -p "$d"
  echo "$s30_header" >"$d/committees.csv"
  echo "board,seed,setting,area,entered,passed,mean_time_s" >"$d/committee-areas.csv"
  for seed in 8101 8102 8103; do s30_run classic "$seed" step0.3-speed-t2 0.3 0.1:1 speed 2 0; done
  rm -rf "$st"
}

# section S31 (2026-12-25, issue "fast play"): the areas' discount with the planner's lessons every 2nd trial, at
# larger action steps, with moving hand-overs and under the real board's mechanism (choice seeds 1-2, play seed 77)
s31_header="board,mechanism,seed,setting,action_step_deg,handover,gamma,teacher_every,alpha,speed_rounds,train_wall_s,episodes,goals,mean_goal_time_s,best_goal_time_s,holes,timeouts,shortcuts,outcome"

# trains one committee of S31 (the README's command on one core with teacher-rule=speed and the row's settings; an
# alpha of - keeps the area default) and plays it; a training that stops because the Q values diverged gets a row
# with its outcome and no play
s31_run() {
  local board=$1 urdf=$2 seed=$3 name=$4 step=$5 handover=$6 gamma=$7 every=$8 alpha=$9 rounds=${10} speed tilt
  local more=(--speed-rounds "$rounds") head
  speed=${handover%%:*}
  tilt=${handover##*:}
  [ "$board" = classic ] && more+=(--area-seeds 3)
  [ "$alpha" != - ] && more+=(--set "alpha=$alpha")
  head="$board,$urdf,$seed,$name,$step,$handover,$gamma,$every,$alpha,$rounds"
  if "$brio_bin" train --maze "$board" --urdf "$urdf" --all-areas --trials 600 --seed "$seed" "${more[@]}" --jobs 1 \
    --set "action-step=$step" --set "handover=$handover" --set "start-speed=$speed" --set "start-tilt=$tilt" \
    --set teacher-rule=speed --set "teacher=$every" --set "gamma=$gamma" --out "$st/c.committee" --json \
    >"$st/t.json" 2>"$st/t.err"; then
    "$brio_bin" play --agent "$st/c.committee" --episodes 100 --seed 77 --json >"$st/p.json"
    committee_rows "$st/t.json" "$st/p.json" "$head" "$d" 4 shortcuts
  elif grep -q "diverge" "$st/t.err"; then
    echo "$head,,,,,,,,,diverged" >>"$d/committees.csv"
  else
    cat "$st/t.err" >&2
    return 1
  fi
}

s31_table() {
  echo "$s31_header" >"$d/committees.csv"
  echo "board,mechanism,seed,setting,area,entered,passed,mean_time_s" >"$d/committee-areas.csv"
}

section_S31_1() {
  local d=docs/results/fast/s31 st row
  st=$(mktemp -d)
  mkdir -p "$d"
  s31_table
  # board mechanism seed name action-step handover gamma teacher alpha speed-rounds
  for row in "classic thesis 1 step0.3-ho0.25 0.3 0.25:3 0.985 2 - 0" \
    "classic thesis 1 step0.3-g0.97 0.3 0.1:1 0.97 2 - 0" "classic thesis 2 step0.3-g0.97 0.3 0.1:1 0.97 2 - 0" \
    "classic thesis 1 step0.3-g0.95 0.3 0.1:1 0.95 2 - 0" "classic thesis 1 step0.5-g0.97 0.5 0.1:1 0.97 2 - 0" \
    "classic thesis 1 step1-g0.97 1 0.1:1 0.97 2 - 0" "classic thesis 2 step1-g0.97 1 0.1:1 0.97 2 - 0" \
    "classic real 1 step0.3 0.3 0.1:1 0.985 2 0.02 0" "classic real 1 step0.3-g0.97 0.3 0.1:1 0.97 2 0.02 0" \
    "classic real 1 step1 1 0.1:1 0.985 2 0.02 0" "easy thesis 1 step1-g0.97 1 0.1:1 0.97 2 - 0" \
    "classic real 1 step1-g0.97 1 0.1:1 0.97 2 0.02 0" "classic thesis 1 step1-g0.97-speed8 1 0.1:1 0.97 2 - 8" \
    "classic thesis 1 step1-g0.97-t10 1 0.1:1 0.97 10 - 0"; do
    read -r board urdf seed name step handover gamma every alpha rounds <<<"$row"
    s31_run "$board" "$urdf" "$seed" "$name" "$step" "$handover" "$gamma" "$every" "$alpha" "$rounds"
  done
  rm -rf "$st"
}

# the setting chosen on classic's choice seeds (1 deg steps, gamma 0.97, lessons from the planner's law every 2nd
# trial) on the fresh block 8201-8203, used once (2026-12-25)
section_S31_2() {
  local d=docs/results/fast/s31/held-out st seed
  st=$(mktemp -d)
  mkdir -p "$d"
  s31_table
  for seed in 8201 8202 8203; do s31_run classic thesis "$seed" step1-g0.97 1 0.1:1 0.97 2 - 0; done
  rm -rf "$st"
}

sections=(
  "1|the two holes geometry: a random policy and QCON against the hole radius"
  "2|Table 4.1, the learning rate (the thesis learner, 20 runs each)"
  "3|Table 4.2, the hidden units (the thesis learner, 20 runs each)"
  "4|discount, temperature schedule and action period"
  "5|beyond the thesis: lesson replay and target nets"
  "6|the blocking 10 mm holes"
  "7|Table 4.1 on the candidate"
  "0|the thesis learner with a temperature floor of 0.1"
  "0b2|adaptive physics steps, Table 4.1"
  "0b|a 2 ms physics step, Table 4.1"
  "0c|epsilon-greedy exploration instead of Boltzmann"
  "S1|the stable measure: the first runs"
  "S2|afterstates and uniform replay"
  "S3|the lasting learner: chosen on seeds 1-5, reported on seeds 11-30"
  "S4|the format example's areas with the lasting learner"
  "S5|Tables 4.1 and 4.2 on the stable measure"
  "S6|the whole labyrinth: areas, committees, start-to-goal play; Figures 4.7 and 4.8"
  "S7|areas that learn and committees that reach the goal"
  "S8|hand-overs checked by the next area; several committees"
  "S9|the format example's areas with entries; keep=best"
  "S11|classic's areas alone: where the chain breaks"
  "S12|the two hand-over rules"
  "S13|hand-over rounds that play to 240 s"
  "S14|the format example's areas under the area defaults of 2026-12-17"
  "S15|polish rounds on the weakest area"
  "S16|the default classic committee again; polish rounds that pick by the board"
  "S17|the format example's areas under twelve settings"
  "S18|sixteen polish rounds that pick by the board"
  "S20|areas that learn on 10 of 10 seeds; the shipped classic committee"
  "S23|two holes on any seed: bias-corrected averaging and restarts (seeds 1-30, fresh block 1001-1020)"
  "S24|classic's a2: the pocket beside its rectangle (choice seeds 1-10)"
  "S25|area starts that braking keeps clear of holes (seeds 1-30; fresh blocks 2001-2010, 5001-5005)"
  "S26|the path-speed planner on three boards and both mechanisms"
  "S27|the planner by the committee's own actions; committees with larger steps and faster hand-overs"
  "S28|the rollout planner on three boards and both mechanisms; the real board's assumptions; real-board committees"
  "S29|the flat learner (one QCON over the whole board) beside the committee (choice seeds 1-3; fresh block 8001-8003)"
  "S30|the planner's law as a teacher of the areas (teacher-rule=speed; choice seeds 1-3, fresh block 8101-8103)"
  "S31|the areas' discount with the planner's lessons, larger steps, the real board (choice seeds 1-2, fresh block 8201-8203)"
)
parts=(section_1_1 section_2_1 section_3_1 section_4_1 section_5_1 section_6_1 section_7_1 section_7_2 section_6_2 section_6_3 section_2_2 section_0_1 section_0b2_1 section_0_2 section_0b_1 section_0_3 section_0c_1 section_S1_1 section_S2_1 section_S3_1 section_S3_2 section_S3_3 section_S4_1 section_S4_2 section_S5_1 section_S3_4 section_S3_5 section_S6_1 section_S3_6 section_S4_3 section_S3_7 section_S4_4 section_S3_8 section_S7_1 section_S7_2 section_S8_1 section_S8_2 section_S9_1 section_S11_1 section_S12_1 section_S13_1 section_S14_1 section_S13_2 section_S15_1 section_S16_1 section_S17_1 section_S18_1 section_S20_1 section_S23_1 section_S24_1 section_S25_1 section_S26_1 section_S27_1 section_S27_2 section_S28_1 section_S28_2 section_S29_1 section_S29_2 section_S30_1 section_S30_2 section_S31_1 section_S31_2)
run_section() {
  local name=$1 fn found=0
  for fn in "${parts[@]}"; do
    if [ "${fn#section_"$name"_}" != "$fn" ] && [[ ${fn#section_"$name"_} =~ ^[0-9]+$ ]]; then
      found=1
      "$fn"
    fi
  done
  [ "$found" = 1 ] || { echo "reproduce-results: no section '$name' (--list names them)" >&2; exit 2; }
}
chosen=()
while [ $# -gt 0 ]; do
  case "$1" in
  --list)
    for s in "${sections[@]}"; do printf '%-4s %s\n' "${s%%|*}" "${s#*|}"; done
    exit 0
    ;;
  --section)
    [ $# -ge 2 ] || { echo "reproduce-results: --section needs a name (--list names them)" >&2; exit 2; }
    chosen+=("$2")
    shift 2
    ;;
  *)
    echo "reproduce-results: unknown argument '$1' (--list, --section NAME)" >&2
    exit 2
    ;;
  esac
done
for name in "${chosen[@]}"; do
  known=0
  for s in "${sections[@]}"; do [ "${s%%|*}" = "$name" ] && known=1; done
  [ "$known" = 1 ] || { echo "reproduce-results: no section '$name' (--list names them)" >&2; exit 2; }
done
if [ ${#chosen[@]} -eq 0 ]; then
  for fn in "${parts[@]}"; do "$fn"; done
else
  for name in "${chosen[@]}"; do run_section "$name"; done
fi
