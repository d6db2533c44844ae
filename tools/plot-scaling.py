#!/usr/bin/env python3
"""Draws osgrt-bench's scaling measurement (the JSON written by --scaling) as a PNG.

Left: the reflection pass's time against the scene's triangle count, log-log, one line per
acceleration structure. Right: reflection rays per second of the GPU path per accel and of the
Embree single-ray CPU anchor on the same rays. The title names the machine and the GL renderer
the numbers come from; points measured at a smaller image or capped are marked as such.

usage: tools/plot-scaling.py bench-scaling.json bench-scaling.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {"spheres": "o", "bvh": "s"}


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
        left.plot(x, [r["reflection_pass_ms"] for r in mine], marker=marker, label=accel)
        right.plot(x, [r["gpu_rays_per_s"] for r in mine], marker=marker, label="GPU " + accel)
        for r in mine:
            notes = []
            if r.get("lower_bound"):
                notes.append("lower bound")
            if (r["width"], r["height"]) != (data["width"], data["height"]):
                notes.append("%dx%d" % (r["width"], r["height"]))
            if notes:
                left.annotate(", ".join(notes), (r["triangles"], r["reflection_pass_ms"]),
                              textcoords="offset points", xytext=(4, 4), fontsize=7)
    sizes = sorted({r["triangles"]: r for r in rows}.values(), key=lambda r: r["triangles"])
    right.plot([r["triangles"] for r in sizes], [r["embree_rays_per_s"] for r in sizes],
               marker="D", color="black",
               label="Embree rtcIntersect1, %d threads" % sizes[0]["embree_threads"])

    for axes in (left, right):
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("triangles in the scene")
        axes.grid(True, which="both", alpha=0.3)
        axes.legend()
    left.set_ylabel("reflection pass, ms per frame (GL timer query)")
    left.set_title("Reflection pass time, %dx%d" % (data["width"], data["height"]))
    right.set_ylabel("reflection rays per second")
    right.set_title("Reflection rays/s: GPU path and Embree on the same rays")
    fig.suptitle("%s — GL renderer: %s" % (data.get("machine", "?"), data.get("gl_renderer", "?")),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=100)
    print("plot-scaling: wrote %s" % argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
