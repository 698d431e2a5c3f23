"""A standard learner beside QCON: DQN (Mnih et al. 2015: an MLP valuing the four actions, experience replay, a
target net, epsilon-greedy exploration, the Huber loss) in PyTorch, on brio's two holes task or one area, through
the vector environment, judged by QCON's own measure (docs/learning.md): greedy evaluations every 10 trials from 10
evaluation starts; learnt at the first evaluation that passes 9 of 10 after which every evaluation of the next 200
trials passes too; then success from 50 fresh evaluation starts, as brio eval --starts 50 counts it.

  PYTHONPATH=build/default/python python3 examples/python/dqn.py --seed 1 [--area 1 --maze classic] [--json]

A trial is one episode of one of the vector environment's N environments (600 actions at most, or until a hole,
the subgoal or leaving the area). Every draw is seeded: the environments' episodes, the exploration and the net's
initial weights and batches come from --seed. Needs PyTorch (Debian: python3-torch); exits 77 without it."""

import argparse
import json
import sys
import time

import numpy as np

try:
    import torch
    from torch import nn
except ImportError:
    print("dqn: PyTorch is not installed (Debian: apt-get install python3-torch); skipped", file=sys.stderr)
    sys.exit(77)

import brio


def build_net(inputs, hidden):
    return nn.Sequential(nn.Linear(inputs, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                         nn.Linear(hidden, 4)).double()


class Replay:
    """The last capacity transitions, sampled uniformly."""

    def __init__(self, capacity, size, rng):
        self.s = np.zeros((capacity, size))
        self.a = np.zeros(capacity, dtype=np.int64)
        self.r = np.zeros(capacity)
        self.s2 = np.zeros((capacity, size))
        self.done = np.zeros(capacity)
        self.capacity, self.count, self.next, self.rng = capacity, 0, 0, rng

    def add(self, s, a, r, s2, done):
        for k in range(len(a)):
            i = self.next
            self.s[i], self.a[i], self.r[i], self.s2[i], self.done[i] = s[k], a[k], r[k], s2[k], done[k]
            self.next = (i + 1) % self.capacity
            self.count = min(self.count + 1, self.capacity)

    def sample(self, batch):
        i = self.rng.integers(self.count, size=batch)
        return (torch.from_numpy(self.s[i]), torch.from_numpy(self.a[i]), torch.from_numpy(self.r[i]),
                torch.from_numpy(self.s2[i]), torch.from_numpy(self.done[i]))


def greedy_successes(net, env, seed, starts, success_end):
    """Greedy plays from the first starts of the evaluation starts seeded seed: how many succeed."""
    obs, _ = env.reset(seed=seed)
    wins = 0
    with torch.no_grad():
        for _ in range(starts):
            while True:
                action = int(torch.argmax(net(torch.from_numpy(obs))))
                obs, _, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    wins += info["end"] == success_end
                    obs, _ = env.reset()
                    break
    return wins


def run(args):
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)
    kwargs = {"maze": args.maze} if args.maze else {}
    env_id = "brio/TwoHoles-v0" if args.area is None else "brio/Area-v0"
    if args.area is not None:
        kwargs["area"] = args.area
    vec = brio.make_vec(env_id, args.envs, **kwargs)
    evaluation = brio.make(env_id, evaluation=True, **kwargs)
    # two holes succeeds by lasting its 600 actions; an area by reaching its subgoal
    success_end = "timeout" if args.area is None else "subgoal"
    size = vec.single_observation_space.shape[0]
    net, target = build_net(size, args.hidden), build_net(size, args.hidden)
    target.load_state_dict(net.state_dict())
    optimiser = torch.optim.Adam(net.parameters(), lr=args.lr)
    replay = Replay(args.replay, size, rng)
    obs, _ = vec.reset(seed=args.seed)
    trials = updates = steps = 0
    next_evaluation = args.evaluate_every
    learnt, candidate, evaluations = None, None, []
    start = time.perf_counter()
    # the evaluations' starts: the same 10 for every evaluation, as QCON's trainer plays them
    evaluation_seed = brio._brio.evaluation_seed(args.seed)
    while trials < args.trials and learnt is None:
        epsilon = max(args.epsilon_end, 1.0 - trials / args.epsilon_trials * (1.0 - args.epsilon_end))
        with torch.no_grad():
            greedy = torch.argmax(net(torch.from_numpy(obs)), dim=1).numpy()
        explore = rng.random(args.envs) < epsilon
        actions = np.where(explore, rng.integers(4, size=args.envs), greedy)
        next_obs, rewards, terminated, truncated, info = vec.step(actions)
        # the transition's next state: the final observation where the episode ended (next_obs is the next start)
        s2 = next_obs.copy()
        if "final_observation" in info:
            for i in np.flatnonzero(info["_final_observation"]):
                s2[i] = info["final_observation"][i]
        replay.add(obs, actions, rewards, s2, terminated.astype(float))
        obs = next_obs
        steps += args.envs
        trials += int(np.sum(terminated | truncated))
        if replay.count >= args.batch and steps % args.update_every < args.envs:
            for _ in range(args.updates):
                s, a, r, s_next, done = replay.sample(args.batch)
                with torch.no_grad():
                    y = r + args.gamma * (1.0 - done) * target(s_next).max(dim=1).values
                q = net(s).gather(1, a.unsqueeze(1)).squeeze(1)
                loss = nn.functional.smooth_l1_loss(q, y)
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
                updates += 1
                if updates % args.target_every == 0:
                    target.load_state_dict(net.state_dict())
        while trials >= next_evaluation:
            wins = greedy_successes(net, evaluation, evaluation_seed, 10, success_end)
            evaluations.append((next_evaluation, wins))
            if wins >= 9 and candidate is None:
                candidate = next_evaluation
            elif wins < 9:
                candidate = None
            if candidate is not None and next_evaluation - candidate >= args.window:
                learnt = candidate
            next_evaluation += args.evaluate_every
            if not args.json:
                print(f"trial {evaluations[-1][0]}: {wins} of 10, epsilon {epsilon:.3f}, {updates} updates",
                      file=sys.stderr)
    seconds = time.perf_counter() - start
    fresh = greedy_successes(net, evaluation, brio._brio.evaluation_seed(args.seed + 1000), 50, success_end)
    return {"learner": "dqn", "task": env_id, "area": args.area, "maze": evaluation.unwrapped._core.maze,
            "seed": args.seed, "learnt_trial": learnt, "trials": trials, "updates": updates, "steps": steps,
            "wall_seconds": seconds, "fresh_successes_of_50": fresh,
            "best_evaluation": max(evaluations, key=lambda e: (e[1], -e[0])) if evaluations else None}


def parser():
    """The example's options, with their defaults."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--maze")
    p.add_argument("--area", type=int)
    p.add_argument("--trials", type=int, default=1000, help="trial cap (QCON's default: 1000)")
    p.add_argument("--envs", type=int, default=8, help="environments of the vector environment")
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--gamma", type=float, default=0.95, help="QCON's two holes default")
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--replay", type=int, default=100000)
    p.add_argument("--update-every", type=int, default=8, help="environment steps between update rounds")
    p.add_argument("--updates", type=int, default=8, help="updates per round (8: one per transition of 8 environments)")
    p.add_argument("--target-every", type=int, default=1000, help="updates between target net copies")
    p.add_argument("--epsilon-end", type=float, default=0.05)
    p.add_argument("--epsilon-trials", type=float, default=100, help="trials over which epsilon falls to its end")
    p.add_argument("--evaluate-every", type=int, default=10)
    p.add_argument("--window", type=int, default=200, help="the stable measure's window (trials)")
    p.add_argument("--json", action="store_true")
    return p


def main():
    args = parser().parse_args()
    result = run(args)
    print(json.dumps(result) if args.json else json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
