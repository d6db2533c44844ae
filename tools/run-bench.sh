#!/bin/sh
# Measures the reflection pass (osgrt-bench over every bundled scene with mirrors and every
# intersection method) and writes docs/bench-methods.csv, .json and .png, and the README's
# table from the CSV. Arguments go to osgrt-bench (e.g. --frames 9 --options depth=2).
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${OSGRT_BUILD_DIR:-$repo/build}

if [ ! -f "$build/CMakeCache.txt" ]; then
  sh "$repo/tools/configure-and-build.sh"
fi
cmake --build "$build" --target osgrt-bench osgdb_raytrace
. "$build/osgrt-env.sh"
osgrt-bench --csv "$repo/docs/bench-methods.csv" --json "$repo/docs/bench-methods.json" "$@"
# The plot needs matplotlib (Debian: python3-matplotlib), which a python3 earlier on PATH (a
# virtual environment, pyenv) may lack.
python=python3
if ! python3 -c "import matplotlib" 2>/dev/null && [ -x /usr/bin/python3 ]; then
  python=/usr/bin/python3
fi
"$python" "$repo/tools/plot-bench.py" "$repo/docs/bench-methods.csv" "$repo/docs/bench-methods.png"
python3 "$repo/tools/bench-readme-table.py" "$repo/README.md" "$repo/docs/bench-methods.csv"
echo "run-bench: wrote docs/bench-methods.csv, .json, .png and the table in README.md"
