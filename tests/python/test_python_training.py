"""Training from Python: brio.train writes the same agent file, byte for byte, as brio train with the same
settings; its progress callback sees every trial and its exception stops the run without writing the agent;
brio.train_committee writes the committee brio train --all-areas writes; bad arguments are refused before any
training."""

import os
import subprocess
import tempfile

import brio
from cases import raises, run

CLI = os.environ.get("BRIO_CLI", "brio")


def test_train_writes_what_the_cli_writes():
    with tempfile.TemporaryDirectory() as folder:
        mine, theirs = os.path.join(folder, "py.qcon"), os.path.join(folder, "cli.qcon")
        trials = []
        result = brio.train(maze="classic", area=1, seed=3, trials=20, out=mine, progress=trials.append,
                            start_speed=0.05)
        subprocess.run([CLI, "train", "--maze", "classic", "--area", "1", "--seed", "3", "--trials", "20", "--set",
                        "start-speed=0.05", "--out", theirs], check=True, capture_output=True)
        with open(mine, "rb") as a, open(theirs, "rb") as b:
            assert a.read() == b.read()
        assert trials == list(range(1, result["trials"] + 1)) and result["trials"] == 20
        assert result["area"] == 1 and result["agent"] == mine
        assert brio.load_agent(mine).area == 1


def test_progress_exception_stops_the_run():
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "never.qcon")

        def stop(trial):
            if trial == 3:
                raise KeyError("enough")
        raises(KeyError, "enough", brio.train, seed=2, trials=50, out=out, progress=stop)
        assert not os.path.exists(out)


def test_train_committee_writes_what_the_cli_writes():
    with tempfile.TemporaryDirectory() as folder:
        mine, theirs = os.path.join(folder, "py.committee"), os.path.join(folder, "cli.committee")
        calls = []
        # one hand-over round and no polish rounds, to be quick
        result = brio.train_committee(maze="easy", seed=2, trials=20, out=mine, jobs=2, handover_rounds=1,
                                      polish_rounds=0, progress=lambda done, total: calls.append((done, total)))
        subprocess.run([CLI, "train", "--maze", "easy", "--all-areas", "--seed", "2", "--trials", "20", "--jobs", "2",
                        "--handover-rounds", "1", "--polish-rounds", "0", "--out", theirs], check=True,
                       capture_output=True)
        with open(mine, "rb") as a, open(theirs, "rb") as b:
            assert a.read() == b.read()
        assert calls and all(0 <= d <= t for d, t in calls)
        assert result["maze"] == "easy" and len(result["areas"]) == brio.play(mine, episodes=1)["areas"].__len__()


def test_bad_training_arguments():
    raises(ValueError, "trials", brio.train, trials=0)
    raises(TypeError, "trials", brio.train, trials=2.5)
    raises(ValueError, "out: the folder", brio.train, trials=1, out="/no/such/folder/a.qcon")
    raises(ValueError, "area", brio.train, area=-5)
    raises(ValueError, "area: maze 'classic' has", brio.train, area=99, trials=1)
    raises(ValueError, "alpha", brio.train, trials=1, alpha=-1)
    raises(ValueError, "learner", brio.train, trials=1, learner="clever")
    raises(TypeError, "progress", brio.train, trials=1, progress=5)
    raises(TypeError, "out", brio.train_committee, out=None)
    raises(ValueError, "jobs", brio.train_committee, out="x.committee", jobs=-1)
    raises(ValueError, "polish_rounds", brio.train_committee, out="x.committee", polish_rounds=-1)


run(globals())
