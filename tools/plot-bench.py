#!/usr/bin/env python3
"""Draws osgrt-bench's CSV: reflection-ray speed against accuracy, one point per scene and
intersection method. Each scene's Pareto front (the methods no other method beats in both
speed and accuracy on that scene) is ringed and joined: scenes differ in cost by orders of
magnitude, so only methods on the same scene compete. Two panels: against the first-hit
disagreement with the CPU reference tracer, and against the image error (RMSE) over the
mirror pixels.

usage: plot-bench.py BENCH.csv OUT.png
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator, PercentFormatter  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_csv import read_rows  # noqa: E402

MARKERS = "osD^vP*Xh<>"


def pareto_front(points):
    """Indices of the points (speed, error) that no other point dominates: at least as fast
    and at most as wrong, and better in one of the two. Sorted by error."""
    front = []
    for i, (speed, error) in enumerate(points):
        dominated = any(
            s >= speed and e <= error and (s > speed or e < error)
            for j, (s, e) in enumerate(points) if j != i)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][1])


def draw_panel(axes, rows, error_column, error_label, scenes, methods, percent=False):
    points = [(row["rays_per_s"] / 1e3, row[error_column]) for row in rows]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for row, (speed, error) in zip(rows, points):
        axes.scatter(error, speed, s=46,
                     marker=MARKERS[scenes.index(row["scene"]) % len(MARKERS)],
                     color=colours[methods.index(row["method"]) % len(colours)],
                     edgecolors="black", linewidths=0.4, zorder=3)
    for scene in scenes:
        indices = [i for i, row in enumerate(rows) if row["scene"] == scene]
        front = [indices[i] for i in pareto_front([points[i] for i in indices])]
        axes.plot([points[i][1] for i in front], [points[i][0] for i in front],
                  color="black", linestyle="--", linewidth=0.8, zorder=2)
        axes.scatter([points[i][1] for i in front], [points[i][0] for i in front], s=150,
                     facecolors="none", edgecolors="black", linewidths=1, zorder=4)
    axes.set_yscale("log")
    axes.xaxis.set_major_locator(MaxNLocator(5))
    if percent:
        axes.xaxis.set_major_formatter(PercentFormatter(xmax=1))
    axes.set_xlabel(error_label)
    axes.set_ylabel("reflection rays per second (thousands, log scale)")
    axes.grid(True, alpha=0.3)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    rows = read_rows(argv[1])
    if not rows:
        sys.stderr.write("plot-bench.py: no rows in %s\n" % argv[1])
        return 1
    scenes = sorted({row["scene"] for row in rows})
    methods = sorted({row["method"] for row in rows})

    figure, panels = plt.subplots(1, 2, figsize=(12, 5.2))
    draw_panel(panels[0], rows, "hit_disagreement",
               "first reflection hits differing from the CPU reference", scenes, methods,
               percent=True)
    draw_panel(panels[1], rows, "image_rmse",
               "image RMSE over the mirror pixels against the CPU reference", scenes, methods)

    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    handles = [plt.Line2D([], [], linestyle="", marker="o", color=colours[i % len(colours)],
                          label="method=" + method) for i, method in enumerate(methods)]
    handles += [plt.Line2D([], [], linestyle="", marker=MARKERS[i % len(MARKERS)],
                           color="grey", label=scene) for i, scene in enumerate(scenes)]
    handles.append(plt.Line2D([], [], color="black", linestyle="--", marker="o",
                              markerfacecolor="none", markersize=11,
                              label="Pareto front of a scene"))
    figure.legend(handles=handles, loc="center right", fontsize=8, frameon=False)

    first = rows[0]
    figure.suptitle("osgRaytrace reflection pass: speed against accuracy (%s)"
                    % first["gl_renderer"])
    figure.text(0.01, 0.01,
                "%s, %d hardware threads; %dx%d, depth %d, median of %d frames; GL %s.\n"
                "Rays: the first reflection ray of every mirror pixel and each bounce, "
                "over the reflection pass's time (glFinish fences)."
                % (first["cpu"], int(first["cores"]), int(first["width"]), int(first["height"]),
                   int(first["depth"]), int(first["frames"]), first["gl_version"]),
                fontsize=7)
    figure.subplots_adjust(left=0.06, right=0.83, bottom=0.16, top=0.9, wspace=0.25)
    figure.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
