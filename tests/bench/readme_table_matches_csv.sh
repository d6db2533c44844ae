#!/bin/sh
# The README's speed and accuracy tables are what tools/bench-readme-table.py makes of the
# committed docs/bench-methods.csv, and its scaling table and ratios what
# tools/scaling-readme-summary.py makes of docs/bench-scaling.csv, so no number in them is
# edited by hand; and the committed charts and JSON are there beside the CSVs.
# usage: readme_table_matches_csv.sh SOURCE_DIR
set -u
src=$1
status=0
for f in docs/bench-methods.csv docs/bench-methods.json docs/bench-methods.png \
    docs/bench-scaling.csv docs/bench-scaling.json docs/bench-scaling.png; do
  if [ -s "$src/$f" ]; then echo "ok:   $f committed"; else echo "FAIL: $f missing"; status=1; fi
done
python3 "$src/tools/bench-readme-table.py" --check "$src/README.md" "$src/docs/bench-methods.csv" || status=1
python3 "$src/tools/scaling-readme-summary.py" --check "$src/README.md" "$src/docs/bench-scaling.csv" ||
  status=1
exit $status
