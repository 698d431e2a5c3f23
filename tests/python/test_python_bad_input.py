"""Bad input from Python: wrong action shapes, dtypes, out-of-range values and NaN, a step after the end or before
the first reset, unknown ids and mazes, bad keyword values: each a ValueError or TypeError naming the argument,
never a crash or a silent clamp."""

import numpy as np

import brio
from cases import raises, run


def test_rate_actions():
    env = brio.make("brio/Board-v0")
    env.reset(seed=1)
    raises(ValueError, "action: expected shape (2,), got (3,)", env.step, np.zeros(3))
    raises(ValueError, "action: expected shape (2,), got (1, 2)", env.step, np.zeros((1, 2)))
    raises(ValueError, "got 1.5 at index 0", env.step, np.array([1.5, 0.0]))
    raises(ValueError, "got nan at index 1", env.step, [0.0, float("nan")])
    raises(ValueError, "got -inf", env.step, [float("-inf"), 0.0])
    raises(TypeError, "action: expected a numeric array", env.step, "up")
    raises(TypeError, "numeric", env.step, None)
    # lists and float32 are numbers too; nothing above stepped the board
    assert env.unwrapped._core.episode_steps == 0
    env.step([0.5, -0.5])
    env.step(np.array([0.5, -0.5], dtype=np.float32))
    assert env.unwrapped._core.episode_steps == 2


def test_discrete_actions():
    env = brio.make("brio/TwoHoles-v0")
    env.reset(seed=1)
    raises(TypeError, "action: expected an integer", env.step, 1.5)
    raises(TypeError, "bool", env.step, True)
    raises(TypeError, "dtype float64", env.step, np.array([1.0]))
    raises(ValueError, "action: expected a whole number 0 to 3, got 4", env.step, 4)
    raises(ValueError, "got -1", env.step, -1)
    raises(ValueError, "got -1000000000000000000000000000000", env.step, -10 ** 30)
    raises(ValueError, "one integer", env.step, np.array([1, 2]))
    env.step(np.int32(2))
    env.step(np.array([3]))
    env.step(np.array(1, dtype=np.uint8))


def test_steps_out_of_turn():
    env = brio.make("brio/TwoHoles-v0")
    raises(ValueError, "before the first reset", env.step, 0)
    env.reset(seed=1)
    for _ in range(700):
        _, _, terminated, truncated, _ = env.step(0)
        if terminated or truncated:
            break
    assert terminated
    raises(ValueError, "after the episode ended: call reset()", env.step, 0)
    board = brio.make("brio/Board-v0")
    raises(ValueError, "before the first reset", board.step, [0.0, 0.0])


def test_ids_mazes_and_keywords():
    raises(ValueError, "unknown environment 'brio/Nope-v0'", brio.make, "brio/Nope-v0")
    raises(TypeError, "id", brio.make, 3)
    raises(ValueError, "no-such-maze", brio.make, "brio/Board-v0", maze="no-such-maze")
    raises(TypeError, "maze", brio.make, "brio/Board-v0", maze=5)
    raises(ValueError, "area: maze 'classic' has", brio.make, "brio/Area-v0", area=99)
    raises(ValueError, "area", brio.make, "brio/Area-v0", area=-3)
    raises(ValueError, "servo", brio.make, "brio/TwoHoles-v0", servo=-5)
    raises(ValueError, "start_speed", brio.make, "brio/Area-v0", start_speed=-1.0)
    raises(ValueError, "unknown", brio.make, "brio/TwoHoles-v0", no_such_parameter=1)
    raises(TypeError, "servo: expected a number or a string", brio.make, "brio/TwoHoles-v0", servo=[1])
    raises(ValueError, "alpha: the board task takes only", brio.make, "brio/Board-v0", alpha=0.1)
    raises(ValueError, "control_rate", brio.make, "brio/Board-v0", control_rate=0)
    raises(TypeError, "control_rate", brio.make, "brio/Board-v0", control_rate="fast")
    raises(ValueError, "not a whole number of physics steps", brio.make, "brio/Board-v0", step=0.001)
    raises(ValueError, "observation: expected 'cyberrunner' or 'thesis', got 'pixels'", brio.make, "brio/Board-v0",
           observation="pixels")
    raises(ValueError, "actions", brio.make, "brio/Board-v0", actions="torque")
    raises(ValueError, "shortcut_jump", brio.make, "brio/Board-v0", shortcut_jump=-1.0)
    raises(ValueError, "max_episode_steps", brio.make, "brio/Board-v0", max_episode_steps=0)
    raises(ValueError, "render_mode", brio.make, "brio/Board-v0", render_mode="human")
    raises(ValueError, "no-such.urdf", brio.make, "brio/Board-v0", urdf="no-such.urdf")
    raises(TypeError, "urdf: expected a file path", brio.make, "brio/TwoHoles-v0", urdf=3)
    raises(ValueError, "areas: the board task takes only", brio.make, "brio/Board-v0", areas=2)
    env = brio.make("brio/TwoHoles-v0")
    raises(ValueError, "seed: expected 0 to 2**64 - 1, got -1", env.reset, seed=-1)
    raises(TypeError, "seed: expected an integer or None, got float", env.reset, seed=1.5)
    raises(ValueError, "options", env.reset, seed=1, options={"start": 1})
    raises(ValueError, "num_envs", brio.make_vec, "brio/TwoHoles-v0", 0)


run(globals())
