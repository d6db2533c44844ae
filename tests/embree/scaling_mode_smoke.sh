#!/bin/sh
# osgrt-bench --scaling on two tiny sizes, one frame, two repetitions: the CSV and JSON have one
# row per size and acceleration structure with the documented columns, no GL error, every mirror
# pixel (the scaling scene's mirror fills the image) read back as a reflection ray, Embree's
# first hits equal the GPU's (debug=first-hit) for at least 99% of them and its packets'
# (rtcIntersect8) its single rays' for all; every rate and ratio is a median within its min and
# max over 2 repetitions, and the ratios are the rates' (per repetition, so within the spread
# the rates allow); each row's traversal counts per ray are those of its structure (bvh and its
# speed-up variants: steps, node fetches and triangle tests; spheres: no node fetches), and
# bvh-without-stack-links fetches more nodes than bvh (a pop fetches again) with the same steps
# and triangle tests; the structures' pass times over bvh's (taken turns frame by frame) are
# ordered and bvh's own is 1. Not a timing test.
set -eu
bench=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$bench" --scaling 200,1000 --size 64x48 --frames 1 --repeat 2 --embree-seconds 0 \
  --scaling-dir "$work/scenes" --csv "$work/scaling.csv" --json "$work/scaling.json"
python3 - "$work/scaling.csv" "$work/scaling.json" <<'PY'
import csv, json, math, sys

expected = ["requested_triangles", "triangles", "accel", "options", "width", "height",
            "reduced_size", "frames", "frame_ms_median", "reflection_pass_ms",
            "reflection_rays", "gpu_rays_per_s", "embree_rays", "embree_threads",
            "embree_rays_per_s", "gpu_over_embree", "packed_bytes_per_triangle", "bvh_build_ms",
            "embree_build_ms", "first_hit_agreement", "gl_errors", "repeats",
            "gpu_rays_per_s_min", "gpu_rays_per_s_max", "embree_rays_per_s_min",
            "embree_rays_per_s_max", "gpu_over_embree_min", "gpu_over_embree_max",
            "embree8_rays_per_s", "embree8_rays_per_s_min", "embree8_rays_per_s_max",
            "gpu_over_embree8", "gpu_over_embree8_min", "gpu_over_embree8_max", "embree8_native",
            "embree8_first_hit_agreement", "steps_per_ray", "node_fetches_per_ray",
            "triangle_tests_per_ray", "pass_over_bvh", "pass_over_bvh_min", "pass_over_bvh_max",
            "gl_renderer"]
with open(sys.argv[1]) as f:
    reader = csv.DictReader(f)
    rows = list(reader)
    missing = [c for c in expected if c not in reader.fieldnames]
failures = []
if missing:
    failures.append("CSV lacks columns %s" % missing)
accels = sorted({r["accel"] for r in rows})
if not accels or len(rows) != 2 * len(accels):
    failures.append("%d rows for accels %s: expected 2 sizes x each accel" % (len(rows), accels))
for r in rows:
    name = "%s triangles, %s" % (r["triangles"], r["accel"])
    if int(r["requested_triangles"]) == 1000 and abs(int(r["triangles"]) - 1000) > 200:
        failures.append("%s: not about 1000 triangles" % name)
    if int(r["gl_errors"]) != 0:
        failures.append("%s: %s GL errors" % (name, r["gl_errors"]))
    if int(r["embree_rays"]) != 64 * 48:
        failures.append("%s: %s rays read back, the mirror fills 64x48" % (name, r["embree_rays"]))
    if not float(r["first_hit_agreement"]) >= 0.99:
        failures.append("%s: Embree and GPU first hits agree for only %s" %
                        (name, r["first_hit_agreement"]))
    for column in ("reflection_pass_ms", "gpu_rays_per_s", "embree_rays_per_s",
                   "embree8_rays_per_s", "gpu_over_embree", "gpu_over_embree8",
                   "packed_bytes_per_triangle", "embree_build_ms"):
        for suffix in ("", "_min", "_max"):
            if column + suffix not in r:
                continue
            value = float(r[column + suffix])
            if not (math.isfinite(value) and value > 0):
                failures.append("%s: %s = %s" % (name, column + suffix, r[column + suffix]))
    if int(r["repeats"]) != 2:
        failures.append("%s: repeats = %s, ran with --repeat 2" % (name, r["repeats"]))
    for column in ("reflection_pass_ms", "gpu_rays_per_s", "embree_rays_per_s",
                   "embree8_rays_per_s", "gpu_over_embree", "gpu_over_embree8"):
        low, mid, high = (float(r[column + s]) for s in ("_min", "", "_max"))
        if not low <= mid <= high:
            failures.append("%s: %s not min <= median <= max: %s <= %s <= %s"
                            % (name, column, low, mid, high))
    # Each repetition's ratio is its GPU rate over its Embree rate, so the ratios lie within
    # what the rates' spreads allow.
    for ratio, embree in (("gpu_over_embree", "embree_rays_per_s"),
                          ("gpu_over_embree8", "embree8_rays_per_s")):
        lowest = float(r["gpu_rays_per_s_min"]) / float(r[embree + "_max"])
        highest = float(r["gpu_rays_per_s_max"]) / float(r[embree + "_min"])
        for suffix in ("_min", "", "_max"):
            value = float(r[ratio + suffix])
            if not lowest * (1 - 1e-4) <= value <= highest * (1 + 1e-4):
                failures.append("%s: %s = %s outside %s..%s" % (name, ratio + suffix, value,
                                                               lowest, highest))
    if r["embree8_native"] not in ("0", "1"):
        failures.append("%s: embree8_native = %s" % (name, r["embree8_native"]))
    if float(r["embree8_first_hit_agreement"]) != 1.0:
        failures.append("%s: Embree's packets find the single rays' first hits for only %s" %
                        (name, r["embree8_first_hit_agreement"]))
by_key = {(r["triangles"], r["accel"]): r for r in rows}
for r in rows:
    name = "%s triangles, %s" % (r["triangles"], r["accel"])
    steps, fetches, tests = (float(r[c]) for c in ("steps_per_ray", "node_fetches_per_ray",
                                                    "triangle_tests_per_ray"))
    bvh = r["accel"].startswith("bvh")
    if not (steps >= 1 and tests >= 1 and (fetches >= 1 if bvh else fetches == 0)):
        failures.append("%s: traversal counts per ray %s, %s, %s" % (name, steps, fetches, tests))
    if r["accel"] == "bvh-without-stack-links":
        base = by_key.get((r["triangles"], "bvh"))
        if base is None or not (float(base["node_fetches_per_ray"]) < fetches and
                                float(base["steps_per_ray"]) == steps and
                                float(base["triangle_tests_per_ray"]) == tests):
            failures.append("%s: counts do not differ from bvh's by the pops' fetches" % name)
    # The structures at one image size take turns in one viewer: each has its pass time over
    # bvh's from the same repetitions, bvh itself exactly 1.
    over = [float(r["pass_over_bvh" + s]) for s in ("_min", "", "_max")]
    if r["accel"] == "bvh" and over != [1.0, 1.0, 1.0]:
        failures.append("%s: pass_over_bvh %s, not 1" % (name, over))
    if r["accel"].startswith("bvh-without-") and not 0 < over[0] <= over[1] <= over[2]:
        failures.append("%s: pass_over_bvh %s" % (name, over))
if not any(r["accel"] == "bvh-without-stack-links" for r in rows):
    failures.append("no row with the stack-links speed-up disabled")
with open(sys.argv[2]) as f:
    data = json.load(f)
if len(data["rows"]) != len(rows) or "ratios" not in data or "gl_renderer" not in data["environment"]:
    failures.append("JSON does not hold the CSV's rows, the ratios and the renderer")
else:
    ratios = data["ratios"]
    for key in ("gpu_over_embree", "gpu_over_embree8"):
        if not (isinstance(ratios.get(key), (int, float)) and ratios[key] > 0):
            failures.append("JSON ratios: %s = %s" % (key, ratios.get(key)))
    # A note per size with both ratios.
    if sum("rtcIntersect8" in note for note in ratios["notes"]) != 2:
        failures.append("JSON ratios: not one note with the packets' ratio per size: %s"
                        % ratios["notes"])
for failure in failures:
    print("FAILED", failure)
print("checked %d rows (%s)" % (len(rows), ", ".join(accels)))
sys.exit(1 if failures else 0)
PY
