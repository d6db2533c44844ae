#!/usr/bin/env python3
"""Draws osgrt-bench's scaling measurement (the JSON written by --scaling) as a PNG.

Left: the reflection pass's time against the scene's triangle count, log-log, one line per
acceleration structure. Right: reflection rays per second of the GPU path per accel and of the
Embree CPU anchor on the same rays, single-ray (rtcIntersect1) and in packets of 8
(rtcIntersect8, where the JSON has them). With --repeat's columns each point is the median of
the repetitions and its error bar their min-max. The title names the machine and the GL
renderer the numbers come from; points measured at a smaller image, or whose first hits show
the driver cut the work short, are marked as such.

usage: tools/plot-scaling.py bench-scaling.json bench-scaling.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {"spheres": "o", "bvh": "s"}


def spread(rows, column):
    """The error bars of `column` (distances below and above the median) from its _min and
    _max over the repetitions, or None for a JSON from before --repeat."""
    if not all(r.get("repeats") and r.get(column + "_min") is not None for r in rows):
        return None
    return ([r[column] - r[column + "_min"] for r in rows],
            [r[column + "_max"] - r[column] for r in rows])


def draw(axes, x, rows, column, **style):
    axes.errorbar(x, [r[column] for r in rows], yerr=spread(rows, column), capsize=3, **style)


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        data = json.load(f)
    rows = data["rows"]
    if not rows:
        print("plot-scaling: %s has no rows" % argv[1], file=sys.stderr)
        return 1

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    for accel in sorted({r["accel"] for r in rows}):
        mine = sorted((r for r in rows if r["accel"] == accel), key=lambda r: r["triangles"])
        x = [r["triangles"] for r in mine]
        marker = MARKERS.get(accel, "^")
        draw(left, x, mine, "reflection_pass_ms", marker=marker, label=accel)
        draw(right, x, mine, "gpu_rays_per_s", marker=marker, label="GPU " + accel)
        for r in mine:
            notes = []
            if r.get("lower_bound"):
                notes.append("lower bound")
            if (r["width"], r["height"]) != (data["width"], data["height"]):
                notes.append("%dx%d" % (r["width"], r["height"]))
            if r["first_hit_agreement"] is not None and r["first_hit_agreement"] < 0.99:
                # The driver cut the shader's loops short (apps/osgrt-bench/README.md): the
                # time is a lower bound of the full work.
                notes.append("lower bound (%.0f%% hits right)" % (100 * r["first_hit_agreement"]))
            if notes:
                left.annotate("\n".join(notes), (r["triangles"], r["reflection_pass_ms"]),
                              textcoords="offset points", xytext=(-6, 6), ha="right",
                              fontsize=7)
    # Embree's rates per size: those beside the first structure's row at the main image size
    # (every structure's rows trace the same rays).
    main = [r for r in rows if (r["width"], r["height"]) == (data["width"], data["height"])]
    first = main[0]["accel"]
    anchor = sorted((r for r in main if r["accel"] == first), key=lambda r: r["triangles"])
    sizes = [r["triangles"] for r in anchor]
    draw(right, sizes, anchor, "embree_rays_per_s", marker="D", color="black",
         label="Embree rtcIntersect1, %d threads" % anchor[0]["embree_threads"])
    if all(r.get("embree8_rays_per_s") for r in anchor):
        draw(right, sizes, anchor, "embree8_rays_per_s", marker="D", color="grey",
             linestyle="--", label="Embree rtcIntersect8 (%s), %d threads" %
             ("native" if anchor[0]["embree8_native"] else "emulated",
              anchor[0]["embree_threads"]))

    for axes in (left, right):
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("triangles in the scene")
        axes.grid(True, which="both", alpha=0.3)
        axes.legend()
    left.set_ylabel("reflection pass, ms per frame (glFinish fences)")
    left.set_title("Reflection pass time, %dx%d" % (data["width"], data["height"]))
    right.set_ylabel("reflection rays per second")
    right.set_title("Reflection rays/s: GPU path and Embree on the same rays")
    env = data.get("environment", {})
    fig.suptitle("%s, %s hardware threads — GL renderer: %s, %s" %
                 (env.get("cpu", "?"), env.get("cores", "?"), env.get("gl_renderer", "?"),
                  env.get("gl_version", "?")), fontsize=9)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=100)
    print("plot-scaling: wrote %s" % argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
