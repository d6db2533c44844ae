# Sourced by the texture level-of-detail scripts (docs/texture-lod.md): the measurement set, one
# camera per scene and one size, depth and sample count for all, and the stamp that ties a
# committed reference to the scene and the tracer it was rendered with.
lod_size=160x120
lod_depth=4
lod_spp=64
lod_scenes="default cornell-box curved-mirror-textures sixteen-textures"
# What osgrt-render draws with: every pixel by the shaders (as the reference comparisons), and
# OSGRT_LOD_GL_OPTIONS on top (e.g. a texture LOD setting to compare).
lod_gl_options="mode=shader-all depth=$lod_depth ${OSGRT_LOD_GL_OPTIONS:-}"

# lod_camera SCENE: the --camera value. default and cornell-box: the view from inside the room of
# raytrace_cornell_box_matches_reference (the home view shows the room small); the others: their
# own tests' views, which fill the picture with the mirror.
lod_camera() {
    case $1 in
    default | cornell-box) echo -0.6,-0.9,1.2,0.2,0.9,0.6,0,0,1 ;;
    curved-mirror-textures) echo 0,-1.5,0.75,0,0.1,0.35,0,0,1 ;;
    sixteen-textures) echo 0,-1,1,0,1,1,0,0,1 ;;
    *) return 1 ;;
    esac
}

# lod_sources_hash SOURCE-DIR: one SHA-256 over the C++ sources whose change can change a
# reference: the tracer, its command line, its EXR files, the collector it shares with the plugin
# and the option parser that reads -O (names and contents, in a fixed order).
lod_sources_hash() {
    (cd "$1" && find reference/tracer reference/tools reference/image plugin/collect \
        plugin/options -type f \( -name '*.cpp' -o -name '*.h' \) | LC_ALL=C sort |
        xargs sha256sum | sha256sum | cut -d' ' -f1)
}

# lod_reference_arguments SCENE: osgrt-reference's arguments after the scene file and before the
# outputs.
lod_reference_arguments() {
    echo "--camera $(lod_camera "$1") --size $lod_size --depth $lod_depth --spp $lod_spp"
}

# lod_stamp_inputs SOURCE-DIR SCENE: the stamp's first lines, what the reference depends on.
lod_stamp_inputs() {
    echo "scene scenes/$2.osgt sha256 $(sha256sum "$1/scenes/$2.osgt" | cut -d' ' -f1)"
    echo "sources sha256 $(lod_sources_hash "$1")"
    echo "command osgrt-reference scenes/$2.osgt $(lod_reference_arguments "$2") -o $2.exr --mask $2-mirror.exr --interior $2-interior.exr"
}

# The three files of one scene's reference, in references/.
lod_reference_files() {
    echo "$1.exr $1-mirror.exr $1-interior.exr"
}
