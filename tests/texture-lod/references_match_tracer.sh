#!/bin/sh
# The committed 64-spp references (references/) are what the reference tracer and the scenes as
# they stand would render: each stamp's scene hash, sources hash and command equal those computed
# now, and the files are the ones the stamp names. Nothing is rendered (64 spp would take a
# minute); a mismatch names the scene and the line, and the command that renders them anew.
# usage: references_match_tracer.sh SOURCE-DIR
set -u
source_dir=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/scenes.sh"
refs=$here/references
status=0
for scene in $lod_scenes; do
    stamp=$refs/$scene.stamp
    before=$status
    if [ ! -f "$stamp" ]; then
        echo "FAIL: $scene: no $stamp"
        status=1
        continue
    fi
    expected=$(lod_stamp_inputs "$source_dir" "$scene")
    recorded=$(grep -v '^file ' "$stamp")
    if [ "$expected" != "$recorded" ]; then
        echo "FAIL: $scene: the reference was rendered from other inputs:"
        printf '%s\n' "$expected" >"${TMPDIR:-/tmp}/lod-expected.$$"
        printf '%s\n' "$recorded" | diff "${TMPDIR:-/tmp}/lod-expected.$$" - | sed 's/^/  /'
        rm -f "${TMPDIR:-/tmp}/lod-expected.$$"
        status=1
    fi
    for file in $(lod_reference_files "$scene"); do
        want=$(sed -n "s/^file $file sha256 //p" "$stamp")
        have=$(sha256sum "$refs/$file" 2>/dev/null | cut -d' ' -f1)
        if [ -z "$want" ] || [ "$want" != "$have" ]; then
            echo "FAIL: $scene: $file is not the file its stamp records"
            status=1
        fi
    done
    [ $status -eq "$before" ] && echo "$scene: stamp matches ($(sed -n 's/^sources //p' "$stamp"))"
done
if [ $status -ne 0 ]; then
    echo "Render them again: sh tests/texture-lod/render_references.sh BUILD/bin (docs/texture-lod.md)"
fi
exit $status
