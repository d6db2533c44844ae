#!/bin/sh
# osgrt-bench --scaling on two tiny sizes, one frame: the CSV and JSON have one row per size and
# acceleration structure with the documented columns, no GL error, every mirror pixel (the
# scaling scene's mirror fills the image) read back as a reflection ray, and Embree's first hits
# equal the GPU's (debug=first-hit) for at least 99% of them. Not a timing test.
set -eu
bench=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$bench" --scaling 200,1000 --size 64x48 --frames 1 --embree-seconds 0 \
  --scaling-dir "$work/scenes" --csv "$work/scaling.csv" --json "$work/scaling.json"
python3 - "$work/scaling.csv" "$work/scaling.json" <<'PY'
import csv, json, math, sys

expected = ["requested_triangles", "triangles", "accel", "options", "width", "height",
            "reduced_size", "frames", "frame_ms_median", "reflection_pass_ms",
            "reflection_rays", "gpu_rays_per_s", "embree_rays", "embree_threads",
            "embree_rays_per_s", "gpu_over_embree", "packed_bytes_per_triangle", "bvh_build_ms",
            "embree_build_ms", "first_hit_agreement", "gl_errors", "gl_renderer"]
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
                   "packed_bytes_per_triangle", "embree_build_ms"):
        value = float(r[column])
        if not (math.isfinite(value) and value > 0):
            failures.append("%s: %s = %s" % (name, column, r[column]))
with open(sys.argv[2]) as f:
    data = json.load(f)
if len(data["rows"]) != len(rows) or "ratios" not in data or "gl_renderer" not in data["environment"]:
    failures.append("JSON does not hold the CSV's rows, the ratios and the renderer")
for failure in failures:
    print("FAILED", failure)
print("checked %d rows (%s)" % (len(rows), ", ".join(accels)))
sys.exit(1 if failures else 0)
PY
