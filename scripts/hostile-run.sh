#!/usr/bin/env bash
# the hostile run: generates a corpus of hostile inputs (mutated mazes, agents, committees, checkpoints, journals,
# shard parts, traces and curve CSVs, with their checksums made to match for half of them; hostile CLI values;
# outputs that collide with inputs, folders and FIFOs), runs brio on each within a time budget and prints the counts:
# tried, exit codes, crashes, hangs, unclear refusals, data lost (docs/reliability.md).
#   scripts/hostile-run.sh [--brio PATH] [--view PATH] [--per-kind N] [--seed S] [--budget SECONDS] [--json FILE]
# Exit 0 when nothing crashed, hung, lost data, exited with another code than 0, 1 or 2, or refused a file without
# naming it; 1 otherwise.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec python3 - "$root" "$@" <<'EOF_PY'
import argparse, hashlib, json, os, random, shutil, stat, subprocess, sys, tempfile, time

root = sys.argv[1]
parser = argparse.ArgumentParser(prog="scripts/hostile-run.sh")
parser.add_argument("--brio", default=os.path.join(root, "build/default/apps/brio"))
parser.add_argument("--view", default=os.path.join(root, "build/default/apps/brio-view/brio-view"))
parser.add_argument("--per-kind", type=int, default=40, help="mutants per file kind (default 40)")
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--budget", type=float, default=900.0, help="seconds for the whole run (default 900)")
parser.add_argument("--json", help="write the counts here as JSON")
args = parser.parse_args(sys.argv[2:])
rng = random.Random(args.seed)
brio = args.brio
view = args.view if os.path.isfile(args.view) and os.access(args.view, os.X_OK) else None
if not os.access(brio, os.X_OK):
    sys.exit(f"hostile-run: no brio at {brio} (build it, or give --brio)")
work = tempfile.mkdtemp(prefix="brio-hostile-")
started = time.monotonic()
env = dict(os.environ, BRIO_DATA_DIR=os.path.join(root, "libbrio/data"))


def run(cmd, timeout=60):
    try:
        p = subprocess.run(cmd, cwd=work, env=env, capture_output=True, timeout=timeout)
        return p.returncode, p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return "hang", ""


def must(cmd):
    rc, err = run(cmd, timeout=600)
    if rc != 0:
        sys.exit(f"hostile-run: making the corpus failed: {' '.join(cmd)}: {err}")


def path(name):
    return os.path.join(work, name)


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}".encode()


def reseal(data):
    """the checksums made to match (tests/reseal_checksum.py), so a mutant reaches the checks behind them"""
    if data.startswith(b"# brio sweep records 3\n"):
        lines = data.split(b"\n")
        for i in range(4, len(lines)):
            if b"," in lines[i]:
                row = lines[i][: lines[i].rfind(b",")]
                lines[i] = row + b"," + fnv1a64(lines[1] + b"\n" + row)
        return b"\n".join(lines)
    at = data.rfind(b"checksum fnv1a-64 ")
    return data if at < 0 else data[:at] + b"checksum fnv1a-64 " + fnv1a64(data[:at]) + b"\n"


absurd = [b"0", b"-0", b"-1", b"nan", b"inf", b"-inf", b"1e308", b"-1e308", b"1e-320", b"1e999", b"0x10",
          b"99999999999999999999", b"2000000000", b"-5", b"", b" ", b"\t", b"#", b",", b"%", b"%zz", b"\xff",
          b"\r\n", b"\x00", b"\x1b[31m"]


def mutate(data):
    data = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        at = rng.randrange(len(data) + 1)
        kind = rng.randrange(7)
        if kind == 0 and at < len(data):
            data[at] ^= 1 << rng.randrange(8)
        elif kind == 1:
            data[at:at] = rng.choice(absurd)
        elif kind == 2:
            del data[at:]
        elif kind == 3:
            del data[at:at + rng.randrange(64)]
        elif kind == 4:
            data[at:at] = data[at:at + rng.randrange(200)]
        else:
            # a number in a line replaced by an absurd one, or a whole line by another line
            lines = bytes(data).split(b"\n")
            i = rng.randrange(len(lines))
            words = lines[i].split(b" " if b" " in lines[i] else b",")
            if kind == 5 and len(words) > 1:
                words[rng.randrange(1, len(words))] = rng.choice(absurd)
                lines[i] = (b" " if b" " in lines[i] else b",").join(words)
            else:
                lines[i] = lines[rng.randrange(len(lines))]
            data = bytearray(b"\n".join(lines))
    return bytes(data)


def digest(p):
    if not os.path.lexists(p):
        return "absent"
    st = os.lstat(p)
    if stat.S_ISFIFO(st.st_mode):
        return "fifo"
    if stat.S_ISDIR(st.st_mode):
        return "dir:" + ",".join(sorted(os.listdir(p)))
    return hashlib.sha256(open(p, "rb").read()).hexdigest()


counts = {}


def tally(kind, rc, err, name=None, kept=()):
    """one command's outcome: its exit code, a crash or hang, a refusal that does not name the file, files changed"""
    c = counts.setdefault(kind, dict(tried=0, exit_0=0, exit_1=0, exit_2=0, other=0, crashes=0, hangs=0, unclear=0,
                                     data_lost=0))
    c["tried"] += 1
    internal = any(s in err for s in ("internal error", "terminate called", "Sanitizer", "std::", "Aborted"))
    if rc == "hang":
        c["hangs"] += 1
    elif rc < 0 or rc >= 128 or internal:
        c["crashes"] += 1
        print(f"hostile-run: {kind}: crash (exit {rc}): {err.strip()[:300]}", file=sys.stderr)
    elif rc in (0, 1, 2):
        c[f"exit_{rc}"] += 1
    else:
        c["other"] += 1
        print(f"hostile-run: {kind}: exit {rc}: {err.strip()[:300]}", file=sys.stderr)
    if rc == 2 and name and name not in err:
        c["unclear"] += 1
        print(f"hostile-run: {kind}: a refusal that does not name {name}: {err.strip()[:300]}", file=sys.stderr)
    for p, before in kept:
        if digest(p) != before:
            c["data_lost"] += 1
            print(f"hostile-run: {kind}: {p} changed", file=sys.stderr)


def over_budget():
    return time.monotonic() - started > args.budget


# the valid corpus every mutant starts from
shutil.copy(os.path.join(root, "libbrio/data/mazes/classic.maze"), path("classic.maze"))
shutil.copy(os.path.join(root, "tests/data/two-areas.maze"), path("areas.maze"))
must([brio, "train", "--trials", "12", "--steps", "60", "--out", "agent.qcon", "--curve", "curve.csv"])
must([brio, "train", "--maze", "areas.maze", "--all-areas", "--trials", "3", "--steps", "40", "--handover-rounds",
      "0", "--out", "areas.committee"])
must([brio, "train", "--seed", "2", "--trials", "8", "--steps", "60", "--keep-going", "--checkpoint", "base.ckpt",
      "--checkpoint-every", "4"])
sweep = ["sweep", "--param", "alpha", "--values", "0.01,0.02", "--runs", "2", "--trials", "5", "--steps", "40",
         "--jobs", "1"]
must([brio] + sweep + ["--journal", "journal.csv", "--csv", "ref.csv"])
must([brio] + sweep[:-6] + ["--trials", "20", "--steps", "40", "--jobs", "1", "--curves", "curves.csv"])
must([brio] + sweep + ["--shard", "1/2", "--csv", "part1.csv"])
must([brio] + sweep + ["--shard", "2/2", "--csv", "part2.csv"])
must([brio, "sim", "--maze", "two-holes", "--tilt", "0,3", "--seconds", "1", "--trace", "trace.csv"])

# each kind: the base file, the command that reads a mutant (MUTANT in it), whether the command may change it
kinds = [
    ("maze", "classic.maze", [brio, "maze", "check", "MUTANT"], False),
    ("maze-areas", "areas.maze", [brio, "sim", "--maze", "MUTANT", "--tilt", "1,1", "--seconds", "0.3"], False),
    ("agent", "agent.qcon", [brio, "eval", "--agent", "MUTANT", "--starts", "1", "--steps", "40"], False),
    ("committee", "areas.committee", [brio, "play", "--agent", "MUTANT", "--episodes", "1", "--maze", "areas.maze"],
     False),
    ("checkpoint", "base.ckpt", [brio, "train", "--seed", "2", "--trials", "9", "--steps", "60", "--keep-going",
                                 "--resume", "MUTANT", "--out", "resumed.qcon"], True),
    ("journal", "journal.csv", [brio] + sweep + ["--journal", "MUTANT", "--csv", "out.csv"], True),
    ("shard-part", "part1.csv", [brio, "sweep", "merge", "MUTANT", "part2.csv", "--csv", "merged.csv"], False),
    ("curve", "curve.csv", [brio, "plot", "--curves", "MUTANT", "--png", "plot.png"], False),
    ("sweep-curves", "curves.csv", [brio, "plot", "--curves", "MUTANT", "--png", "plot.png"], False),
]
if view:
    kinds.append(("trace", "trace.csv", [view, "--offscreen", "--maze", "two-holes", "--trace", "MUTANT", "--png",
                                         "frame.png", "--size", "160x90"], False))
inputs = ["classic.maze", "areas.maze", "agent.qcon", "areas.committee", "base.ckpt", "journal.csv", "part1.csv",
          "part2.csv", "curve.csv", "curves.csv", "trace.csv"]
originals = {p: digest(path(p)) for p in inputs}
for kind, base, cmd, writes in kinds:
    data = open(path(base), "rb").read()
    for i in range(args.per_kind):
        if over_budget():
            break
        mutant = mutate(data)
        if i % 2 == 1:
            mutant = reseal(mutant)
        name = f"m-{kind}-{i}{os.path.splitext(base)[1]}"
        open(path(name), "wb").write(mutant)
        rc, err = run([a if a != "MUTANT" else name for a in cmd])
        kept = [(path(p), originals[p]) for p in inputs]
        if not writes:
            kept.append((path(name), digest(path(name))))
        tally(kind, rc, err, name if rc == 2 and "MUTANT" in cmd else None, kept)
        os.remove(path(name))

# hostile values of typed options and settings: each refused naming the option, or accepted
values = ["0", "-1", "-0", "nan", "inf", "-inf", "1e308", "1e-320", "0x10", "1e9", "2000000000", "99999999999999999999",
          "", " ", "abc", "1,2", "\x1b[31m", "3.0000001"]
options = [["train", "--trials"], ["train", "--steps"], ["train", "--seed"], ["train", "--eval-starts"],
           ["train", "--servo"], ["train", "--alpha"], ["train", "--gamma"], ["train", "--advantage"],
           ["sim", "--maze", "two-holes", "--seconds"], ["sim", "--maze", "two-holes", "--tilt"],
           ["play", "--episodes"], ["eval", "--agent", "agent.qcon", "--starts"]]
settings = ["step", "max-step", "servo", "alpha", "hidden", "gamma", "replay", "schedule", "noise", "keep", "start"]
for option in options:
    for v in values:
        if over_budget():
            break
        cmd = [brio] + option + [v]
        if option[0] == "train":
            cmd += ["--trials", "1", "--steps", "5"] if option[1] not in ("--trials", "--steps") else []
        if option[0] == "sim" and option[-1] == "--seconds":
            cmd += ["--tilt", "1,1"]
        if option[0] == "sim" and option[-1] == "--tilt":
            cmd += ["--seconds", "0.1"]
        rc, err = run(cmd)
        tally("cli-values", rc, err, option[-1] if rc == 2 else None)
for setting in settings:
    for v in values:
        if over_budget():
            break
        rc, err = run([brio, "train", "--set", f"{setting}={v}", "--trials", "1", "--steps", "5"])
        tally("cli-settings", rc, err, setting if rc == 2 else None)

# outputs that collide with inputs, FIFOs and folders: refused before any work, nothing replaced
os.mkfifo(path("fifo"))
os.mkdir(path("folder"))
open(path("folder/keep.txt"), "w").write("a file of the user's\n")
os.link(path("agent.qcon"), path("agent-link.qcon"))
os.symlink(path("classic.maze"), path("maze-link.maze"))
collisions = [
    [brio, "train", "--trials", "2", "--out", "agent.qcon", "--log", "agent.qcon"],
    [brio, "train", "--trials", "2", "--out", "fifo"],
    [brio, "train", "--trials", "2", "--out", "folder"],
    [brio, "train", "--trials", "2", "--out", "R", "--run-dir", "R"],
    [brio, "eval", "--agent", "agent.qcon", "--starts", "1", "--log", "agent-link.qcon"],
    [brio, "maze", "regions", "classic.maze", "--out", "maze-link.maze"],
    [brio, "maze", "regions", "classic.maze", "--out", "fifo"],
    [brio, "play", "--agent", "areas.committee", "--episodes", "1", "--trace", "areas.maze"],
    [brio, "sim", "--maze", "classic.maze", "--tilt", "1,1", "--seconds", "0.1", "--trace", "classic.maze"],
    [brio, "sim", "--maze", "classic.maze", "--tilt", "1,1", "--seconds", "0.1", "--trace", "fifo"],
    [brio] + sweep + ["--journal", "journal.csv", "--csv", "journal.csv"],
    [brio] + sweep + ["--csv", "folder"],
    [brio, "sweep", "merge", "part1.csv", "part2.csv", "--csv", "part2.csv"],
    [brio, "plot", "--curves", "curve.csv", "--png", "curve.csv"],
    [brio, "train", "--trials", "2", "--checkpoint", "base.ckpt"],
    [brio, "train", "--trials", "2", "--resume", "base.ckpt", "--out", "base.ckpt"],
]
if view:
    collisions.append([view, "--offscreen", "--maze", "two-holes", "--trace", "trace.csv", "--png", "trace.csv"])
    collisions.append([view, "--offscreen", "--maze", "two-holes", "--trace", "trace.csv", "--frames", "folder"])
watched = inputs + ["fifo", "folder", "agent-link.qcon", "maze-link.maze"]
for cmd in collisions:
    if over_budget():
        break
    before = {p: digest(path(p)) for p in watched}
    rc, err = run(cmd)
    tally("collisions", rc, err, None, [(path(p), before[p]) for p in watched])
    if rc == 0:
        counts["collisions"]["other"] += 1
        print(f"hostile-run: collisions: accepted: {' '.join(cmd[1:])}", file=sys.stderr)

seconds = time.monotonic() - started
total = {k: sum(c[k] for c in counts.values()) for k in next(iter(counts.values()))}
print(f"{'kind':14} {'tried':>6} {'exit 0':>7} {'exit 1':>7} {'exit 2':>7} {'other':>6} {'crash':>6} {'hang':>5} "
      f"{'unclear':>8} {'lost':>5}")
for kind, c in list(counts.items()) + [("total", total)]:
    print(f"{kind:14} {c['tried']:6} {c['exit_0']:7} {c['exit_1']:7} {c['exit_2']:7} {c['other']:6} {c['crashes']:6} "
          f"{c['hangs']:5} {c['unclear']:8} {c['data_lost']:5}")
print(f"{seconds:.0f} s{' (stopped at the budget)' if over_budget() else ''}, seed {args.seed}, "
      f"{args.per_kind} mutants per file kind{'' if view else '; no brio-view: traces untried'}")
if args.json:
    tmp = args.json + ".part"
    with open(tmp, "w") as f:
        json.dump({"counts": counts, "total": total, "seconds": round(seconds, 1), "seed": args.seed,
                   "per_kind": args.per_kind}, f, indent=2)
    os.replace(tmp, args.json)
shutil.rmtree(work, ignore_errors=True)
bad = total["crashes"] + total["hangs"] + total["other"] + total["unclear"] + total["data_lost"]
sys.exit(1 if bad else 0)
EOF_PY
