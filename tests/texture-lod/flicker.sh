#!/bin/sh
# Temporal stability (docs/texture-lod.md): per scene a 16-frame pan that slides the picture by
# 0.25 pixel a frame (osgrt-mirror-measure camera-path from the scene's measurement camera),
# rendered by osgrt-render and by osgrt-reference at 64 spp (rendered here, about 16 times a
# committed reference's time); prints the mean frame-to-frame change over the mirror pixels of
# both and their ratio (osgrt-mirror-measure flicker).
#   sh tests/texture-lod/flicker.sh build/bin [SCENE...]
# OSGRT_LOD_FRAMES=DIR keeps the frames there (DIR/SCENE/), to measure them again.
set -u
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
bin=$1
shift
. "$here/scenes.sh"
frames=16
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
export OSG_FILE_PATH="$source_dir/scenes${OSG_FILE_PATH:+:$OSG_FILE_PATH}"
for scene in ${*:-$lod_scenes}; do
    camera=$(lod_camera "$scene") || { echo "flicker.sh: unknown scene '$scene'" >&2; exit 2; }
    frames_dir=${OSGRT_LOD_FRAMES:+$OSGRT_LOD_FRAMES/$scene}
    frames_dir=${frames_dir:-$work/$scene}
    mkdir -p "$frames_dir" || exit 1
    model=$source_dir/scenes/$scene.osgt
    "$bin/osgrt-mirror-measure" camera-path "$model" --camera "$camera" --size "$lod_size" \
        --frames $frames --pixels-per-frame 0.25 >"$work/path.txt" || exit 1
    i=0
    while read -r frame_camera; do
        n=$(printf %02d $i)
        "$bin/osgrt-render" "$model.raytrace" -O "$lod_gl_options" --camera "$frame_camera" \
            --size "$lod_size" --strict -o "$frames_dir/gl-$n.exr" >"$work/render.log" 2>&1 ||
            { cat "$work/render.log"; exit 1; }
        "$bin/osgrt-reference" "$model" --camera "$frame_camera" --size "$lod_size" \
            --depth "$lod_depth" --spp "$lod_spp" -o "$frames_dir/ref-$n.exr" \
            --mask "$frames_dir/mirror-$n.exr" --interior "$frames_dir/interior-$n.exr" \
            >"$work/reference.log" 2>&1 || { cat "$work/reference.log"; exit 1; }
        i=$((i + 1))
    done <"$work/path.txt"
    "$bin/osgrt-mirror-measure" flicker --frames $frames --image "$frames_dir/gl-%02d.exr" \
        --reference "$frames_dir/ref-%02d.exr" --mirror "$frames_dir/mirror-%02d.exr" \
        --interior "$frames_dir/interior-%02d.exr" | sed "s/^/$scene /"
done
