#!/usr/bin/env bash
# where results are written, one case at a time (test_cli_outputs.sh BRIO BRIO_VIEW CASE; ctest lists each case):
# user text never becomes a gnuplot or shell command, an output never replaces an input, a folder, a FIFO or a
# device, a journal or checkpoint is written by one run at a time, and outputs are checked before any work.
set -uo pipefail
brio="$1"
view="$2"
case_name="$3"
test_name="test_cli_outputs.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"
areas="$(dirname "$0")/data/two-areas.maze"
cd "$work" || exit 1

# a FIFO stays a FIFO: the command that was refused did not rename a file over it
still_fifo() { [ -p "$1" ] || fail "$2 replaced the FIFO $1"; }

# waits up to 60 s for a lock file that names its holder
wait_for_lock() {
  for _ in $(seq 600); do
    [ -s "$1" ] && return 0
    sleep 0.1
  done
  fail "no lock file $1 within 60 s"
  return 1
}

case_gnuplot_text() {
  expect 0 "" -- "$brio" train --trials 20 --steps 50 --seed 1 --curve curve.csv
  # a newline would end gnuplot's quoted string and start a command of the user's
  expect 2 "--title: holds a control character (code 10) at position 2" -- \
    "$brio" plot --curves curve.csv --png p.png --title $'x\nsystem "touch pwned"\nset title \'y'
  expect 2 "--png: holds a control character" -- "$brio" plot --curves curve.csv --png $'p\nsystem "touch pwned".png'
  expect 2 "--values: holds a control character" -- \
    "$brio" sweep --param alpha --values $'0.1,x\nsystem "touch pwned"' --runs 1 --trials 1 --plot s.png
  expect 2 "--png: holds a control character" -- "$brio" maze regions easy --png $'r\nsystem "touch pwned".png'
  # a merge refuses the plot's text before it writes any of its outputs
  expect 0 "" -- "$brio" sweep --param alpha --values 0.01 --runs 1 --trials 5 --steps 50 --shard 1/1 --csv part.csv
  expect 2 "--plot: holds a control character" -- "$brio" sweep merge part.csv --csv merged.csv \
    --plot $'m\nsystem "touch pwned".png'
  [ ! -e merged.csv ] || fail "a merge refused for its plot wrote its CSV"
  # backquotes and macros are substituted in gnuplot's double-quoted strings, never in its single-quoted ones
  if command -v gnuplot >/dev/null; then
    expect 0 "" -- "$brio" plot --curves curve.csv --png p.png --title 'a `touch pwned` @b'
    [ -s p.png ] || fail "plot with backquotes in its title wrote no picture"
  fi
  [ ! -e pwned ] || fail "user text reached gnuplot as a command"
}

case_not_regular_outputs() {
  mkfifo node
  expect 2 "--out node: exists and is not a regular file" -- "$brio" maze regions classic --out node
  still_fifo node "maze regions --out"
  expect 2 "--trace node: exists and is not a regular file" -- "$brio" sim --maze classic --tilt 1,0 --seconds 0.1 --trace node
  still_fifo node "sim --trace"
  expect 2 "--trace node: exists and is not a regular file" -- \
    "$brio" play --follow-path --maze easy --episodes 1 --max-actions 10 --trace node
  still_fifo node "play --trace"
  expect 2 "--csv node: exists and is not a regular file" -- "$brio" sweep --param alpha --values 0.1 --runs 1 \
    --trials 1 --csv node
  still_fifo node "sweep --csv"
  expect 2 "--log node: exists and is not a regular file" -- "$brio" train --trials 1 --steps 5 --log node
  still_fifo node "train --log"
  # a run folder where a file is asked, and a file where a run folder is asked
  mkdir somedir
  expect 2 "--out somedir: is a folder, expected a file name" -- timeout 20 "$brio" train --trials 60 --out somedir
  expect 2 "--out somedir: is a folder" -- timeout 20 "$brio" train --maze "$areas" --all-areas --out somedir
  expect 2 "--run-dir node: exists and is not a folder" -- "$brio" train --trials 1 --steps 5 --run-dir node
  still_fifo node "train --run-dir"
}

case_readonly_outputs() {
  if [ "$(id -u)" -ne 0 ] || ! command -v setpriv >/dev/null; then
    echo "$test_name: skipped: needs root and setpriv to run as nobody"
    exit 77
  fi
  mkdir ro && chmod 555 ro && chmod 755 "$work"
  local as_nobody=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
  if ! "${as_nobody[@]}" "$brio" --version >/dev/null 2>&1; then
    echo "$test_name: skipped: nobody cannot run $brio"
    exit 77
  fi
  # root ignores mode bits; nobody does not, and is refused before the first trial
  expect 2 "--out ro/a.qcon: the folder ro is not writable" -- timeout 20 "${as_nobody[@]}" "$brio" train \
    --trials 60 --out ro/a.qcon
  expect 2 "--out ro/c.committee: the folder ro is not writable" -- timeout 20 "${as_nobody[@]}" "$brio" train \
    --maze "$areas" --all-areas --out ro/c.committee
  expect 2 "--csv ro/s.csv: the folder ro is not writable" -- timeout 20 "${as_nobody[@]}" "$brio" sweep \
    --param alpha --values 0.1 --runs 1 --csv ro/s.csv
  expect 2 "--run-dir ro/run: the folder ro is not writable" -- timeout 20 "${as_nobody[@]}" "$brio" train \
    --trials 60 --run-dir ro/run
  [ -z "$(ls -A ro)" ] || fail "a refused command wrote into the read-only folder"
}

case_inputs_kept() {
  cp "$areas" mine.maze
  cp mine.maze mine.orig
  expect 0 "" -- "$brio" train --maze mine.maze --all-areas --trials 2 --steps 20 --handover-rounds 0 --jobs 1 \
    --out c.committee
  # the maze recorded in the committee is an input of play, as --maze would be
  expect 2 "--trace mine.maze is the same file as the maze recorded in --agent" -- \
    "$brio" play --agent c.committee --episodes 1 --trace mine.maze
  expect 0 "" -- "$brio" train --maze mine.maze --area 0 --trials 1 --steps 5 --out a.qcon
  expect 2 "is the same file as --maze" -- "$brio" eval --agent a.qcon --starts 1 --log mine.maze
  cmp -s mine.maze mine.orig || fail "a refused command changed the recorded maze"
  # the run folder is replaced whole: an output named as the folder or inside it would be lost
  expect 2 "--run-dir R: --out R names the same place" -- "$brio" train --trials 2 --steps 5 --out R --run-dir R
  expect 2 "--run-dir R: --out R/agent.qcon lies inside it" -- "$brio" train --trials 2 --steps 5 \
    --out R/agent.qcon --run-dir R
  [ ! -e R ] || fail "a refused train made its run folder"
}

case_checkpoint_kept() {
  expect 0 "" -- "$brio" train --trials 4 --steps 20 --seed 2 --checkpoint c.ckpt --checkpoint-every 2
  cp c.ckpt c.orig
  expect 2 "--checkpoint c.ckpt: holds the checkpoint of another run (at trial 4)" -- \
    "$brio" train --trials 4 --steps 20 --seed 3 --checkpoint c.ckpt
  expect 2 "holds this run's checkpoint at trial 4; --resume c.ckpt continues it" -- \
    "$brio" train --trials 4 --steps 20 --seed 2 --checkpoint c.ckpt
  echo "my notes" >notes.txt
  expect 2 "--checkpoint notes.txt: exists and is not a readable checkpoint" -- \
    "$brio" train --trials 4 --steps 20 --checkpoint notes.txt
  [ "$(cat notes.txt)" = "my notes" ] || fail "a refused --checkpoint replaced a file"
  cmp -s c.ckpt c.orig || fail "a refused --checkpoint replaced another run's checkpoint"
  expect 2 "--overwrite-checkpoint: needs --checkpoint F" -- "$brio" train --trials 4 --overwrite-checkpoint
  expect 0 "" -- "$brio" train --trials 4 --steps 20 --seed 3 --checkpoint c.ckpt --checkpoint-every 2 \
    --overwrite-checkpoint
  expect 0 "" -- "$brio" train --trials 6 --steps 20 --seed 3 --resume c.ckpt
}

case_locks() {
  # a sweep holds its journal's lock while it runs; a second one on the same journal is refused before it reads it
  "$brio" sweep --param alpha --values 0.1,0.15 --runs 2 --trials 400 --journal j.csv --csv s1.csv --jobs 1 \
    >/dev/null 2>&1 &
  local first=$!
  wait_for_lock j.csv.lock
  expect 2 "--journal j.csv: in use by another brio run (process $first on" -- \
    "$brio" sweep --param alpha --values 0.1,0.15 --runs 2 --trials 400 --journal j.csv --csv s2.csv
  kill "$first" 2>/dev/null
  wait "$first" 2>/dev/null
  [ ! -e s2.csv ] || fail "the refused sweep wrote its CSV"
  # a training run holds its checkpoint's lock
  "$brio" train --trials 2000 --steps 600 --checkpoint t.ckpt --checkpoint-every 1000 >/dev/null 2>&1 &
  first=$!
  wait_for_lock t.ckpt.lock
  expect 2 "--resume t.ckpt: in use by another brio run (process $first on" -- \
    "$brio" train --trials 2000 --steps 600 --resume t.ckpt
  kill "$first" 2>/dev/null
  wait "$first" 2>/dev/null
  # a lock left by a killed run is taken over
  expect 0 "" -- "$brio" train --trials 2 --steps 5 --checkpoint t2.ckpt
  [ ! -e t2.ckpt.lock ] || fail "a finished run left its lock file"
}

# brio-view's cases, where it is built
need_view() {
  if [ ! -x "$view" ]; then
    echo "$test_name: skipped: brio-view is not built"
    exit 77
  fi
}

case_frames_folder() {
  need_view
  expect 0 "" -- "$brio" train --trials 1 --steps 20 --out a.qcon
  expect 0 "" -- "$view" --offscreen --agent a.qcon --frames F --fps 5 --seconds 2 --size 160x90
  local first
  first=$(sed -n 's/^rendered \([0-9]*\) frames.*/\1/p' "$work/out")
  [ "${first:-0}" -gt 5 ] && [ "$(ls F | wc -l)" -eq "$first" ] || fail "--frames holds $(ls F | wc -l) of $first frames"
  # frames of an earlier run are replaced whole, never mixed with the new ones
  expect 0 "" -- "$view" --offscreen --agent a.qcon --frames F --fps 5 --seconds 0.4 --size 160x90
  [ "$(ls F | wc -l)" -eq 3 ] || fail "--frames left $(ls F | wc -l) frames where 3 were rendered"
  cp F/frame_00000.png kept.png
  expect 2 "--frames F: --png F/frame_00001.png lies inside it" -- "$view" --offscreen --agent a.qcon --frames F \
    --png F/frame_00001.png --size 160x90
  touch F/notes.txt
  expect 2 "--frames F: exists and holds 'notes.txt'" -- "$view" --offscreen --agent a.qcon --frames F --size 160x90
  [ -e F/notes.txt ] && cmp -s F/frame_00000.png kept.png || fail "a refused --frames changed the folder"
}

case_video_no_shell() {
  need_view
  if ! command -v ffmpeg >/dev/null; then
    echo "$test_name: skipped: no ffmpeg"
    exit 77
  fi
  expect 0 "" -- "$brio" train --trials 1 --steps 20 --out a.qcon
  # ffmpeg is started without a shell, and the name is never read as an ffmpeg option
  local name="-y \$(touch pwned) 'x'.gif"
  expect 0 "" -- "$view" --offscreen --agent a.qcon --video "./$name" --fps 5 --seconds 0.6 --size 160x90
  [ -s "$name" ] || fail "--video with quotes and \$( ) in its name wrote no file"
  [ ! -e pwned ] || fail "the --video name reached a shell"
}

run_case
