#!/usr/bin/env python3
"""Draws a brio sweep summary (mean +- sd trials to learn per value) beside the thesis's numbers for the same table.

usage: plot-thesis-table.py SUMMARY.csv {4.1|4.2} OUT.png TITLE

The summary CSV is brio sweep --summary (columns in docs/learning.md); the thesis's means and sds are those of its
Table 4.1 (learning rate) and Table 4.2 (hidden units), section 4.2.3. Needs gnuplot; writes OUT.png atomically.
"""
import csv
import os
import subprocess
import sys
import tempfile

# the thesis's Table 4.1 (alpha: mean, sd) and Table 4.2 (H: mean, sd or None where it gives no sd)
THESIS = {
    "4.1": {0.01: (221.4, 43.4), 0.1: (120.8, 33.8), 0.2: (80.4, 30.2), 0.25: (66.4, 44.6), 0.3: (71.7, 40.6),
            0.4: (70.9, 55.2), 0.5: (200.4, 150.3), 0.7: (220.0, 260.1)},
    "4.2": {2: (820.0, 600.0), 3: (75.55, None), 4: (77.1, None), 10: (80.40, 30.12), 20: (110.56, None),
            40: (105.0, None)},
}


def main():
    if len(sys.argv) != 5 or sys.argv[2] not in THESIS:
        sys.exit(__doc__)
    summary, table, out, title = sys.argv[1:]
    thesis = THESIS[table]
    rows = list(csv.DictReader(open(summary)))
    if not rows or "stable_mean" not in rows[0]:
        sys.exit(f"{summary}: not a brio sweep --measure stable summary (no stable_mean column)")
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "data.txt")
        with open(data, "w") as f:
            for i, r in enumerate(rows):
                v = float(r["value"])
                t = thesis.get(v, (float("nan"), None))
                f.write(f'{i} "{r["value"]}" {r["stable_mean"]} {r["stable_sd"]} {r["greedy_mean"]} '
                        f'{r["greedy_sd"]} {t[0]} {t[1] if t[1] is not None else 0} "{r["stable_learnt"]}/{r["runs"]}"\n')
        png = os.path.join(tmp, "out.png")
        parameter = "learning rate alpha" if table == "4.1" else "hidden units H"
        script = f"""
set terminal pngcairo size 960,640 font 'DejaVu Sans,11'
set output '{png}'
set title '{title}'
set xlabel '{parameter}'
set ylabel 'trials to learn'
set key below vertical maxrows 3 box
set grid ytics
set offsets 0.5, 0.5, 0, 0
set yrange [0:*]
set key spacing 1.2
plot '{data}' using ($1-0.15):3:4:xtic(2) with yerrorbars pt 7 ps 1.3 lc rgb '#1f6fb4' title 'ours, stable: learnt trial (mean +- sd, the cap counted; label: runs that learnt)', \\
     '' using ($1-0.15):3:9 with labels offset 0,1.1 tc rgb '#1f6fb4' notitle, \\
     '' using 1:5:6 with yerrorbars pt 5 ps 1.1 lc rgb '#7a9a3a' title 'ours, first pass (mean +- sd, the cap counted)', \\
     '' using ($1+0.15):7:8 with yerrorbars pt 9 ps 1.5 lc rgb '#c0392b' title 'thesis Table {table} (mean +- sd where given)'
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
        _move(png, out)


def _move(src, dst):
    # a temp file beside the target, then a rename: the PNG appears whole or not at all
    tmp = dst + ".tmp"
    with open(src, "rb") as a, open(tmp, "wb") as b:
        b.write(a.read())
    os.replace(tmp, dst)


if __name__ == "__main__":
    main()
