#!/bin/sh
# The mirror error of today's GL rendering against the committed 64-spp references
# (docs/texture-lod.md): per scene, osgrt-render at the reference's camera, size and depth, then
# osgrt-mirror-measure error over the interior mirror pixels and over the whole mirror.
#   sh tests/texture-lod/mirror_error.sh build/bin [SCENE...]
# prints, per scene, "SCENE interior mirror: pixels N rmse X p99 Y" and "SCENE whole mirror: ...".
set -u
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
bin=$1
shift
. "$here/scenes.sh"
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
export OSG_FILE_PATH="$source_dir/scenes${OSG_FILE_PATH:+:$OSG_FILE_PATH}"
refs=$here/references
for scene in ${*:-$lod_scenes}; do
    camera=$(lod_camera "$scene") || { echo "mirror_error.sh: unknown scene '$scene'" >&2; exit 2; }
    "$bin/osgrt-render" "$source_dir/scenes/$scene.osgt.raytrace" -O "$lod_gl_options" \
        --camera "$camera" --size "$lod_size" --strict -o "$work/$scene-gl.exr" \
        >"$work/render.log" 2>&1 || { cat "$work/render.log"; exit 1; }
    "$bin/osgrt-mirror-measure" error --image "$work/$scene-gl.exr" \
        --reference "$refs/$scene.exr" --mirror "$refs/$scene-mirror.exr" \
        --interior "$refs/$scene-interior.exr" >"$work/measure.log" 2>&1 ||
        { cat "$work/measure.log"; exit 1; }
    sed "s/^/$scene /" "$work/measure.log"
done
