"""N environments of one kind stepped by one call in C++ on the project's thread pool (docs/python.md), in the
shape of Gymnasium's vector API: batched arrays in and out, per-environment seeds, and the same-step automatic reset
of Gymnasium 0.29 (an environment whose episode ends is reset at once; its last observation is in
info["final_observation"], masked by info["_final_observation"])."""

import numbers

import numpy as np

from . import _brio
from . import envs as _envs


class VectorEnv:
    """num_envs environments of the class env_class made with kwargs, stepped on threads threads (0: every core).
    Environment i steps exactly as a single environment reset with seed + i and stepped with row i of the actions,
    reset without a seed after each of its episodes."""

    metadata = {"autoreset_mode": "same-step"}

    def __init__(self, env_class, num_envs, threads=0, **kwargs):
        for name, value in (("num_envs", num_envs), ("threads", threads)):
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                raise TypeError(f"{name}: expected an integer, got {type(value).__name__}")
        if not 1 <= num_envs <= 65536:
            raise ValueError(f"num_envs: expected 1 to 65536, got {num_envs}")
        if not 0 <= threads <= 1024:
            raise ValueError(f"threads: expected 0 (every core) to 1024, got {threads}")
        for name in ("image_patch", "render_mode"):
            if kwargs.get(name):
                raise ValueError(f"{name}: the vector environment steps on threads without the renderer; "
                                 "render or take image patches from single environments")
            kwargs.pop(name, None)
        self._core = _brio.VectorEnvironment(*env_class.core_args(**kwargs), int(num_envs), int(threads))
        self.num_envs = int(num_envs)
        first = env_class.__new__(env_class)
        _envs.LabyrinthEnv.__init__(first, self._core.env(0))
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.metadata = dict(first.metadata, autoreset_mode="same-step")
        spaces = _envs._spaces
        obs = first.observation_space
        self.observation_space = spaces.Box(np.broadcast_to(obs.low, (self.num_envs,) + obs.shape),
                                            np.broadcast_to(obs.high, (self.num_envs,) + obs.shape),
                                            shape=(self.num_envs,) + obs.shape, dtype=np.float64)
        if self._core.env(0).discrete:
            self.action_space = spaces.MultiDiscrete([self._core.env(0).action_count] * self.num_envs)
        else:
            size = self._core.env(0).action_size
            self.action_space = spaces.Box(-1.0, 1.0, shape=(self.num_envs, size), dtype=np.float64)
        self._closed = False

    def reset(self, *, seed=None, options=None):
        """Resets every environment: seed an int (environment i gets seed + i), a list of num_envs seeds, or None
        (each its next episode); returns (observations, info)."""
        if options is not None and options != {}:
            raise ValueError(f"options: the vector environment takes none, got {options!r}")
        if seed is None:
            seeds = None
        elif isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seed)}")
            seeds = [_envs.check_seed(s, f"seed[{i}]") for i, s in enumerate(seed)]
        else:
            first = _envs.check_seed(seed)
            if first + self.num_envs > 2 ** 64:
                raise ValueError(f"seed: {first} + {self.num_envs} environments passes 2**64 - 1")
            seeds = [first + i for i in range(self.num_envs)]
        return self._core.reset(seeds), {}

    def step(self, actions):
        """Steps every environment with its row of actions: (observations, rewards, terminated, truncated, info),
        info with each environment's end and hole, and the final observations of those that ended."""
        obs, rewards, terminated, truncated, final_obs, ends, holes = self._core.step(actions)
        done = terminated | truncated
        info = {"end": np.array(ends, dtype=object), "hole": holes}
        if done.any():
            finals = np.empty(self.num_envs, dtype=object)
            for i in np.flatnonzero(done):
                finals[i] = final_obs[i]
            info["final_observation"] = finals
            info["_final_observation"] = done
        return obs, rewards, terminated, truncated, info

    def close(self):
        """Harmless when called again."""
        self._closed = True


def make_vec(id, num_envs, threads=0, **kwargs):
    """num_envs environments called id (brio.make's ids) stepped together (VectorEnv)."""
    return VectorEnv(_envs.environment_class(id), num_envs, threads, **kwargs)
