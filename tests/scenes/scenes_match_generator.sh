#!/bin/sh
# The committed scenes/*.osgt must be exactly what osgrt-make-scenes writes, so a
# scene is reviewed as code (scenes/generator) and never edited by hand.
set -eu
generator=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$generator" "$tmp" >/dev/null
status=0
for f in "$tmp"/*.osgt; do
  name=$(basename "$f")
  if ! cmp -s "$f" "$OSGRT_SOURCE_DIR/scenes/$name"; then
    echo "scenes/$name differs from the generator's output (run: osgrt-make-scenes scenes)"
    status=1
  else
    echo "scenes/$name matches the generator"
  fi
done
exit $status
