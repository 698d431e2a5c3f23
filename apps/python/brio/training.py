"""Training from Python with the learning layer's trainer, as brio train does: one QCON on the two holes task or an
area, or a committee of them over a whole board, with a progress callback."""

import numbers
import os

from . import _brio
from . import envs as _envs


def _out_path(out, required):
    if out is None:
        if required:
            raise TypeError("out: expected a file path for the committee, got None")
        return ""
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"out: expected a file path, got {type(out).__name__}")
    out = os.fspath(out)
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise ValueError(f"out: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise ValueError(f"out: the folder {folder} is not writable")
    if os.path.isdir(out):
        raise ValueError(f"out: {out} is a folder")
    return out


def _trials(trials):
    if isinstance(trials, bool) or not isinstance(trials, numbers.Integral):
        raise TypeError(f"trials: expected an integer, got {type(trials).__name__}")
    return int(trials)


def _progress(progress):
    if progress is not None and not callable(progress):
        raise TypeError(f"progress: expected a callable or None, got {type(progress).__name__}")
    return progress


def train(*, maze=None, area=None, seed=1, trials=1000, learner="lasting", out=None, progress=None, **settings):
    """Trains one QCON as brio train --set NAME=VALUE ... does (the two holes task, or area of maze, default
    classic), until it has learnt by the stable measure or trials run out; progress(trial) after every trial; the
    agent with its task record written to out when given. Returns the run's result (trials, the learnt trial or
    None, the best evaluation)."""
    area = -1 if area is None else _envs._count("area", area)
    if area < 0 and area != -1:
        raise ValueError(f"area: expected an area index of 0 or more, got {area}")
    seed = _envs.check_seed(seed)
    if seed is None:
        raise TypeError("seed: expected an integer, got None")
    if not isinstance(learner, str):
        raise TypeError(f"learner: expected 'lasting' or 'thesis', got {type(learner).__name__}")
    return _brio.train(_envs._maze_text(maze), area, seed, _trials(trials), learner, _envs._settings(settings),
                       _out_path(out, False), _progress(progress))


def train_committee(*, maze=None, seed=1, out, trials=1000, jobs=0, handover_rounds=6, polish_rounds=8,
                    progress=None, **settings):
    """Trains a committee over the whole board (default classic) as brio train --all-areas does, with its hand-over
    and polish rounds (brio train's defaults: 6 and 8), jobs areas at a time (0: every core); progress(done, total)
    in trials; written to out."""
    seed = _envs.check_seed(seed)
    if seed is None:
        raise TypeError("seed: expected an integer, got None")
    jobs = _envs._count("jobs", jobs)
    if not 0 <= jobs <= 1024:
        raise ValueError(f"jobs: expected 0 (every core) to 1024, got {jobs}")
    return _brio.train_committee(_envs._maze_text(maze), seed, _trials(trials), _envs._settings(settings),
                                 _out_path(out, True), jobs, _envs._count("handover_rounds", handover_rounds),
                                 _envs._count("polish_rounds", polish_rounds), _progress(progress))
