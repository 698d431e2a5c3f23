"""With Gymnasium importable (here the small stand-in of tests/python/stub on PYTHONPATH), brio's environments
subclass gymnasium.Env, take gymnasium.spaces, register their ids, and gymnasium.make builds them; the vector
environment's spaces are Gymnasium's too."""

import numpy as np

import gymnasium
import brio
from cases import run


def test_subclassing_branch():
    assert gymnasium.__file__.replace("\\", "/").endswith("tests/python/stub/gymnasium/__init__.py")
    env = brio.make("brio/Board-v0")
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    assert isinstance(brio.make("brio/TwoHoles-v0").action_space, gymnasium.spaces.Discrete)
    assert isinstance(brio.make_vec("brio/TwoHoles-v0", 3).action_space, gymnasium.spaces.MultiDiscrete)
    for env_id in ("brio/TwoHoles-v0", "brio/Area-v0", "brio/Board-v0"):
        assert env_id in gymnasium.registry
    made = gymnasium.make("brio/Board-v0", maze="easy")
    assert isinstance(made, brio.BoardEnv)
    obs, _ = made.reset(seed=3)
    # Env.reset(seed=) ran too: the base class's generator is seeded
    assert isinstance(made.np_random, np.random.Generator)
    again = brio.make("brio/Board-v0", maze="easy")
    assert np.array_equal(again.reset(seed=3)[0], obs)
    assert brio.register_with_gymnasium()  # a second registration skips the ids it has


run(globals())
