#!/bin/sh
# every_patch_has_a_test: each patch in osg-patches/series (and pending/series) must be named, by its file name,
# in a file under tests/ (a comment in the test that proves it), so no patch goes untested
# and a reader of a test knows which patch it guards.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
series="$source_dir/osg-patches/series"
self="$here/$(basename "$0")"

status=0
# osg-patches/pending/series (not yet packaged) is held to the same rule.
pending="$source_dir/osg-patches/pending/series"
[ -f "$pending" ] || pending=""
for p in $(sed -e 's/#.*//' "$series" $pending | awk 'NF { print $1 }'); do
  # This script names no patch itself, but skip it anyway so it can never vouch for one.
  tests=$(grep -rlF -- "$p" "$source_dir/tests" | while read -r f; do
            [ "$(cd "$(dirname "$f")" && pwd)/$(basename "$f")" = "$self" ] || echo "${f#"$source_dir"/}"
          done | LC_ALL=C sort)
  if [ -n "$tests" ]; then
    echo "ok:   $p is proven by: $(echo "$tests" | paste -sd ' ' -)"
  else
    echo "FAIL: no file under tests/ names $p (name it in a comment of the test that proves it)"
    status=1
  fi
done
exit $status
