#!/usr/bin/env bash
# brio-view's command line, one case at a time (test_view_cli.sh VIEW BRIO CASE): bad options and files exit 2 with a
# message that names them and write nothing; offscreen it writes a PNG of a still board, PNG frames of a brio sim
# trace, and a video of a trained agent. (the cases' bodies are not indented: some hold Python programs)
set -euo pipefail
view="$1"
brio="$2"
case_name="$3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "test_view_cli.$case_name: FAIL: $*"; exit 1; }

# expect_error PHRASE ARGS...: exit status 2, PHRASE on stderr
expect_error() {
  local phrase="$1"; shift
  local status=0
  "$view" "$@" >"$work/out" 2>"$work/err" || status=$?
  [ "$status" -eq 2 ] || fail "brio-view $* exited $status, expected 2"
  grep -qF -- "$phrase" "$work/err" || fail "brio-view $*: expected '$phrase' in: $(cat "$work/err")"
}

case_bad_options() {
expect_error "--png, --frames and --video need --offscreen" --png "$work/x.png"
expect_error "--offscreen needs --png FILE" --offscreen
expect_error "outside the board's joint limits" --offscreen --png "$work/x.png" --tilt 5,0
expect_error "--tilt: expected 2 comma-separated numbers" --offscreen --png "$work/x.png" --tilt 1
expect_error "--size: expected WIDTHxHEIGHT" --offscreen --png "$work/x.png" --size 10x10
expect_error "--camera: elevation" --offscreen --png "$work/x.png" --camera 0,120,0.3
expect_error "choose one of" --play --edit
expect_error "does not exist" --offscreen --png "$work/no/such/dir/x.png"
expect_error "no-such-maze" --offscreen --png "$work/x.png" --maze no-such-maze
expect_error "expected a .mp4 or .gif" --offscreen --video "$work/x.avi" --trace "$work/none.csv"
expect_error "--frames and --video need an --agent or a --trace" --offscreen --frames "$work/frames"
touch "$work/a-file"
expect_error "exists and is not a folder" --offscreen --frames "$work/a-file" --trace "$work/none.csv"
printf 'time_s,x_m,y_m\n0,0.1,0.1\n' >"$work/short.csv"
expect_error "the header must be" --offscreen --png "$work/x.png" --trace "$work/short.csv"
# a trace no simulation of this board could write: a 90 degree roll
printf 'time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event\n0,0.1,0.1,0.00635,0,0,0,90,0,none\n' >"$work/roll90.csv"
expect_error "roll90.csv:2:8: error: column 'roll_deg': 90 is outside the roll joint's limits" --offscreen \
  --png "$work/x.png" --trace "$work/roll90.csv"
# a trace that starts late, or whose ball jumps 0.23 m in 10 ms (23 m/s, the limit is 5 m/s)
header='time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event'
printf '%s\n0.5,0.1,0.1,0.00635,0,0,0,0,0,none\n' "$header" >"$work/late.csv"
expect_error "late.csv:2:1: error: column 'time_s': a trace starts at 0 s (brio sim's first row), got 0.5" \
  --offscreen --png "$work/x.png" --trace "$work/late.csv"
printf '%s\n0,0.02,0.1,0.00635,0,0,0,0,0,none\n0.01,0.25,0.1,0.00635,0,0,0,0,0,none\n' "$header" >"$work/jump.csv"
expect_error "jump.csv:3:2: error: the ball moves 0.23 m in 0.01 s since the previous row, faster than the" \
  --offscreen --png "$work/x.png" --trace "$work/jump.csv"
printf 'qcon-agent 1\nkind qcon\nagent\nstate-size 6\n' >"$work/broken.qcon"
expect_error "broken.qcon" --offscreen --png "$work/x.png" --agent "$work/broken.qcon"
[ ! -e "$work/x.png" ] || fail "a failed run left x.png behind"
[ ! -e "$work/frames" ] || fail "a failed run left the frames folder behind"
}

# numbers are finite and decimal, and a still ball lies on the field
case_bad_numbers() {
expect_error "--fps: expected a finite decimal number, got 'nan'" --offscreen --trace "$work/t.csv" \
  --frames "$work/f" --fps nan
expect_error "--seconds: expected a finite decimal number, got 'nan'" --offscreen --trace "$work/t.csv" \
  --frames "$work/f" --seconds nan
expect_error "expected a whole decimal number, got '0x40'" --offscreen --png "$work/x.png" --max-actions 0x40
expect_error "--ball: (1" --offscreen --png "$work/x.png" --ball 1e308,0.1
expect_error "puts the ball off the playing field" --offscreen --png "$work/x.png" --ball 0.001,0.1
[ ! -e "$work/x.png" ] || fail "a refused still frame wrote x.png"
}

case_still_frames() {
# a still frame of each built-in board
for maze in classic medium easy two-holes; do
  "$view" --offscreen --maze "$maze" --png "$work/$maze.png" --size 320x200 --no-hud >/dev/null
  python3 - "$work/$maze.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (320, 200), (w, h)
PY
done
}

case_trace_frames() {
# a trace of brio sim, replayed into PNG frames: one per 1/10 s of its 0.5 s, plus the held last second
"$brio" sim --maze classic --tilt 0,2 --seconds 0.5 --trace "$work/trace.csv" >/dev/null
"$view" --offscreen --trace "$work/trace.csv" --frames "$work/frames" --fps 10 --size 320x200 >/dev/null
frames=$(ls "$work/frames" | grep -c '^frame_[0-9]*\.png$')
[ "$frames" -ge 15 ] && [ "$frames" -le 16 ] || fail "expected 15 or 16 trace frames, got $frames"
}

case_agent_png_and_gif() {
# a trained two holes agent: one PNG at 1 s, and a GIF of its episode when ffmpeg is present
"$brio" train --maze two-holes --seed 1 --trials 60 --out "$work/agent.qcon" >/dev/null
"$view" --offscreen --agent "$work/agent.qcon" --png "$work/agent.png" --at 1 --size 320x200 >/dev/null
[ -s "$work/agent.png" ] || fail "no agent PNG"
if command -v ffmpeg >/dev/null; then
  "$view" --offscreen --agent "$work/agent.qcon" --video "$work/agent.gif" --seconds 2 --fps 10 --size 160x100 >/dev/null
  [ -s "$work/agent.gif" ] || fail "no GIF"
  [ ! -e "$work/agent.gif.part.gif" ] || fail "the partial video was left behind"
fi
}

case_recorded_task_and_inputs() {
# an agent remembers its task: trained with two non-default settings (servo 20 deg/s, a 40 ms action period),
# brio-view replays it under exactly those, the same greedy episode bit for bit as the trainer's evaluation (whose
# first play brio eval repeats with the agent's seed; every action logged with 17 digits)
"$brio" train --maze two-holes --seed 3 --trials 40 --set servo=20 --set period=0.04 --out "$work/tuned.qcon" \
  --json >"$work/train.json"
"$brio" eval --agent "$work/tuned.qcon" --starts 2 --log "$work/eval.csv" --json >"$work/eval.json"
"$view" --offscreen --agent "$work/tuned.qcon" --png "$work/tuned.png" --at 40 --fps 5 --size 160x100 \
  --log "$work/view.csv" >/dev/null
python3 - "$work/train.json" "$work/eval.json" "$work/eval.csv" "$work/view.csv" <<'PY'
import json, sys
train, ev = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
eval_rows, view_rows = open(sys.argv[3]).read().splitlines(), open(sys.argv[4]).read().splitlines()
first = [r for r in eval_rows[1:] if r.split(",")[0] == "1"]
assert eval_rows[0] == view_rows[0], "the two logs have different columns"
assert view_rows[1:] == first, "brio-view's episode differs from brio eval's first play"
play = train["last_evaluation"][0]
assert ev["plays"][0]["steps"] == play["steps"] == len(first), (play, ev["plays"][0], len(first))
assert ev["plays"][0]["end"] == play["end"], (play, ev["plays"][0])
PY
[ $? -eq 0 ] || fail "brio-view did not replay the trained agent's evaluation"
# without its record the default 50 ms period would play a different episode: the test above can fail
"$view" --offscreen --agent "$work/tuned.qcon" --set period=0.05 --png "$work/tuned.png" --at 40 --fps 5 \
  --size 160x100 --log "$work/other.csv" >/dev/null
cmp -s "$work/other.csv" "$work/view.csv" && fail "an overridden period replayed the same episode"
expect_error "--seed, --period, --max-actions, --set and --log go with --agent" --offscreen --png "$work/y.png" \
  --set period=0.04
"$brio" sim --maze classic --tilt 0,2 --seconds 0.5 --trace "$work/trace.csv" >/dev/null
# an output that is an input is refused, and the input is left as it was
cp "$work/tuned.qcon" "$work/keep.qcon"
expect_error "--png $work/tuned.qcon is the same file as --agent" --offscreen --agent "$work/tuned.qcon" \
  --png "$work/tuned.qcon"
cmp -s "$work/tuned.qcon" "$work/keep.qcon" || fail "a refused render changed the agent file"
expect_error "is the same file as --trace" --offscreen --trace "$work/trace.csv" --png "$work/trace.csv"
cp "$(dirname "$0")/../libbrio/data/mazes/easy.maze" "$work/m.maze"
expect_error "is the same file as --maze" --offscreen --maze "$work/m.maze" --png "$work/m.maze"
mkfifo "$work/f.csv"
expect_error "not a regular file" --offscreen --png "$work/z.png" --trace "$work/f.csv"
}

case_committee_png() {
# a committee (every area of a small maze) plays the whole board: a PNG with the area in charge; its play log refused
"$brio" maze regions "$(dirname "$0")/data/two-areas.maze" --max-holes 1 --out "$work/cut.maze" >/dev/null
"$brio" train --maze "$work/cut.maze" --all-areas --trials 2 --steps 30 --jobs 1 --handover-rounds 0 --out "$work/committee.qcon" >/dev/null
"$view" --offscreen --agent "$work/committee.qcon" --png "$work/committee.png" --at 0.5 --size 320x200 >/dev/null
[ -s "$work/committee.png" ] || fail "no committee PNG"
expect_error "brio play --trace logs a committee" --offscreen --agent "$work/committee.qcon" --png "$work/c2.png" \
  --log "$work/c.csv"
expect_error "a committee plays the whole board" --offscreen --agent "$work/committee.qcon" --png "$work/c3.png" --area 0
}

if ! declare -F "case_$case_name" >/dev/null; then
  echo "test_view_cli: no case '$case_name'" >&2
  exit 2
fi
"case_$case_name"
echo "test_view_cli.$case_name: passed"
