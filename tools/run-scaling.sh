#!/bin/sh
# Runs osgrt-bench's scaling measurement (apps/osgrt-bench/README.md, "Scaling mode") and
# writes docs/bench-scaling.csv, .json and .png. The scene sizes are generated into the build
# folder. Environment: SIZES (default 1000,10000,100000,1000000), IMAGE (320x240), FRAMES (3),
# REPEAT (3: repetitions per size, GPU and Embree interleaved; the rows give their median, min
# and max), REDUCE_ABOVE / REDUCED_SIZE (accel=spheres above that many triangles at that image
# size; default 200000 at 80x60), OSGRT_BUILD_DIR (build).
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${OSGRT_BUILD_DIR:-$repo/build}
. "$build/osgrt-env.sh"
"$build/bin/osgrt-bench" --scaling "${SIZES:-1000,10000,100000,1000000}" \
  --size "${IMAGE:-320x240}" --frames "${FRAMES:-3}" --repeat "${REPEAT:-3}" \
  --reduce-above "${REDUCE_ABOVE:-200000}" --reduced-size "${REDUCED_SIZE:-80x60}" \
  --scaling-dir "$build/scaling-scenes" \
  --csv "$repo/docs/bench-scaling.csv" --json "$repo/docs/bench-scaling.json"
# The distribution's matplotlib (python3-matplotlib) when the python3 on PATH has none.
python=python3
$python -c 'import matplotlib' 2>/dev/null || python=/usr/bin/python3
$python "$repo/tools/plot-scaling.py" "$repo/docs/bench-scaling.json" "$repo/docs/bench-scaling.png"
python3 "$repo/tools/scaling-readme-summary.py" "$repo/README.md" "$repo/docs/bench-scaling.csv"
