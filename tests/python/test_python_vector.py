"""The vector environment: N environments stepped by one call equal N single environments stepped in turn, bit for
bit, with the same-step automatic reset (the final observation in info) and per-environment seeds, on one thread or
two; its spaces; bad actions refused before any environment steps."""

import numpy as np

import brio
from cases import raises, run


def compare(env_id, kwargs, count, steps, threads, seed=11):
    vec = brio.make_vec(env_id, count, threads=threads, **kwargs)
    singles = [brio.make(env_id, **kwargs) for _ in range(count)]
    obs, _ = vec.reset(seed=seed)
    for i, env in enumerate(singles):
        single_obs, _ = env.reset(seed=seed + i)
        assert np.array_equal(obs[i], single_obs)
    sampler = vec.action_space
    sampler.seed(4)
    resets = 0
    for _ in range(steps):
        actions = sampler.sample()
        obs, rewards, terminated, truncated, info = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, inf = env.step(actions[i])
            assert r == rewards[i] and te == terminated[i] and tr == truncated[i] and inf["end"] == info["end"][i]
            if te or tr:
                resets += 1
                assert info["_final_observation"][i] and np.array_equal(info["final_observation"][i], o)
                o, _ = env.reset()
            assert np.array_equal(obs[i], o), (i, obs[i], o)
    return resets


def test_vector_equals_single_environments():
    # short episodes, so that every environment resets several times
    assert compare("brio/Board-v0", {"max_episode_steps": 25, "maze": "easy"}, 5, 120, 2) >= 5 * 4
    assert compare("brio/TwoHoles-v0", {}, 4, 200, 1) > 0
    assert compare("brio/Area-v0", {"area": 2}, 3, 150, 2) > 0


def test_threads_do_not_change_results():
    def run_with(threads):
        vec = brio.make_vec("brio/Board-v0", 16, threads=threads, max_episode_steps=40)
        vec.reset(seed=3)
        vec.action_space.seed(9)
        rows = []
        for _ in range(60):
            obs, rewards, *_ = vec.step(vec.action_space.sample())
            rows.append((obs.copy(), rewards.copy()))
        return rows
    for (a, ra), (b, rb) in zip(run_with(1), run_with(2)):
        assert np.array_equal(a, b) and np.array_equal(ra, rb)


def test_spaces_and_seeds():
    vec = brio.make_vec("brio/TwoHoles-v0", 8)
    assert vec.num_envs == 8 and vec.observation_space.shape == (8, 6)
    assert vec.action_space.shape == (8,) and vec.single_action_space.n == 4
    board = brio.make_vec("brio/Board-v0", 3)
    assert board.action_space.shape == (3, 2) and board.single_observation_space.shape == (17,)
    a, _ = board.reset(seed=[5, 6, 7])
    b, _ = board.reset(seed=5)
    assert np.array_equal(a, b)
    raises(ValueError, "expected 3 seeds", board.reset, seed=[1, 2])
    raises(ValueError, "seed[1]", board.reset, seed=[1, -2, 3])


def test_bad_actions_step_nothing():
    vec = brio.make_vec("brio/Board-v0", 4, threads=2)
    single = [brio.make("brio/Board-v0") for _ in range(4)]
    vec.reset(seed=1)
    for i, env in enumerate(single):
        env.reset(seed=1 + i)
    raises(ValueError, "expected shape (4, 2), got (4,)", vec.step, np.zeros(4))
    raises(ValueError, "environment 2", vec.step, np.array([[0, 0], [0, 0], [1.5, 0], [0, 0]]))
    raises(ValueError, "got nan", vec.step, np.array([[0, 0], [0, np.nan], [0, 0], [0, 0]]))
    raises(TypeError, "numeric", vec.step, np.array([["a", "b"]] * 4))
    discrete = brio.make_vec("brio/TwoHoles-v0", 2)
    discrete.reset(seed=1)
    raises(TypeError, "integers", discrete.step, np.array([0.0, 1.0]))
    raises(ValueError, "environment 1", discrete.step, np.array([0, 4]))
    # the refused calls stepped nobody: the vector still equals the singles
    actions = np.array([[0.5, -0.5]] * 4)
    obs, *_ = vec.step(actions)
    for i, env in enumerate(single):
        o, *_ = env.step(actions[i])
        assert np.array_equal(o, obs[i])


run(globals())
