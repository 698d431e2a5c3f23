"""brio from Python: the BRIO Labyrinth simulator's tasks as Gymnasium-shaped environments, a vectorised
environment stepped in C++, trained agents and committees (docs/python.md)."""

from . import _brio
from .agents import Agent, CommitteePlay, load_agent, play
from .envs import AreaEnv, BoardEnv, ENVIRONMENTS, LabyrinthEnv, TwoHolesEnv, make, register_with_gymnasium
from .training import train, train_committee
from .vector import VectorEnv, make_vec

__version__ = _brio.version

register_with_gymnasium()

__all__ = ["Agent", "CommitteePlay", "AreaEnv", "BoardEnv", "ENVIRONMENTS", "LabyrinthEnv", "TwoHolesEnv", "VectorEnv", "load_agent",
           "make", "make_vec", "play", "register_with_gymnasium", "train", "train_committee"]
