"""Trained agents and committees from Python: load an agent file (brio train --out) and act greedily, and play a
whole board with a committee file (brio train --all-areas) or the path-following rule, as brio play does."""

import json
import numbers

from . import _brio
from . import envs as _envs


def _path(name, value):
    return _envs._file_text(name, value, required=True)


class Agent:
    """An agent file with its task record: greedy actions and Q values of the observations of its task."""

    def __init__(self, path, **settings):
        self._core = _brio.Agent(_path("path", path), _envs._settings(settings))

    @property
    def maze(self):
        """The name of the maze it was trained on."""
        return self._core.maze

    @property
    def area(self):
        """Its area (-1: the whole field, two holes)."""
        return self._core.area

    @property
    def warnings(self):
        """What loading it found worth saying (an old file without a task record, say)."""
        return list(self._core.warnings)

    def act(self, observation):
        """The greedy action (0 to 3) for an observation of its task."""
        return self._core.act(observation)

    def q_values(self, observation):
        """Q(observation, a) for the four actions, as greedy play sees them."""
        return self._core.q_values(observation)

    @property
    def seed(self):
        """The seed it was trained with."""
        return self._core.seed

    def environment(self, evaluation=False, render_mode=None):
        """Its recorded task (maze, area, task settings, physics and mechanism) as an environment: its training
        starts, or with evaluation its greedy evaluations' starts (reset(seed=agent.evaluation_seed(S)) and then
        reset() play the starts brio eval --seed S plays, in order)."""
        env = _envs.LabyrinthEnv.__new__(_envs.AreaEnv if self.area >= 0 else _envs.TwoHolesEnv)
        _envs.LabyrinthEnv.__init__(env, self._core.environment(bool(evaluation)), render_mode)
        return env

    def evaluation_seed(self, seed=None):
        """The seed whose episodes are the starts of brio eval --seed seed (None: its training seed)."""
        seed = _envs.check_seed(seed)
        return _brio.evaluation_seed(self.seed if seed is None else seed)


class CommitteePlay:
    """A committee file (brio train --all-areas) playing its board start to goal action by action, as brio play
    plays each episode: the area in charge, its QCON's Q values and greedy action, the ball. With agent None, the
    path-following rule. Episode k starts where brio play --seed seed starts its episode k."""

    def __init__(self, agent=None, *, maze=None, seed=1, start_noise=0.001, max_actions=4800, **settings):
        seed = _envs.check_seed(seed)
        if seed is None:
            raise TypeError("seed: expected an integer, got None")
        if isinstance(max_actions, bool) or not isinstance(max_actions, numbers.Integral):
            raise TypeError(f"max_actions: expected an integer, got {type(max_actions).__name__}")
        self._core = _brio.CommitteePlay("" if agent is None else _path("agent", agent), _envs._maze_text(maze),
                                         seed, _envs._real("start_noise", start_noise), int(max_actions),
                                         _envs._settings(settings))

    def step(self):
        """Takes the next action (the area in charge, then its greedy action); False once the episode has ended."""
        return self._core.step()

    def begin(self):
        """Starts the next episode (the first is begun on construction)."""
        self._core.begin()

    def __getattr__(self, name):
        # ended, episode_number, area, action, q_values, actions, time, progress, end, hole, ball_state
        return getattr(self._core, name)


def load_agent(path, **settings):
    """The agent in path (brio train --out); settings override recorded ones as brio eval --set does."""
    return Agent(path, **settings)


def play(agent=None, *, maze=None, episodes=100, seed=1, start_noise=0.001, max_actions=4800, jobs=0, **settings):
    """Plays a board start to goal: with agent (a committee file) on its recorded board (or maze), else with the
    path-following rule on maze (default classic); returns what brio play --json prints, as a dict."""
    for name, value in (("episodes", episodes), ("max_actions", max_actions), ("jobs", jobs)):
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise TypeError(f"{name}: expected an integer, got {type(value).__name__}")
    seed = _envs.check_seed(seed)
    if seed is None:
        raise TypeError("seed: expected an integer, got None")
    text = _brio.play("" if agent is None else _path("agent", agent), _envs._maze_text(maze), int(episodes), seed,
                      _envs._real("start_noise", start_noise), int(max_actions), _envs._settings(settings), int(jobs))
    return json.loads(text)
