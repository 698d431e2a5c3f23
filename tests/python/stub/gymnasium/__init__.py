"""A small stand-in for Gymnasium, for the test of brio's subclassing branch only (Gymnasium is not installable on
the project's machines): Env, spaces, register, registry and make, with Gymnasium's names and signatures."""

import importlib

import numpy as np

from . import spaces

registry = {}


class Env:
    """Gymnasium's base class: reset(seed=) seeds np_random."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)

    @property
    def unwrapped(self):
        return self


class EnvSpec:
    def __init__(self, id, entry_point, kwargs):
        self.id, self.entry_point, self.kwargs = id, entry_point, kwargs


def register(id, entry_point, **kwargs):
    if id in registry:
        raise ValueError(f"{id} is registered already")
    registry[id] = EnvSpec(id, entry_point, kwargs)


def make(id, **kwargs):
    spec = registry[id]
    module, name = spec.entry_point.split(":")
    env = getattr(importlib.import_module(module), name)(**kwargs)
    env.spec = spec
    return env
