"""DQN (examples/python/dqn.py) beside brio's default QCON learner on the same task and seeds, by QCON's measure:
the learnt trial (stable: 9 of 10 greedy evaluation starts, held for 200 trials), the wall time, and success from 50
fresh evaluation starts (those of brio eval --starts 50 --seed SEED+1000). One CSV row per learner and seed, written
atomically (docs/results.md, study S22).

  PYTHONPATH=build/default/python python3 examples/python/compare_with_qcon.py --seeds 7001-7005 \\
      [--area 1 --maze classic] --out rows.csv

Columns: learner, task, area, seed, learnt_trial (empty: not learnt within the cap), trials, wall_seconds,
fresh_successes_of_50."""

import argparse
import csv
import io
import os
import sys
import tempfile
import time

import brio

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dqn  # noqa: E402  (the example beside this file; exits 77 without PyTorch)


def seeds_of(text):
    first, _, last = text.partition("-")
    return list(range(int(first), int(last or first) + 1))


def qcon_row(seed, area, maze):
    kwargs = {} if area is None else {"area": area, "maze": maze or "classic"}
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "agent.qcon")
        start = time.perf_counter()
        result = brio.train(seed=seed, out=path, **kwargs)
        seconds = time.perf_counter() - start
        agent = brio.load_agent(path)
        env = agent.environment(evaluation=True)
        success = "timeout" if area is None else "subgoal"
        obs, _ = env.reset(seed=agent.evaluation_seed(seed + 1000))
        wins = 0
        for _ in range(50):
            while True:
                obs, _, terminated, truncated, info = env.step(agent.act(obs))
                if terminated or truncated:
                    wins += info["end"] == success
                    obs, _ = env.reset()
                    break
    return {"learner": "qcon", "learnt_trial": result["stable_learned_trial"], "trials": result["trials"],
            "wall_seconds": seconds, "fresh_successes_of_50": wins}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", required=True, help="FIRST-LAST")
    p.add_argument("--area", type=int)
    p.add_argument("--maze")
    p.add_argument("--out", required=True)
    args = p.parse_args()
    task = "two-holes" if args.area is None else f"{args.maze or 'classic'} area {args.area}"
    rows = []
    for seed in seeds_of(args.seeds):
        q = qcon_row(seed, args.area, args.maze)
        # DQN discounts as QCON's default set for the task does (two holes 0.95, areas 0.985)
        area_args = [] if args.area is None else ["--area", str(args.area), "--maze", args.maze or "classic",
                                                  "--gamma", "0.985"]
        dqn_args = dqn.parser().parse_args(["--seed", str(seed)] + area_args + ["--json"])
        d = dqn.run(dqn_args)
        for r in (q, d):
            rows.append({"learner": r["learner"], "task": task, "area": "" if args.area is None else args.area,
                         "seed": seed, "learnt_trial": "" if r["learnt_trial"] is None else r["learnt_trial"],
                         "trials": r["trials"], "wall_seconds": f"{r['wall_seconds']:.1f}",
                         "fresh_successes_of_50": r["fresh_successes_of_50"]})
            print(rows[-1], file=sys.stderr, flush=True)
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    folder = os.path.dirname(os.path.abspath(args.out))
    with tempfile.NamedTemporaryFile("w", dir=folder, delete=False, suffix=".tmp") as f:
        f.write(text.getvalue())
        f.flush()
        os.fsync(f.fileno())
    os.replace(f.name, args.out)


if __name__ == "__main__":
    main()
