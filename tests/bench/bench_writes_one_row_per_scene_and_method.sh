#!/bin/sh
# osgrt-bench at a tiny size with one frame: the CSV and JSON hold exactly one row per bundled
# scene with mirrors and per intersection method (and the default method with
# disable=shared-vertices, the precision variant), every timing, ray count and rate finite and
# positive, every error finite and >= 0, no GL error, and the machine and GL renderer recorded.
# No timing threshold: the numbers' size depends on the machine. Accuracy does not: every row's
# first-hit disagreement, mirror RMSE and mirror bad fraction against the reference stay within
# twice what its scene measured with the worst of the five methods (ACCURACY below); a method
# that never hits fails them (mutation test mutation.bench_writes_one_row_per_scene_and_method.*).
# usage: bench_writes_one_row_per_scene_and_method.sh BENCH
set -u
bench=$1
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
"$bench" --size 40x30 --frames 1 --csv "$work/bench.csv" --json "$work/bench.json" || {
  echo "FAIL: osgrt-bench exited $?"; exit 1; }
python3 - "$work/bench.csv" "$work/bench.json" <<'PY'
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
document = json.load(open(sys.argv[2]))
failures = []
def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)
# The bundled scenes with mirrors (scenes/README.md); lit-quad.osgt has none.
scenes = {"animated-mirror.osgt", "animated-shapes.osgt", "cornell-box.osgt",
          "curved-mirror-textures.osgt", "default.osgt", "facing-mirrors.osgt",
          "instanced-shapes.osgt", "several-lights.osgt", "sixteen-textures.osgt"}
pairs = [(r["scene"], r["method"]) for r in rows]
methods = {r["method"] for r in rows}
check({"barycentric", "geometric"} <= methods, "both intersection methods measured: %s" % sorted(methods))
check(len(pairs) == len(set(pairs)), "no scene and method twice")
check(set(pairs) == {(s, m) for s in scenes for m in methods},
      "one row per scene with mirrors and method (%d rows)" % len(rows))
check(len(document["rows"]) == len(rows), "the JSON has the CSV's rows")
positive = ["frame_ms_median", "frame_ms_min", "frame_ms_max", "pass_ms_median", "pass_ms_min",
            "pass_ms_max", "plain_frame_ms_median", "frame_ratio", "wall_frame_ms_median",
            "mirror_pixels", "reflection_rays", "rays_per_s", "first_rays_per_s",
            "compared_pixels"]
errors = ["hit_disagreement", "drawable_disagreement", "t_rel_error_median", "t_rel_error_max",
          "image_rmse", "image_p99", "image_bad_fraction"]
for r in rows:
    name = r["scene"] + " " + r["method"]
    bad = [c for c in positive if not (math.isfinite(float(r[c])) and float(r[c]) > 0)]
    check(not bad, name + ": finite positive " + (", ".join(bad) if bad else "speed and ray counts"))
    bad = [c for c in errors if not (math.isfinite(float(r[c])) and float(r[c]) >= 0)]
    check(not bad, name + ": finite errors " + (", ".join(bad) if bad else ">= 0"))
    check(float(r["reflection_rays"]) >= float(r["mirror_pixels"]), name + ": rays >= mirror pixels")
    check(r["gl_errors"] == "0", name + ": no GL error")
    check(r["gl_renderer"] != "" and r["cpu"] != "" and int(r["cores"]) > 0,
          name + ": GL renderer and machine recorded")
check(document["environment"]["gl_renderer"] == rows[0]["gl_renderer"], "JSON environment")
# Accuracy against the reference, measured on llvmpipe at 40x30, one frame: per scene the largest
# over the five methods. The bound is twice that (0 stays 0), except that the RMSE and p99 of a
# scene measured below float rounding of a colour may reach 1e-5 (2^-17 is 7.6e-6).
FLOAT_ROUNDING = 1e-5
ACCURACY = {
    "animated-mirror.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 9.44e-08, "image_p99": 2.38e-07, "image_bad_fraction": 0},
    "animated-shapes.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 0.0296, "image_p99": 0.328, "image_bad_fraction": 0.0215},
    "cornell-box.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 1.14e-06, "image_p99": 3.99e-06, "image_bad_fraction": 0},
    "curved-mirror-textures.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 5.97e-05, "image_p99": 0.000314, "image_bad_fraction": 0},
    "default.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 0.0154, "image_p99": 0.152, "image_bad_fraction": 0.0212},
    "facing-mirrors.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 3.66e-08, "image_p99": 1.49e-07, "image_bad_fraction": 0},
    "instanced-shapes.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 3.66e-08, "image_p99": 1.79e-07, "image_bad_fraction": 0},
    "several-lights.osgt": {"hit_disagreement": 0, "drawable_disagreement": 0, "image_rmse": 1.07e-07, "image_p99": 7.75e-07, "image_bad_fraction": 0},
    "sixteen-textures.osgt": {"hit_disagreement": 0.0167, "drawable_disagreement": 0, "image_rmse": 1.53e-05, "image_p99": 9.4e-05, "image_bad_fraction": 0},
}
# The table was measured with float normals. The default shared-vertex layout keeps them as
# 16-bit octahedral codes (at most 0.0073 degrees off, pack.shared_vertices_store_each_vertex_once),
# which moves a lit colour by up to about 1.3e-4: its rows' RMSE and p99 may reach that, 1/30 of
# an 8-bit step; the rows with disable=shared-vertices keep the float-rounding floor.
OCTAHEDRAL_ROUNDING = 1.3e-4
def bound(column, measured, options):
    floor = 0.0
    if column in ("image_rmse", "image_p99"):
        floor = FLOAT_ROUNDING if "disable=shared-vertices" in options else OCTAHEDRAL_ROUNDING
    return max(2 * measured, floor)
for r in rows:
    name = r["scene"] + " " + r["method"]
    bounds = ACCURACY.get(r["scene"], {})
    over = ["%s %.4g > %.4g" % (c, float(r[c]), bound(c, m, r["options"]))
            for c, m in sorted(bounds.items())
            if not float(r[c]) <= bound(c, m, r["options"])]
    check(bounds and not over, name + ": accuracy within twice the measured " +
          (", ".join(over) if over else "(" + ", ".join(sorted(bounds)) + ")"))
sys.exit(1 if failures else 0)
PY
