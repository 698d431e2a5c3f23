"""The labyrinth's tasks as Gymnasium-shaped environments (docs/python.md): TwoHolesEnv (the thesis's two holes
task), AreaEnv (one area of a maze), BoardEnv (the whole board start to goal, CyberRunner's observation, rate
commands, progress reward and shortcut rule). With Gymnasium importable they subclass gymnasium.Env, use its spaces
and register their ids; without it they have the same methods and attributes. Every behaviour is the C++ layer's
(brio._brio); this file only turns keyword arguments into its settings and results into Gymnasium's tuples."""

import math
import numbers
import os

import numpy as np

from . import _brio
from . import spaces as _own_spaces

try:
    import gymnasium as _gym
except ImportError:
    _gym = None

if _gym is not None:
    _EnvBase = _gym.Env
    _spaces = _gym.spaces
else:
    _EnvBase = object
    _spaces = _own_spaces

def _setting_text(name, value):
    """A keyword argument as the parameter table's NAME=VALUE (brio parameters): the exact text of a number."""
    if isinstance(value, bool):
        text = "on" if value else "off"
    elif isinstance(value, numbers.Integral):
        text = str(int(value))
    elif isinstance(value, numbers.Real):
        text = repr(float(value))
    elif isinstance(value, str):
        text = value
    else:
        raise TypeError(f"{name}: expected a number or a string, got {type(value).__name__}")
    return name.replace("_", "-") + "=" + text


def _settings(parameters):
    return [_setting_text(k, v) for k, v in parameters.items()]


def _file_text(name, value, what="a file path", required=False):
    """A path (str or os.PathLike) as text; None as "" unless required; a TypeError naming the argument otherwise."""
    if value is None and not required:
        return ""
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"{name}: expected {what}, got {type(value).__name__}")


def _maze_text(maze):
    return _file_text("maze", maze, "a built-in name or a file path")


def _real(name, value):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number, got {type(value).__name__}")
    return float(value)


def _count(name, value):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name}: expected an integer, got {type(value).__name__}")
    return int(value)


def _flag(name, value):
    """A bool (Python's or NumPy's), else a TypeError naming the argument."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}: expected True or False, got {type(value).__name__}")
    return bool(value)


def check_seed(seed, name="seed"):
    """None, or a whole number 0 to 2**64 - 1 (a TypeError or ValueError naming the argument otherwise)."""
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"{name}: expected an integer or None, got {type(seed).__name__}")
    if not 0 <= int(seed) < 2 ** 64:
        raise ValueError(f"{name}: expected 0 to 2**64 - 1, got {int(seed)}")
    return int(seed)


class LabyrinthEnv(_EnvBase):
    """One of brio's environments; see TwoHolesEnv, AreaEnv and BoardEnv for what each poses."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, core, render_mode=None, render_size=(480, 400), image_patch=False, patch_span=0.06):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        if (not isinstance(render_size, (tuple, list)) or len(render_size) != 2
                or not all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in render_size)):
            raise TypeError(f"render_size: expected (width, height) in pixels, got {render_size!r}")
        self._core = core
        self.render_mode = render_mode
        self._render_size = render_size
        self._renderer = None
        self._closed = False
        self.metadata = dict(type(self).metadata, render_fps=int(round(1.0 / core.control_period)))
        low = core.observation_low
        high = core.observation_high
        self.observation_space = _spaces.Box(low, high, shape=low.shape, dtype=np.float64)
        if core.discrete:
            self.action_space = _spaces.Discrete(core.action_count)
        else:
            self.action_space = _spaces.Box(-1.0, 1.0, shape=(core.action_size,), dtype=np.float64)
        self.spec = None
        # the observation with a greyscale picture of the board around the ball, from straight above
        self._patch = None
        if _flag("image_patch", image_patch):
            span = _real("patch_span", patch_span)
            if not 0.01 <= span <= 0.3:
                raise ValueError(f"patch_span: expected 0.01 to 0.3 m, got {span!r}")
            from . import render as _render
            self._patch = _render.Renderer(core, 64, 64)
            self._patch_span = span
            self.observation_space = _spaces.Dict({"state": self.observation_space,
                                                   "image": _spaces.Box(0, 255, shape=(64, 64), dtype=np.uint8)})

    def _observe(self, obs):
        if self._patch is None:
            return obs
        return {"state": obs, "image": self._patch.patch(self._patch_span)}

    @property
    def max_episode_steps(self):
        """Actions before an episode is truncated."""
        return self._core.max_episode_steps

    @property
    def control_period(self):
        """Seconds of simulated time per step."""
        return self._core.control_period

    def reset(self, *, seed=None, options=None):
        """Starts an episode; seed reseeds the environment's sequence of episodes (None: its next episode)."""
        seed = check_seed(seed)
        if options is not None:
            if not isinstance(options, dict):
                raise TypeError(f"options: expected a dict or None, got {type(options).__name__}")
            if options:
                raise ValueError(f"options: this environment takes none, got {sorted(options)}")
        if _gym is not None:
            super().reset(seed=seed)
        obs = self._core.reset(seed)
        return self._observe(obs), {"end": "none", "hole": -1, "steps": 0, "time": 0.0}

    def step(self, action):
        """One action for one control period: (observation, reward, terminated, truncated, info)."""
        obs, reward, terminated, truncated, end, hole = self._core.step(action)
        core = self._core
        info = {"end": end, "hole": hole, "steps": core.episode_steps, "time": core.time, "progress": core.progress}
        return self._observe(obs), reward, terminated, truncated, info

    def render(self):
        """The board now as an HxWx3 uint8 array (render_mode 'rgb_array', render_size (width, height) pixels),
        else None."""
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from . import render as _render
            self._renderer = _render.Renderer(self._core, *self._render_size)
        return self._renderer.frame()

    def close(self):
        """Frees the renderer; harmless when called again."""
        self._renderer = None
        self._closed = True

    @property
    def unwrapped(self):
        return self


class TwoHolesEnv(LabyrinthEnv):
    """The thesis's two holes task (section 4.2): keep the ball out of both holes for max_episode_steps actions
    (600), the 6-value state (x, y, Vx, Vy, P1, P2), four relative motor actions. parameters are brio parameters'
    NAME=VALUE settings as keywords (servo=20, period=0.025, start_speed=0.1: '-' spelt '_'); evaluation=True
    starts episodes where the trainer's greedy evaluations start (random, in the central half of the field)."""

    def __init__(self, *, render_mode=None, render_size=(480, 400), image_patch=False, patch_span=0.06, **kwargs):
        super().__init__(_brio.Environment(*self.core_args(**kwargs)), render_mode, render_size, image_patch,
                         patch_span)

    @staticmethod
    def core_args(*, maze=None, max_episode_steps=None, evaluation=False, urdf=None, **parameters):
        """The native environment's arguments for these keyword arguments."""
        return ("two-holes", _maze_text(maze), 0, _settings(parameters), "thesis", "discrete", 0.05, 0.02, 0.0, 0.0,
                0.0, 0.0, 0.057, 0.0, _count("max_episode_steps", max_episode_steps), _flag("evaluation", evaluation),
                _file_text("urdf", urdf))


class AreaEnv(LabyrinthEnv):
    """One area of a maze (default classic's area 0) as brio train --area trains it: random starts along its stretch
    of path, its subgoal, the area set's rewards and inputs (the path inputs where it has a stretch of path)."""

    def __init__(self, *, render_mode=None, render_size=(480, 400), image_patch=False, patch_span=0.06, **kwargs):
        super().__init__(_brio.Environment(*self.core_args(**kwargs)), render_mode, render_size, image_patch,
                         patch_span)

    @staticmethod
    def core_args(*, maze=None, area=0, max_episode_steps=None, evaluation=False, urdf=None, **parameters):
        """The native environment's arguments for these keyword arguments."""
        return ("area", _maze_text(maze), _count("area", area), _settings(parameters), "thesis", "discrete", 0.05,
                0.02, 0.0, 0.0, 0.0, 0.0, 0.057, 0.0, _count("max_episode_steps", max_episode_steps),
                _flag("evaluation", evaluation), _file_text("urdf", urdf))


class BoardEnv(LabyrinthEnv):
    """The whole board from its start to its goal (default classic), as CyberRunner poses it: observation
    'cyberrunner' (ball x, y, vx, vy, plate pitch and roll, the next five path points relative to the ball, progress
    along the path; 17 values in m, m/s, rad) or 'thesis'; actions 'rate' (pitch and roll rate commands in [-1, 1]
    of the servos' rate) or 'discrete' (the thesis's four); control_rate actions per second (55; the physics time
    step is shortened to divide the period unless step= is given); a reward of progress_reward per metre along the
    path; a step whose path point jumps more than shortcut_jump (m) ahead ends the episode as a shortcut.
    servo, rolling, step and max_step set the physics and mechanism as in brio parameters."""

    def __init__(self, *, render_mode=None, render_size=(480, 400), image_patch=False, patch_span=0.06, **kwargs):
        super().__init__(_brio.Environment(*self.core_args(**kwargs)), render_mode, render_size, image_patch,
                         patch_span)

    @staticmethod
    def core_args(*, maze=None, observation="cyberrunner", actions="rate", control_rate=55.0,
                  max_episode_steps=None, path_point_spacing=0.02, progress_reward=100.0, hole_reward=0.0,
                  goal_reward=0.0, step_reward=0.0, shortcut_jump=0.057, start_noise=0.001, urdf=None, **parameters):
        """The native environment's arguments for these keyword arguments."""
        rate = _real("control_rate", control_rate)
        if not (math.isfinite(rate) and 0.1 <= rate <= 10000.0):
            raise ValueError(f"control_rate: expected 0.1 to 10000 actions per second, got {rate!r}")
        for name, value in (("observation", observation), ("actions", actions)):
            if not isinstance(value, str):
                raise TypeError(f"{name}: expected a string, got {type(value).__name__}")
        return ("board", _maze_text(maze), 0, _settings(parameters), observation, actions, 1.0 / rate,
                _real("path_point_spacing", path_point_spacing), _real("progress_reward", progress_reward),
                _real("hole_reward", hole_reward), _real("goal_reward", goal_reward),
                _real("step_reward", step_reward),
                _real("shortcut_jump", shortcut_jump), _real("start_noise", start_noise),
                _count("max_episode_steps", max_episode_steps), False, _file_text("urdf", urdf))


ENVIRONMENTS = {"brio/TwoHoles-v0": TwoHolesEnv, "brio/Area-v0": AreaEnv, "brio/Board-v0": BoardEnv}


def environment_class(id):
    """The class of the environment called id; ValueError naming the ids brio has otherwise."""
    if not isinstance(id, str):
        raise TypeError(f"id: expected a string, got {type(id).__name__}")
    if id not in ENVIRONMENTS:
        raise ValueError(f"id: unknown environment {id!r}; brio has {', '.join(ENVIRONMENTS)}")
    return ENVIRONMENTS[id]


def make(id, **kwargs):
    """The environment called id ('brio/TwoHoles-v0', 'brio/Area-v0', 'brio/Board-v0') built with kwargs, as
    gymnasium.make would build it (without Gymnasium's wrappers: truncation is the environment's own)."""
    env = environment_class(id)(**kwargs)
    env.spec = id
    return env


def register_with_gymnasium():
    """Registers the ids with Gymnasium (done on import when it is importable); a no-op without it."""
    if _gym is None:
        return False
    registered = getattr(_gym, "registry", {})
    for env_id, cls in ENVIRONMENTS.items():
        if env_id not in registered:
            _gym.register(id=env_id, entry_point=f"brio.envs:{cls.__name__}")
    return True
