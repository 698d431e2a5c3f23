#!/usr/bin/env python3
"""Converts the measured BRIO board layouts (shared/data/brio-board-layouts.json) into brio maze files.

usage: scripts/convert-board-layouts.py LAYOUTS.json OUTDIR
Writes OUTDIR/classic.maze (40 holes), medium.maze (16) and easy.maze (8). The start is the first waypoint of the
marked path and the goal its last, with a 10 mm capture radius. Walls keep the measured 5 mm thickness; their
height (12 mm) and the frame (10 mm thick, 12 mm high) are our estimates, not measurements.
The shipped files then get their learning areas from the project's own subdivision, appended in place:
  brio maze regions OUTDIR/NAME.maze --out NAME.maze && mv NAME.maze OUTDIR/NAME.maze
"""
import json
import os
import sys

BOARDS = [("classic", "hard", "the classic 40-hole BRIO Labyrinth"),
          ("medium", "medium", "the 16-hole BRIO Labyrinth board"),
          ("easy", "easy", "the 8-hole BRIO Labyrinth board")]


def fmt(v):
    return repr(float(v))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data = json.load(open(sys.argv[1]))
    about = data["about"]
    w, d = about["field_m"]
    for name, key, what in BOARDS:
        board = data[key]
        lines = ["brio-maze 1",
                 f"# {what}, converted by scripts/convert-board-layouts.py from the measured layout '{key}'.",
                 "# Units: metres, board frame (origin at a field corner, x along the 0.276 m side).",
                 f"name {name}",
                 f"source {about['source']}",
                 f"field {fmt(w)} {fmt(d)}",
                 "frame 0.01 0.012",
                 f"wall-size {fmt(2 * about['wall_half_thickness_m'])} 0.012",
                 f"hole-radius {fmt(about['hole_radius_m'])}",
                 f"start {fmt(board['waypoints'][0][0])} {fmt(board['waypoints'][0][1])}",
                 f"goal {fmt(board['waypoints'][-1][0])} {fmt(board['waypoints'][-1][1])} 0.01",
                 "", "# walls parallel to x, then parallel to y: x0 y0 x1 y1"]
        for x0, x1, y in board["walls_h"]:
            lines.append(f"wall {fmt(x0)} {fmt(y)} {fmt(x1)} {fmt(y)}")
        for y0, y1, x in board["walls_v"]:
            lines.append(f"wall {fmt(x)} {fmt(y0)} {fmt(x)} {fmt(y1)}")
        lines += ["", "# holes: x y"]
        lines += [f"hole {fmt(x)} {fmt(y)}" for x, y in board["holes"]]
        lines += ["", "# the marked path, start to finish"]
        lines += [f"path {fmt(x)} {fmt(y)}" for x, y in board["waypoints"]]
        with open(os.path.join(sys.argv[2], name + ".maze"), "w") as out:
            out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
