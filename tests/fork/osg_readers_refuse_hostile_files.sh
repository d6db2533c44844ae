#!/bin/sh
# osg_readers_refuse_hostile_files: every reproducer in fuzz/osg-findings/ (what the reader
# fuzz campaign, tools/run-osg-fuzz-campaign.sh, found inside OpenSceneGraph) crashes, aborts
# or hangs Debian's stock OpenSceneGraph, and an OSG that carries the patch fixing it reads or
# refuses the file with the patch's warning instead.
#
#   0005-osgDB-refuse-cyclic-object-references.patch
#   0006-osg-plugin-wrapped-string-stops-at-end-of-stream.patch
#   0007-osg-plugin-binary-string-size-within-stream.patch
#   0008-osgDB-element-counts-within-stream.patch
#   0009-Drawable-bound-ignores-indices-past-vertex-array.patch
#   0010-Geometry-drop-null-primitive-sets.patch
#   0011-XmlParser-advancing-past-the-end-stops-there.patch
#   0012-FieldReader-delimiter-tables-indexed-by-byte.patch
#   0013-dotosg-StateSet-mode-value-at-end-of-file.patch
#   0014-serializers-read-their-counts-through-readSize.patch
#   0015-PolygonStipple-binary-mask-is-128-bytes.patch
#
# The probe (osg_reader_probe) reads the file through osgDB and computes its bound, as osgviewer
# does before the first frame. Stock runs under a 3 GB address-space limit and a 20 s timeout,
# so an unbounded allocation aborts and a hang ends: a non-zero status is the stock defect.
# The patched side runs against FORK_LIBDIR (default: the fork of this build) for each patch the
# fork's build lists; a patch that build does not carry yet (osg-patches/pending/) is named
# "pending" and its fork side is not checked. OSGRT_HOSTILE_FORK_LIBDIR, _FORK_PATCHES (a file
# naming the patches that OSG carries) and _PRELOAD (e.g. the ASan runtime, for the campaign's
# instrumented build) point the patched side at another OSG.
# Usage: osg_readers_refuse_hostile_files.sh OSG_READER_PROBE
set -eu

probe=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
findings=$source_dir/fuzz/osg-findings
debian_libdir=$(sh "$here/debian-osg-libdir.sh") || exit $?
fork_libdir=${OSGRT_HOSTILE_FORK_LIBDIR:-${OSGRT_OSG_PREFIX:+$OSGRT_OSG_PREFIX/lib}}
fork_patches=${OSGRT_HOSTILE_FORK_PATCHES:-${OSGRT_OSG_PREFIX:+$OSGRT_OSG_PREFIX/.osgrt-complete}}
preload=${OSGRT_HOSTILE_PRELOAD:-}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-hostile.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

# file|patch|the patched OSG's warning or the probe's line (a fixed string)|stock: "fails", or
# "asan" where the stock defect is an out-of-bounds read that only an ASan build shows (the
# campaign's instrumented build without the patch does; a plain stock build reads on).
table='0005-cyclic-group.osgt|0005-osgDB-refuse-cyclic-object-references.patch|refers to an object that contains it
0006-wrapped-string-at-end.osgt|0006-osg-plugin-wrapped-string-stops-at-end-of-stream.patch|Failed to read from stream
0007-string-size-past-end.osgb|0007-osg-plugin-binary-string-size-within-stream.patch|string size larger than the rest of the stream
0008-description-count-past-end.osgt|0008-osgDB-element-counts-within-stream.patch|is larger than the rest of the stream
0008-description-count-past-end.osgb|0008-osgDB-element-counts-within-stream.patch|is larger than the rest of the stream
0008-primitive-set-count-out-of-memory.osgb|0008-osgDB-element-counts-within-stream.patch|is larger than the rest of the stream
0009-index-past-vertex-array.osgt|0009-Drawable-bound-ignores-indices-past-vertex-array.patch|past the end of the vertex array ignored
0010-null-primitive-set.osgt|0010-Geometry-drop-null-primitive-sets.patch|null primitive sets dropped
0010-null-primitive-set-segv.osgt|0010-Geometry-drop-null-primitive-sets.patch|null primitive sets dropped
0011-xml-unclosed-doctype.osgt|0011-XmlParser-advancing-past-the-end-stops-there.patch|Error reading file
0012-bytes-above-0x7f-in-a-word.osg|0012-FieldReader-delimiter-tables-indexed-by-byte.patch|read: bound radius|asan
0013-stateset-mode-at-end.osg|0013-dotosg-StateSet-mode-value-at-end-of-file.patch|read: bound radius
0014-children-count-past-end.osgt|0014-serializers-read-their-counts-through-readSize.patch|is larger than the rest of the stream
0015-stipple-mask-of-4096-bytes.osgb|0015-PolygonStipple-binary-mask-is-128-bytes.patch|mask of 4096 bytes, not 128'

# run_probe LIBDIR FILE LOG [PRELOAD]: sets rc; fails unless the probe ran on LIBDIR's libosgDB.
run_probe() {
  rc=0
  # Not under ASan (a preloaded runtime, or the sanitized build's own probe), which reserves
  # terabytes of shadow address space: there ASan's own allocation limit stands in for it.
  ([ -n "${4:-}" ] || [ -n "$probe_is_asan" ] || ulimit -v 3000000
   LD_PRELOAD="${4:-}" LD_LIBRARY_PATH="$1" OSG_LIBRARY_PATH="$1" OSG_NOTIFY_LEVEL=WARN \
     ASAN_OPTIONS=detect_leaks=0:max_allocation_size_mb=1024:allocator_may_return_null=0 \
     timeout 20 "$probe" "$2") >"$3" 2>&1 || rc=$?
  loaded=$(sed -n 's/^libosgDB: *//p' "$3")
  if [ -z "$loaded" ] || [ "$(cd "$(dirname "$loaded")" && pwd -P)" != "$(cd "$1" && pwd -P)" ]; then
    echo "FAIL: the probe did not run on $1's libosgDB (status $rc):"
    sed 's/^/    /' "$3" | head -n 5
    exit 1
  fi
}

probe_is_asan=""
ldd "$probe" 2>/dev/null | grep -q libasan && probe_is_asan=yes

status=0
pending=0
listed=0
echo "$table" >"$tmp/table"
while IFS='|' read -r file patch warning stock; do
  listed=$((listed + 1))
  if [ ! -f "$findings/$file" ]; then echo "FAIL: $findings/$file is missing"; status=1; continue; fi
  run_probe "$debian_libdir" "$findings/$file" "$tmp/stock.log"
  case ${stock:-fails}:$rc in
    asan:*) echo "note: $file: stock status $rc; its out-of-bounds read shows only under ASan" ;;
    *:0) echo "FAIL: $file: stock OpenSceneGraph read it without failing"; status=1 ;;
    *:124) echo "ok:   $file: stock OpenSceneGraph hangs (killed after 20 s)" ;;
    *) echo "ok:   $file: stock OpenSceneGraph fails with status $rc ($(tail -n 1 "$tmp/stock.log" | cut -c1-60))" ;;
  esac
  if [ -z "$fork_libdir" ] || ! grep -qF "$patch" "$fork_patches" 2>/dev/null; then
    echo "      pending: the patched OSG${fork_libdir:+ ($fork_libdir)} does not carry $patch"
    pending=$((pending + 1))
    continue
  fi
  run_probe "$fork_libdir" "$findings/$file" "$tmp/fork.log" "$preload"
  if [ "$rc" -ne 0 ]; then
    echo "FAIL: $file: the OSG with $patch fails too (status $rc):"
    tail -n 5 "$tmp/fork.log" | sed 's/^/    /'
    status=1
  elif ! grep -qF "$warning" "$tmp/fork.log"; then
    echo "FAIL: $file: the OSG with $patch gives no warning '$warning':"
    sed 's/^/    /' "$tmp/fork.log" | head -n 8
    status=1
  else
    echo "ok:   $file: with $patch: $(grep -F "$warning" "$tmp/fork.log" | head -n 1 | cut -c1-110)"
  fi
done <"$tmp/table"

# Every reproducer in the folder is in the table (the scene_graph input is not a file format).
for f in "$findings"/*; do
  case $(basename "$f") in
    *.bin) continue ;;
  esac
  grep -q "^$(basename "$f")|" "$tmp/table" || { echo "FAIL: $(basename "$f") is not in this test's table"; status=1; }
done
echo "$listed reproducers, $pending whose fix the patched OSG does not carry yet"
exit $status
