#!/usr/bin/env bash
# every shipped committee (apps/agents/agents.json) still plays its board to its stated success: 20 episodes with
# fresh start noise (a seed none of its stated plays used), with its play_options, at least as many goals as a
# binomial at the stated rate gives with probability 0.999
set -euo pipefail
brio="$1"
agents="$(dirname "$0")/../apps/agents"
python3 - "$brio" "$agents" <<'PY'
import json, math, subprocess, sys
brio, folder = sys.argv[1:3]
index = json.load(open(f"{folder}/agents.json"))
failures = 0
for a in index["agents"]:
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
        print(f"test_shipped_agents: FAIL: {a['file']}: brio play exited {out.returncode}: {out.stderr[:400]}")
        failures += 1
        continue
    d = json.loads(out.stdout)
    ok = d["maze"] == a["maze"] and d["goals"] >= need
    print(f"{a['file']} on {d['maze']}: {d['goals']} of {n} episodes to the goal (stated {rate:.2f}, at least {need} "
          f"asked), mean time {d['mean_goal_time_s']} s")
    if not ok:
        print(f"test_shipped_agents: FAIL: {a['file']} no longer plays to its stated success; retrain it with: "
              f"{a['command']}")
        failures += 1
sys.exit(1 if failures else 0)
PY
echo "test_shipped_agents: all checks passed"
