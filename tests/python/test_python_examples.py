"""The Python examples run as their documents say: the DQN example (examples/python/dqn.py) on the two holes task
for a few trials reports QCON's measure's fields; skipped, with the reason, where PyTorch is missing."""

import json
import os
import subprocess
import sys

from cases import Skip, run

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_dqn_example_runs():
    script = os.path.join(ROOT, "examples", "python", "dqn.py")
    done = subprocess.run([sys.executable, script, "--seed", "2", "--trials", "30", "--envs", "4", "--json"],
                          capture_output=True, text=True)
    if done.returncode == 77:
        raise Skip(done.stderr.strip())
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["learner"] == "dqn" and result["task"] == "brio/TwoHoles-v0"
    assert result["trials"] >= 30 and result["updates"] > 0
    assert 0 <= result["fresh_successes_of_50"] <= 50
    # 30 trials are far too few for the stable measure's 200-trial window
    assert result["learnt_trial"] is None


run(globals())
