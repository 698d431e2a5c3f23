"""The Python module's speed table (docs/benchmarks.md, docs/python.md): steps per second of one environment
through Python and of the vector environment at N = 1, 16, 64, 256 (on every core), beside the C++ API's own rate
on the same work (bench_gym_env, one core), and the per-call overhead of a single environment (Python's time per
step less C++'s on the one-step workload). Medians of five runs each.
Usage: PYTHONPATH=build/default/python python3 bench/bench_python_env.py build/default/bench/bench_gym_env"""

import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import brio

WORKLOADS = {
    "board": ("brio/Board-v0", {}),
    "two-holes": ("brio/TwoHoles-v0", {}),
    "one-step": ("brio/Board-v0", {"actions": "discrete", "observation": "thesis", "control_rate": 1000,
                                   "step": 0.001, "max_step": 0}),
}


def actions_for(discrete, steps):
    """The cycle bench_gym_env plays: k % 4, or ((k % 7 - 3) / 3, (k % 5 - 2) / 2)."""
    k = np.arange(steps)
    if discrete:
        return [int(a) for a in k % 4]
    return list(np.stack([(k % 7 - 3) / 3.0, (k % 5 - 2) / 2.0], axis=1))


def single_rate(env_id, kwargs, steps):
    env = brio.make(env_id, **kwargs)
    actions = actions_for(env._core.discrete, steps)
    rates = []
    for _ in range(5):
        env.reset(seed=1)
        start = time.perf_counter()
        for a in actions:
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()
        rates.append(steps / (time.perf_counter() - start))
    return statistics.median(rates)


def vector_rate(env_id, kwargs, n, steps):
    vec = brio.make_vec(env_id, n, **kwargs)
    discrete = vec._core.env(0).discrete
    calls = max(1, steps // n)
    # every environment plays the single environment's cycle: call c gives each of them action c
    rows = actions_for(discrete, calls)
    batches = [np.array([rows[c]] * n) for c in range(calls)]
    rates = []
    for _ in range(5):
        vec.reset(seed=1)
        start = time.perf_counter()
        for a in batches:
            vec.step(a)
        rates.append(calls * n / (time.perf_counter() - start))
    return statistics.median(rates)


def cpp_rate(binary, workload, steps):
    out = subprocess.run([binary, workload, str(steps)], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["steps_per_s"]


def main():
    binary = sys.argv[1]
    cores = os.cpu_count()
    steps = {"board": 20000, "two-holes": 20000, "one-step": 200000}
    table = []
    for name, (env_id, kwargs) in WORKLOADS.items():
        cpp = cpp_rate(binary, name, steps[name])
        py = single_rate(env_id, kwargs, steps[name])
        row = {"workload": name, "cpp_steps_per_s": cpp, "python_single_steps_per_s": py,
               "overhead_us": (1.0 / py - 1.0 / cpp) * 1e6}
        if name != "one-step":
            for n in (1, 16, 64, 256):
                row[f"vector_{n}_steps_per_s"] = vector_rate(env_id, kwargs, n, steps[name] * 2)
            row["vector_64_per_core_vs_cpp"] = row["vector_64_steps_per_s"] / min(cores, 64) / cpp
        table.append(row)
        print(json.dumps(row), flush=True)
    print(json.dumps({"cores": cores, "rows": table}, indent=1))


if __name__ == "__main__":
    main()
