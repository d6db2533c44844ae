#!/bin/sh
# Renders the committed 64-spp references of docs/texture-lod.md into references/ beside this
# script, with their stamps (what references_match_tracer.sh checks). Run it after a change to the
# reference tracer, the collector or a measured scene:
#   sh tests/texture-lod/render_references.sh build/bin [SCENE...]
# (or cmake --build build --target texture-lod-references). A few seconds per scene.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
bin=$1
shift
. "$here/scenes.sh"
out=$here/references
mkdir -p "$out"
export OSG_FILE_PATH="$source_dir/scenes${OSG_FILE_PATH:+:$OSG_FILE_PATH}"
for scene in ${*:-$lod_scenes}; do
    lod_camera "$scene" >/dev/null || { echo "render_references.sh: unknown scene '$scene'" >&2; exit 2; }
    # shellcheck disable=SC2046
    "$bin/osgrt-reference" "$source_dir/scenes/$scene.osgt" $(lod_reference_arguments "$scene") \
        -o "$out/$scene.exr" --mask "$out/$scene-mirror.exr" --interior "$out/$scene-interior.exr" |
        grep traced
    {
        lod_stamp_inputs "$source_dir" "$scene"
        for file in $(lod_reference_files "$scene"); do
            echo "file $file sha256 $(sha256sum "$out/$file" | cut -d' ' -f1)"
        done
    } >"$out/$scene.stamp"
done
