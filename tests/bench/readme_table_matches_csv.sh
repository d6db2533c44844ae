#!/bin/sh
# The README's speed and accuracy table is what tools/bench-readme-table.py makes of the
# committed docs/bench-methods.csv, so no number in it is edited by hand; and the committed
# chart and JSON are there beside the CSV.
# usage: readme_table_matches_csv.sh SOURCE_DIR
set -u
src=$1
status=0
for f in docs/bench-methods.csv docs/bench-methods.json docs/bench-methods.png; do
  if [ -s "$src/$f" ]; then echo "ok:   $f committed"; else echo "FAIL: $f missing"; status=1; fi
done
python3 "$src/tools/bench-readme-table.py" --check "$src/README.md" "$src/docs/bench-methods.csv" || status=1
exit $status
