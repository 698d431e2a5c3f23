#!/usr/bin/env bash
# the main job on a fresh Debian 12 machine (README): install what is missing, build, let the shipped committee of
# 27 QCONs play classic (the 40-hole board) from start to goal in 100 episodes, and render one episode to
# classic.gif (docs/images/classic-committee.gif, byte for byte)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake --preset default
cmake --build --preset default -j2
./build/default/apps/brio play --agent apps/agents/classic.committee --episodes 100
./build/default/apps/brio-view/brio-view --offscreen --agent apps/agents/classic.committee --seed 3 \
  --video classic.gif --size 480x270 --fps 5 --seconds 66
