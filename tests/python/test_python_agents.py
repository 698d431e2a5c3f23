"""Agents and committees from Python: a shipped committee played with brio.play gives exactly what brio play --json
gives with the same seed; the path-following rule too; an agent file acts greedily on its recorded task (the
argmax of its Q values) and, trained to the stable measure, lasts its episodes."""

import json
import os
import subprocess
import sys

import numpy as np

import brio
from cases import raises, run

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.environ.get("BRIO_CLI", "brio")


def cli_play(*args):
    out = subprocess.run([CLI, "play", *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def test_committee_play_equals_the_cli():
    committee = os.path.join(ROOT, "apps", "agents", "easy.committee")
    mine = brio.play(committee, episodes=4, seed=5)
    assert mine == cli_play("--agent", committee, "--episodes", "4", "--seed", "5")
    assert mine["player"] == "committee" and mine["episodes"] == 4 and mine["maze"] == "easy"
    # the shipped committee's measured record (apps/agents/agents.json) says it reaches the goal
    assert mine["goals"] >= 3, mine


def test_committee_acts_step_by_step_as_brio_play():
    # action by action, the committee's episodes end where brio play's do, after the same time; every action is
    # the greedy one of the area in charge
    committee = os.path.join(ROOT, "apps", "agents", "easy.committee")
    report = brio.play(committee, episodes=3, seed=7)
    play = brio.CommitteePlay(committee, seed=7)
    for k, expected in enumerate(report["episode_list"]):
        if k:
            play.begin()
        assert play.episode_number == k + 1
        areas = set()
        while play.step():
            areas.add(play.area)
            assert play.action == int(np.argmax(play.q_values))
        assert (play.end, play.time, play.progress) == (expected["end"], expected["time_s"], expected["progress"])
        assert len(areas) > 1 and len(play.ball_state) == 6


def test_path_rule_play_equals_the_cli():
    mine = brio.play(maze="easy", episodes=2, seed=3, jobs=1)
    assert mine == cli_play("--follow-path", "--maze", "easy", "--episodes", "2", "--seed", "3")
    assert mine["player"] == "follow-path"


def test_agent_plays_as_brio_eval():
    # the agent's greedy actions on its evaluation task, from the starts of brio eval --seed 4: the same plays, in
    # order (how each ended and after how many actions), as the CLI's
    path = os.path.join(ROOT, "docs", "results", "areas", "s9", "fmt-a0-seed1.qcon")
    agent = brio.load_agent(path)
    cli = json.loads(subprocess.run([CLI, "eval", "--agent", path, "--starts", "20", "--seed", "4", "--json"],
                                    check=True, capture_output=True, text=True).stdout)
    env = agent.environment(evaluation=True)
    assert env.observation_space.shape == (agent._core.state_size,)
    obs, _ = env.reset(seed=agent.evaluation_seed(4))
    for play in cli["plays"]:
        steps = 0
        while True:
            q = agent.q_values(obs)
            action = agent.act(obs)
            assert action == int(np.argmax(q)) and q.shape == (4,)
            obs, reward, terminated, truncated, info = env.step(action)
            steps += 1
            if terminated or truncated:
                break
        assert (info["end"], steps) == (play["end"], play["steps"]), (info, steps, play)
        obs, _ = env.reset()


def test_bad_play_input():
    raises(ValueError, "episodes", brio.play, maze="easy", episodes=0)
    raises(TypeError, "episodes", brio.play, maze="easy", episodes=1.5)
    raises(ValueError, "no-such-maze", brio.play, maze="no-such-maze", episodes=1)
    raises(ValueError, "two-holes", brio.play, maze="two-holes", episodes=1)
    raises(ValueError, "nothing-here.committee", brio.play, "nothing-here.committee", episodes=1)
    raises(TypeError, "agent", brio.play, 42)
    raises(ValueError, "seed", brio.play, maze="easy", seed=-1)


run(globals())
