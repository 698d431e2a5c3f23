"""Gymnasium's environment checker's rules as tests, on every environment brio has: seeded resets repeat their
observations and trajectories bit for bit, observations lie in the observation space, step returns the five values
with their types, the spaces sample inside themselves, close twice is harmless; and the physics seen through Python
(time per step, the rolling law, the rewards' sum)."""

import math

import numpy as np

import brio
from cases import raises, run

ENVS = [("brio/TwoHoles-v0", {}), ("brio/Area-v0", {"area": 1}), ("brio/Board-v0", {}),
        ("brio/Board-v0", {"observation": "thesis", "actions": "discrete", "control_rate": 20, "maze": "easy"})]


def trajectory(env, seed, steps, action_seed):
    """Observations, rewards and flags of up to steps actions from reset(seed), actions from a seeded sampler."""
    env.action_space.seed(action_seed)
    obs, info = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        out += [obs, reward, terminated, truncated, info["end"]]
        if terminated or truncated:
            obs, info = env.reset()
            out.append(obs)
    return out


def same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and np.array_equal(x, y), (x, y)
        else:
            assert x == y, (x, y)


def test_seeded_resets_repeat_bit_for_bit():
    for env_id, kwargs in ENVS:
        env = brio.make(env_id, **kwargs)
        a = trajectory(env, 7, 300, 3)
        b = trajectory(env, 7, 300, 3)
        same(a, b)
        # a second environment of the same id too
        same(a, trajectory(brio.make(env_id, **kwargs), 7, 300, 3))
        # unseeded resets go on with the sequence: the next episode is not the first again (random starts)
        if env_id != "brio/TwoHoles-v0":
            first, _ = env.reset(seed=7)
            second, _ = env.reset()
            assert not np.array_equal(first, second), env_id
            other, _ = env.reset(seed=8)
            assert not np.array_equal(first, other), env_id


def test_observations_lie_in_the_space():
    for env_id, kwargs in ENVS:
        env = brio.make(env_id, **kwargs)
        space = env.observation_space
        assert space.shape == (env._core.observation_size,) and space.dtype == np.float64
        for obs in trajectory(env, 11, 1500, 5)[::1]:
            if isinstance(obs, np.ndarray):
                assert space.contains(obs), (env_id, obs, space.low, space.high)


def test_step_returns_five_values_of_their_types():
    for env_id, kwargs in ENVS:
        env = brio.make(env_id, **kwargs)
        obs, info = env.reset(seed=1)
        assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and isinstance(info, dict)
        result = env.step(env.action_space.sample())
        assert isinstance(result, tuple) and len(result) == 5
        obs, reward, terminated, truncated, info = result
        assert isinstance(obs, np.ndarray) and obs.shape == env.observation_space.shape
        assert isinstance(reward, float) and math.isfinite(reward)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert isinstance(info, dict) and {"end", "hole", "steps", "time"} <= set(info)


def test_spaces_and_metadata():
    env = brio.make("brio/TwoHoles-v0")
    assert env.action_space.n == 4 and env.action_space.contains(3) and not env.action_space.contains(4)
    board = brio.make("brio/Board-v0")
    space = board.action_space
    assert space.shape == (2,) and np.all(space.low == -1.0) and np.all(space.high == 1.0)
    for _ in range(100):
        assert space.contains(space.sample()) and env.action_space.contains(env.action_space.sample())
    assert not space.contains(np.array([1.5, 0.0]))
    for e in (env, board):
        assert "rgb_array" in e.metadata["render_modes"] and isinstance(e.metadata["render_fps"], int)
    assert board.metadata["render_fps"] == 55 and env.metadata["render_fps"] == 20
    assert board.observation_space.shape == (17,) and env.observation_space.shape == (6,)
    assert brio.make("brio/Area-v0").observation_space.shape == (11,)  # the path inputs: the area set's "auto"


def test_rendering_gives_rgb_frames():
    env = brio.make("brio/Board-v0", render_mode="rgb_array", render_size=(160, 120))
    env.reset(seed=1)
    first = env.render()
    assert isinstance(first, np.ndarray) and first.shape == (120, 160, 3) and first.dtype == np.uint8
    # a picture of a board, not a blank: many colours; and the board tilted a second later looks different
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 20
    for _ in range(55):
        env.step(np.array([1.0, 1.0]))
    assert np.abs(env.render().astype(int) - first.astype(int)).sum() > 1000
    assert brio.make("brio/TwoHoles-v0").render() is None
    env.close()
    env.close()
    raises(TypeError, "render_size", brio.make, "brio/Board-v0", render_mode="rgb_array", render_size=(10.5, 3))


def test_image_patch_around_the_ball():
    # a 64 x 64 greyscale picture of 6 cm of the board from straight above the ball: the steel ball's highlight
    # (near white) is at the centre, not at the edges; on every built-in board with a path, each environment with
    # a renderer of its own, one made while another is alive and after others were dropped
    keep = brio.make("brio/Board-v0", image_patch=True)
    for maze in ("classic", "easy", "medium"):
        env = brio.make("brio/Board-v0", maze=maze, image_patch=True)
        obs, _ = env.reset(seed=1)
        for _ in range(40):
            obs, *_ = env.step(np.array([0.5, -0.5]))
        image = obs["image"]
        assert image.shape == (64, 64) and image.dtype == np.uint8 and env.observation_space.contains(obs)
        assert obs["state"].shape == (17,)
        edges = np.concatenate([image[:8].ravel(), image[-8:].ravel(), image[:, :8].ravel(), image[:, -8:].ravel()])
        assert image[24:40, 24:40].max() >= 240 and edges.max() < 240, (maze, image[24:40, 24:40].max(), edges.max())
    assert keep.reset(seed=2)[0]["image"][24:40, 24:40].max() >= 240
    raises(ValueError, "image_patch", brio.make_vec, "brio/Board-v0", 2, image_patch=True)
    raises(ValueError, "patch_span", brio.make, "brio/Board-v0", image_patch=True, patch_span=1.0)


def test_mechanism_file_keyword():
    # the shipped URDF named explicitly gives the default environment, bit for bit
    import os
    urdf = os.path.join(os.environ["BRIO_DATA_DIR"], "brio_board.urdf")
    for env_id in ("brio/TwoHoles-v0", "brio/Board-v0"):
        same(trajectory(brio.make(env_id), 3, 200, 1), trajectory(brio.make(env_id, urdf=urdf), 3, 200, 1))


def test_close_twice_is_harmless():
    env = brio.make("brio/Board-v0")
    env.reset(seed=1)
    env.close()
    env.close()


def test_time_and_rolling_law_through_python():
    # 55 actions at 55 Hz are one simulated second; full pitch rate for 3 deg, then held: the ball accelerates
    # along x (classic's path runs along -x from its start) at 5/7 g sin(3 deg) less a little rolling resistance
    env = brio.make("brio/Board-v0", start_noise=0.0)
    obs, _ = env.reset(seed=1)
    along_x = np.sign(obs[6])
    assert abs(obs[7]) < abs(obs[6])
    for _ in range(4):
        obs, *_ = env.step(np.array([along_x, 0.0]))
    assert abs(obs[4] - along_x * math.radians(3.0)) < 1e-9
    v0 = along_x * obs[2]
    for _ in range(11):
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0]))
        assert not terminated
    a = (along_x * obs[2] - v0) / (11 / 55)
    law = 5 / 7 * 9.81 * math.sin(math.radians(3.0))
    assert 0.9 * law < a < 1.01 * law, (a, law)
    assert abs(info["time"] - 15 / 55) < 1e-9


def test_truncation_at_max_episode_steps():
    env = brio.make("brio/TwoHoles-v0", max_episode_steps=5)
    env.reset(seed=1)
    for k in range(5):
        obs, reward, terminated, truncated, info = env.step(0 if k % 2 else 3)
    assert truncated and not terminated and info["end"] == "timeout"
    raises(ValueError, "reset", env.step, 0)
    env.reset()
    env.step(1)


def test_board_rewards_add_up_to_progress():
    # 100 per metre the path point moves: the rewards of an episode add up to 100 times the arc length it came
    env = brio.make("brio/Board-v0", start_noise=0.0)
    obs, _ = env.reset(seed=2)
    core = env.unwrapped._core
    start = core.along
    total = 0.0
    along_x = np.sign(obs[6])
    for k in range(300):
        obs, reward, terminated, truncated, info = env.step(np.array([along_x if k < 3 else 0.0, 0.0]))
        total += reward
        if terminated:
            break
    assert core.along - start > 0.02
    assert abs(total - 100.0 * (core.along - start)) < 1e-9
    assert abs(obs[-1] - info["progress"]) < 1e-15 and info["progress"] * core.path_length >= core.along - 1e-12


def test_board_step_reward_prices_time():
    # the same actions from the same start with a price of 0.01 per step: each step pays exactly 0.01 less
    plain = brio.make("brio/Board-v0", start_noise=0.0)
    priced = brio.make("brio/Board-v0", start_noise=0.0, step_reward=-0.01)
    obs, _ = plain.reset(seed=2)
    priced.reset(seed=2)
    along_x = np.sign(obs[6])
    for k in range(60):
        action = np.array([along_x if k < 3 else 0.0, 0.0])
        _, r0, t0, _, _ = plain.step(action)
        _, r1, t1, _, _ = priced.step(action)
        assert t0 == t1 and abs(r1 - (r0 - 0.01)) < 1e-12, (k, r0, r1)
        if t0:
            break


run(globals())
