#!/usr/bin/env bash
# renders the README's pictures into docs/images: each built-in board, and an episode of a trained two holes agent
# as an animated GIF; run from the repository root after building the default preset (about a minute)
set -euo pipefail
brio=./build/default/apps/brio
view=./build/default/apps/brio-view/brio-view
out=docs/images
mkdir -p "$out"
for maze in classic medium easy two-holes; do
  "$view" --offscreen --maze "$maze" --png "$out/$maze.png" --size 640x400 --no-hud --tilt -1,1.5
done
agent=$(mktemp --suffix .qcon)
trap 'rm -f "$agent"' EXIT
"$brio" train --maze two-holes --seed 1 --out "$agent"
"$view" --offscreen --agent "$agent" --video "$out/two-holes-agent.gif" --size 560x315 --fps 12 --seconds 12
