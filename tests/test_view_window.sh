#!/usr/bin/env bash
# brio-view in a real window under Xvfb: it opens and renders frames, synthetic key presses (XTEST, through
# xdotool) tilt the board as the knobs do, Escape closes it cleanly with exit status 0, and the editor opens too;
# one case at a time, each on its own X server (test_view_window.sh VIEW CASE)
set -euo pipefail
view="$1"
case_name="$2"
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "test_view_window: $tool is missing (Debian: xvfb, xdotool)"; exit 1; }
done
work=$(mktemp -d)
fail() { echo "test_view_window.$case_name: FAIL: $*" >&2; exit 1; }
# Xvfb picks a free display itself and writes its number to fd 3 once it accepts clients (no guessed number that
# another server may hold, no race with its start-up on a loaded machine); -noreset: an X server resets when its
# last client leaves, and a brio-view connecting during that reset (after xdotool's probe) fails to open the display
start_xvfb() {
  Xvfb -displayfd 3 -noreset -screen 0 1024x768x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null || true; rm -rf "$work"' EXIT
  for _ in $(seq 300); do [ -s "$work/display" ] && break; kill -0 $xvfb 2>/dev/null || break; sleep 0.1; done
  [ -s "$work/display" ] || { cat "$work/xvfb.log"; fail "Xvfb did not start"; }
  export DISPLAY=":$(tr -d '[:space:]' <"$work/display")"
  for _ in $(seq 100); do xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done
}

case_play_keys() {
  # play: hold Right for a while, then Up, then close with Escape
  "$view" --play --maze two-holes --size 800x500 --quit-after 40 --report "$work/play.json" &
  pid=$!
  for _ in $(seq 300); do xdotool search --name "brio-view" >/dev/null 2>&1 && break; sleep 0.1; done
  xdotool search --name "brio-view" >/dev/null 2>&1 || fail "no brio-view window appeared"
  sleep 1
  xdotool mousemove 400 250
  xdotool keydown Right; sleep 1.0; xdotool keyup Right
  xdotool keydown Up; sleep 1.0; xdotool keyup Up
  sleep 0.3
  start=$(date +%s)
  xdotool key Escape
  wait $pid || fail "brio-view exited with status $?"
  [ $(( $(date +%s) - start )) -lt 10 ] || fail "Escape did not close the window promptly"
  python3 - "$work/play.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["mode"] == "play", r
assert r["frames"] >= 5, f"only {r['frames']} frames rendered"
# Right turns the pitch knob up at 2 deg/s, Up turns the roll knob down: both moved, within the +-3 deg limits
assert 0.1 <= r["pitch_command_deg"] <= 3.0, f"pitch command {r['pitch_command_deg']}"
assert -3.0 <= r["roll_command_deg"] <= -0.1, f"roll command {r['roll_command_deg']}"
assert abs(r["pitch_deg"] - r["pitch_command_deg"]) < 0.5, "the board did not follow the pitch command"
print(f"play: {r['frames']} frames, pitch {r['pitch_deg']:.2f} deg (command {r['pitch_command_deg']:.2f}), "
      f"roll {r['roll_deg']:.2f} deg (command {r['roll_command_deg']:.2f})")
PY
}

case_editor_adds_hole() {
  # the editor opens on a copy of a maze, a click with the hole tool adds a hole, Ctrl+S saves a valid maze
  cp "$(dirname "$0")/../libbrio/data/mazes/two-holes.maze" "$work/edit.maze"
  "$view" --edit --maze "$work/edit.maze" --size 800x500 --quit-after 40 --report "$work/edit.json" &
  pid=$!
  for _ in $(seq 300); do xdotool search --name "brio-view" >/dev/null 2>&1 && break; sleep 0.1; done
  sleep 1
  # a click at the centre would put the hole on the start: refused; a tenth of the width to the left is free floor
  xdotool mousemove 400 250
  xdotool key 2
  xdotool click 1
  sleep 0.3
  xdotool mousemove 320 250
  xdotool click 1
  sleep 0.5
  xdotool key ctrl+s
  sleep 0.5
  xdotool key Escape
  wait $pid || fail "the editor exited with status $?"
  python3 - "$work/edit.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["mode"] == "edit", r
assert r["holes"] == 3, f"expected the clicked hole beside the two: {r}"
assert any(e.startswith("saved ") for e in r["events"]), r["events"]
assert any("start" in e and e.startswith("refused") for e in r["events"]), r["events"]
print(f"edit: {r['frames']} frames, {r['holes']} holes, events {r['events']}")
PY
  grep -c '^hole ' "$work/edit.maze" | grep -qx 3 || fail "the saved maze does not hold 3 holes"
}

declare -F "case_$case_name" >/dev/null || { echo "test_view_window: no such case $case_name" >&2; exit 2; }
trap 'rm -rf "$work"' EXIT
start_xvfb
"case_$case_name"
echo "test_view_window.$case_name: passed"
