# Texture level of detail against a supersampled reference (docs/texture-lod.md, issue 16): the
# committed 64-spp references are those of the tracer and scenes as they stand, and today's point
# sampling is measured against them. Labels "reference" and "texture-lod".
if(NOT TARGET osgrt-mirror-measure)
  osgrt_add_test(NAME texture_lod_needs_openexr
    COMMAND sh -c "echo 'skipped: OpenEXR 3 development files are not installed'; exit 77"
    LABELS reference texture-lod)
  return()
endif()

add_executable(texture_lod_mirror_measures_known_values mirror_measures_known_values.cpp)
target_include_directories(texture_lod_mirror_measures_known_values PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/collect")
target_link_libraries(texture_lod_mirror_measures_known_values PRIVATE osgrt_mirror_measures)
osgrt_add_test(NAME texture_lod.mirror_measures_known_values
  COMMAND texture_lod_mirror_measures_known_values LABELS reference texture-lod TIMEOUT 60)

osgrt_add_test(NAME texture_lod.references_match_tracer
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/references_match_tracer.sh" "${PROJECT_SOURCE_DIR}"
  LABELS reference texture-lod TIMEOUT 60)

# osgrt-render, osgrt-reference and osgrt-mirror-measure all land in one bin/.
osgrt_add_test(NAME texture_lod.point_sampling_baseline NEEDS_FORK
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/point_sampling_baseline.sh"
    $<TARGET_FILE_DIR:osgrt-mirror-measure>
  LABELS raytrace texture-lod TIMEOUT 300)

# The test of the test: GL drawing one reflection bounce against the references' four changes
# the mirrors' interior, and the baseline must notice.
osgrt_add_mutation_test(NAME mutation.texture_lod.point_sampling_baseline.depth_1
  ENV OSGRT_LOD_GL_OPTIONS=depth=1
  EXPECT "FAIL: .*interior-mirror RMSE"
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/point_sampling_baseline.sh"
    $<TARGET_FILE_DIR:osgrt-mirror-measure>
  NEEDS_FORK)

# Renders the references anew (after a tracer, collector or scene change), with their stamps.
add_custom_target(texture-lod-references
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/render_references.sh"
    $<TARGET_FILE_DIR:osgrt-reference>
  DEPENDS osgrt-reference
  USES_TERMINAL)
