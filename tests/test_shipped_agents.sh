#!/usr/bin/env bash
# a shipped committee (apps/agents/agents.json) still plays its board to its stated success: 20 episodes with fresh
# start noise (a seed none of its stated plays used), with its play_options, at least as many goals as a binomial at
# the stated rate gives with probability 0.999; one agent per case, named by its file's stem
# (test_shipped_agents.sh BRIO STEM)
set -euo pipefail
brio="$1"
stem="$2"
agents="$(dirname "$0")/../apps/agents"
python3 - "$brio" "$agents" "$stem" <<'PY'
import json, math, subprocess, sys
brio, folder, stem = sys.argv[1:4]
index = json.load(open(f"{folder}/agents.json"))
named = [a for a in index["agents"] if a["file"] == f"{stem}.committee"]
if len(named) != 1:
    print(f"test_shipped_agents.{stem}: agents.json lists {len(named)} agents in {stem}.committee", file=sys.stderr)
    sys.exit(2)
a = named[0]
plays = a["plays"]
rate = sum(p["goals"] for p in plays) / sum(p["episodes"] for p in plays)
n = 20
# the least k with P(X < k) <= 0.001 for X ~ Binomial(n, rate)
below, need = 0.0, 0
for k in range(n + 1):
    below += math.comb(n, k) * rate**k * (1 - rate) ** (n - k)
    if below > 0.001:
        need = k
        break
# the options its stated plays were made with (such as a longer cut-off), the same for this play
options = a.get("play_options", [])
out = subprocess.run([brio, "play", "--agent", f"{folder}/{a['file']}", "--episodes", str(n), "--seed", "12345",
                      "--json", *options], capture_output=True, text=True)
if out.returncode != 0:
    print(f"test_shipped_agents.{stem}: FAIL: brio play exited {out.returncode}: {out.stderr[:400]}", file=sys.stderr)
    sys.exit(1)
d = json.loads(out.stdout)
print(f"{a['file']} on {d['maze']}: {d['goals']} of {n} episodes to the goal (stated {rate:.2f}, at least {need} "
      f"asked), mean time {d['mean_goal_time_s']} s")
if d["maze"] != a["maze"] or d["goals"] < need:
    print(f"test_shipped_agents.{stem}: FAIL: {d['goals']} of {n} on {d['maze']} (agents.json: {a['maze']}, at "
          f"least {need}); retrain it with: {a['command']}", file=sys.stderr)
    sys.exit(1)
PY
echo "test_shipped_agents.$stem: passed"
