# Tests of the osgdb_raytrace plugin end to end (label "raytrace"): render through osgrt-render
# and compare with the original model, with osgrt-reference, or with each other. They render on
# OSMesa here, and tools/test.sh runs the label again with OSGRT_BACKEND=egl (headless/).
set(scenes "${PROJECT_SOURCE_DIR}/scenes")

osgrt_add_test(NAME raytrace_bad_options_fail_with_message
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/bad_options_fail_with_message.sh"
          $<TARGET_FILE:osgrt-render> "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

osgrt_add_test(NAME raytrace_scene_without_mirrors_renders_unchanged
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/scene_without_mirrors_renders_unchanged.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_difference_check>
          "${scenes}/lit-quad.osgt"
  NEEDS_FORK LABELS raytrace)

osgrt_add_test(NAME raytrace_file_name_parameters_equal_reader_options
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/file_name_parameters_equal_reader_options.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_difference_check>
          "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

osgrt_add_test(NAME raytrace_old_context_shows_model_without_reflections
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/old_context_shows_model_without_reflections.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_difference_check>
          "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

# An LD_PRELOAD library that lowers the GL_MAX_TEXTURE_BUFFER_SIZE the context reports.
add_library(max_texture_buffer_size_shim SHARED max_texture_buffer_size_shim.cpp)
target_link_libraries(max_texture_buffer_size_shim PRIVATE ${CMAKE_DL_LIBS})
osgrt_add_test(NAME raytrace_texture_buffer_limit_shows_model_without_reflections
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/texture_buffer_limit_shows_model_without_reflections.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_difference_check>
          $<TARGET_FILE:max_texture_buffer_size_shim> "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

# The same probe in osgViewer's threaded models, reflections on and (shim preloaded) off.
# This and the other test programs below that render are built per backend behind a front
# (osgrt_add_headless_executable, headless/CMakeLists.txt), so OSGRT_BACKEND picks it.
osgrt_add_headless_executable(NAME threaded_viewers_probe_the_context
  SOURCES threaded_viewers_probe_the_context.cpp)
osgrt_add_test(NAME raytrace_threaded_viewers_probe_the_context
  COMMAND threaded_viewers_probe_the_context "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)
osgrt_add_test(NAME raytrace_threaded_viewers_probe_the_context_over_the_limit
  COMMAND threaded_viewers_probe_the_context "${scenes}/default.osgt" --expect-off
  ENVIRONMENT "LD_PRELOAD=${OSGRT_SANITIZER_PRELOAD} $<TARGET_FILE:max_texture_buffer_size_shim>"
              "OSGRT_FAKE_MAX_TEXTURE_BUFFER_SIZE=4096"
  NEEDS_FORK LABELS raytrace)

add_executable(runtime_keys_switch_settings runtime_keys_switch_settings.cpp)
target_link_libraries(runtime_keys_switch_settings PRIVATE osgRaytrace::osg)
osgrt_add_test(NAME raytrace_runtime_keys_switch_settings
  COMMAND runtime_keys_switch_settings "${scenes}/default.osgt.raytrace"
  NEEDS_FORK LABELS raytrace)

# The values C++ and GLSL share: the plugin's uniforms against a compiled shader's constants.
osgrt_add_headless_executable(NAME shared_values_match_glsl SOURCES shared_values_match_glsl.cpp
  LINK osgrt_test_full_viewport osgRaytrace::graph osgRaytrace::shadersource)
target_include_directories(shared_values_match_glsl_parts PRIVATE "${PROJECT_SOURCE_DIR}/tests/gl")
osgrt_add_test(NAME raytrace_shared_values_match_glsl
  COMMAND shared_values_match_glsl "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

# The uniform names and types the program declares against those the graph sets.
# The option table's define names (options/); the plugin itself is loaded at run time.
osgrt_add_headless_executable(NAME program_uniforms_match_graph
  SOURCES program_uniforms_match_graph.cpp LINK osgRaytrace::options)
osgrt_add_test(NAME raytrace_program_uniforms_match_graph
  COMMAND program_uniforms_match_graph "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

# Every line of the plugin in every bad-input case, the keys and the stats option: one format.
osgrt_add_test(NAME raytrace_plugin_messages_keep_one_format
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/plugin_messages_keep_one_format.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:runtime_keys_switch_settings>
          $<TARGET_FILE:max_texture_buffer_size_shim> "${CMAKE_CURRENT_SOURCE_DIR}/data"
          "${scenes}" "${PROJECT_SOURCE_DIR}"
  NEEDS_FORK LABELS raytrace TIMEOUT 600)

# The rest need the reference renderer's mirror mask and the EXR reader (OpenEXR 3).
if(NOT TARGET osgrt_reference_image)
  osgrt_add_test(NAME raytrace_image_tests_need_openexr
    COMMAND sh -c "echo 'skipped: OpenEXR 3 not found, no osgrt-reference'; exit 77"
    LABELS raytrace)
  return()
endif()

# The same option strings give the same settings in the plugin, osgrt-reference and osgrt-bench.
osgrt_add_test(NAME raytrace_option_strings_parse_alike
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/option_strings_parse_alike.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference> $<TARGET_FILE:osgrt-bench>
          "${scenes}/default.osgt"
  NEEDS_FORK LABELS raytrace)

add_executable(masked_difference_check masked_difference_check.cpp)
target_link_libraries(masked_difference_check PRIVATE osgrt_reference_image)

foreach(test
    renders_without_gl_errors_and_changes_mirrors
    mirrors_show_pass_two_without_depth_fighting
    intersection_methods_agree
    fixed_lighting_blends_reflection_over_pass_one
    shader_lighting_matches_reference
    far_from_origin_renders_like_origin)
  osgrt_add_test(NAME raytrace_${test}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh"
            $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
            $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
            "${scenes}/default.osgt" "${PROJECT_SOURCE_DIR}/shaders"
    NEEDS_FORK LABELS raytrace TIMEOUT 600)
endforeach()

# The scene-features test also renders tests/reference's flat-lit scene: vertex colours, which
# no bundled scene has.
osgrt_add_test(NAME raytrace_scene_features_render_like_general_program
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/scene_features_render_like_general_program.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
          "${scenes}/default.osgt" "${PROJECT_SOURCE_DIR}/shaders"
          $<TARGET_FILE:make_flat_lit_scene>
  NEEDS_FORK LABELS raytrace TIMEOUT 600)

# One test per bundled scene of the reflection scenes (scenes/README.md), each rendering its
# scene through .raytrace against osgrt-reference plus the scene's own assertion. The scripts
# source reference_comparison.sh from their own folder.
foreach(test_and_scene
    cornell_box_matches_reference:cornell-box
    facing_mirrors_honour_depth_limit:facing-mirrors
    curved_mirror_reflects_textures_like_reference:curved-mirror-textures
    ray_cones_match_reference:curved-mirror-textures
    sixteen_textures_all_visible_in_mirror:sixteen-textures
    several_lights_match_reference:several-lights)
  string(REPLACE ":" ";" parts "${test_and_scene}")
  list(GET parts 0 test)
  list(GET parts 1 scene)
  osgrt_add_test(NAME raytrace_${test}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh"
            $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
            $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
            "${scenes}/${scene}.osgt" "${PROJECT_SOURCE_DIR}/shaders"
    NEEDS_FORK LABELS raytrace TIMEOUT 600)
endforeach()

# Mutation tests (label "mutation") of the claims and tolerances above: each test run with one
# term of the shaders broken (a sed on a copy of shaders/, OSGRT_SHADER_DIR) must fail with the
# named comparison. image_test_command(VAR TEST SCENE) is the command of the test TEST above.
function(image_test_command variable test scene)
  set(${variable} sh "${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh"
      $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
      $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
      "${scenes}/${scene}.osgt" "${PROJECT_SOURCE_DIR}/shaders" PARENT_SCOPE)
endfunction()

# The transformed view's normals through the model matrix instead of its inverse transpose:
# wrong under the non-uniform scale only.
image_test_command(command shader_lighting_matches_reference default)
osgrt_add_mutation_test(NAME mutation.raytrace_shader_lighting.normals_by_model_matrix
  SHADER raytrace.vert.glsl
    "s/mat3(osgrt_rebasedNormalMatrix) \\* gl_Normal/mat3(osgrt_rebasedModelMatrix) * gl_Normal/"
  EXPECT "^FAIL: transformed view, shader-all, mirrors: .*p99-abs"
  REJECT "^FAIL: (home|inside) view"
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

# The eye from OSG's float osg_ViewMatrixInverse minus the float scene origin, as it once was.
image_test_command(command far_from_origin_renders_like_origin default)
osgrt_add_mutation_test(NAME mutation.raytrace_far_from_origin.float_eye
  SHADER lighting.glsl
    "s/^uniform mat4 osgrt_rebasedInverseViewMatrix/uniform mat4 osg_ViewMatrixInverse\\x3b\\n&/"
  SHADER lighting.glsl
    "s/return osgrt_rebasedInverseViewMatrix\\[3\\]\\.xyz/return osg_ViewMatrixInverse[3].xyz - osgrt_sceneOrigin/"
  EXPECT "^FAIL: offset 1000000, mirrors: " "^FAIL: offset 1000, mirrors: max-abs"
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

image_test_command(command several_lights_match_reference several-lights)
osgrt_add_mutation_test(NAME mutation.raytrace_several_lights.no_quadratic_attenuation
  SHADER lighting.glsl "s/light\\.quadraticAttenuation \\* distance \\* distance/0.0/"
  EXPECT "^FAIL: home, mirrors: " "^FAIL: front, mirrors: "
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)
osgrt_add_mutation_test(NAME mutation.raytrace_several_lights.no_spot_exponent
  SHADER lighting.glsl "s/osgrt_power(max(cosine, 0\\.0), light\\.spotExponent)/1.0/"
  EXPECT "^FAIL: home, mirrors: " "^FAIL: front, mirrors: "
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

image_test_command(command facing_mirrors_honour_depth_limit facing-mirrors)
osgrt_add_mutation_test(NAME mutation.raytrace_facing_mirrors.depth_capped_at_2
  SHADER scene_trace.glsl "s/depth < osgrt_maxDepth)/depth < min(osgrt_maxDepth, 2))/"
  EXPECT "^FAIL: d3, mirrors: " "^FAIL: depth 3 changes too few mirror pixels from depth 2 \\(gl\\)"
  REJECT "^FAIL: d[12],"
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

# A broken level of detail: the cone's width ignored (the distance term of RTG eq. 34 gone), so
# every hit samples as if the cone were one unit wide.
image_test_command(command ray_cones_match_reference curved-mirror-textures)
osgrt_add_mutation_test(NAME mutation.raytrace_ray_cones.width_ignored
  SHADER ray_cones.glsl "s/ + log2(max(abs(width), tiny)) -/ -/"
  EXPECT "^FAIL: cones, mirrors: "
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)
# The mirror's curvature left out of the pixel cone's spread (a flat mirror's cone on the sphere).
osgrt_add_mutation_test(NAME mutation.raytrace_ray_cones.no_mirror_curvature
  SHADER ray_cones.glsl "s/cone.spread = spread + (curved ? beta : 0.0)/cone.spread = spread/"
  EXPECT "^FAIL: cones, mirrors: "
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

image_test_command(command sixteen_textures_all_visible_in_mirror sixteen-textures)
osgrt_add_mutation_test(NAME mutation.raytrace_sixteen_textures.texture_index_mod_8
  SHADER lighting.glsl
    "s/sampleSceneTexture(drawable\\.textureIndex,/sampleSceneTexture(drawable.textureIndex % 8,/"
  EXPECT "^FAIL: grid, mirrors: " "^FAIL: colour .* covers too little of the mirror \\(gl\\)"
  REJECT "covers too little of the mirror \\(ref\\)"
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)

osgrt_add_test(NAME raytrace_triangle_layouts_render_alike
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/triangle_layouts_render_alike.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:osgrt-diff> "${scenes}"
  NEEDS_FORK LABELS raytrace TIMEOUT 600)

# The octahedral normals' x coordinate decoded at half its size: every normal off the yz plane
# turns, and the shading of the curved surfaces the mirrors show with it.
osgrt_add_mutation_test(NAME mutation.raytrace_triangle_layouts.octahedral_x_halved
  SHADER scene_layout.glsl "s/int(code << 16u) >> 16)/int(code << 16u) >> 17)/"
  EXPECT "^FAIL: (box|curved)-shared, mirrors: "
  REJECT "^FAIL: (box|curved)-per-triangle"
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/triangle_layouts_render_alike.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:osgrt-diff> "${scenes}"
  NEEDS_FORK TIMEOUT 600)

osgrt_add_test(NAME raytrace_acceleration_structures_agree
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/acceleration_structures_agree.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:osgrt-diff> "${scenes}"
  NEEDS_FORK LABELS raytrace TIMEOUT 900)

osgrt_add_test(NAME raytrace_animated_transforms_move_in_reflections
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/animated_transforms_move_in_reflections.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
          "${scenes}/animated-shapes.osgt"
  NEEDS_FORK LABELS raytrace TIMEOUT 600)

# Bad input (tests/raytrace/data/: hand-written fixtures) and real sample models.
add_executable(image_statistics_check image_statistics_check.cpp)
target_link_libraries(image_statistics_check PRIVATE osgrt_reference_image)

# Each case with the breaks its mutation tests apply (OSGRT_BAD_INPUT_MUTATION, described in
# the script) and the diagnostic each must fail with. The message breaks apply to every case;
# the osgviewer ones where the case runs osgviewer; image where the case checks an image.
set(message_breaks render-exit second-message wrong-text)
set(viewer_breaks viewer-exit viewer-second-message viewer-wrong-text)
set(break_render-exit "^FAIL: (osgrt-render )?exit status [0-9]+")
set(break_second-message "^FAIL: 2 osgdb_raytrace messages, not 1")
set(break_wrong-text "^FAIL: no message matches")
set(break_viewer-exit "^FAIL: osgviewer exit status 2, not 1")
set(break_viewer-second-message "^FAIL: osgviewer prints 2 osgdb_raytrace messages, not 1")
set(break_viewer-wrong-text "^FAIL: osgviewer does not print")
set(image_plain "^FAIL: the image is not the plain model's")
set(image_blend "^FAIL: not the reference reflection over the plain model")
foreach(case_and_breaks
    "missing-model|viewer"
    "no-model-name|"
    "not-a-scene|viewer"
    "empty-scene|"
    "no-reflective|${image_plain}"
    "bad-coefficient|${image_blend}"
    "bad-geometry|${image_blend}"
    "no-normals|${image_blend}"
    "unconvertible-image|${image_blend}"
    "broken-shader|${image_plain}"
    "bad-options|viewer|^FAIL: -O '.*' renders differently from no option")
  string(REPLACE "|" ";" parts "${case_and_breaks}")
  list(POP_FRONT parts case)
  set(command sh "${CMAKE_CURRENT_SOURCE_DIR}/bad_input_is_named_and_survived.sh" ${case}
      $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
      $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:masked_difference_check>
      $<TARGET_FILE:image_statistics_check> "${CMAKE_CURRENT_SOURCE_DIR}/data" "${scenes}")
  osgrt_add_test(NAME raytrace_bad_input_${case} COMMAND ${command} NEEDS_FORK LABELS raytrace)
  set(breaks ${message_breaks})
  if("viewer" IN_LIST parts)
    list(REMOVE_ITEM parts viewer)
    list(APPEND breaks ${viewer_breaks})
  endif()
  if(parts)
    list(APPEND breaks image)
    set(break_image "${parts}")
  endif()
  foreach(break IN LISTS breaks)
    osgrt_add_mutation_test(NAME mutation.raytrace_bad_input_${case}.${break}
      ENV "OSGRT_BAD_INPUT_MUTATION=${break}" EXPECT "${break_${break}}"
      COMMAND ${command} NEEDS_FORK)
  endforeach()
endforeach()

# An animation whose matrix becomes singular or NaN at run time: one warning, finite images.
foreach(case singular non-finite)
  osgrt_add_test(NAME raytrace_unusable_animation_matrix_${case}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/unusable_animation_matrix_is_survived.sh" ${case}
            $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_statistics_check>
            $<TARGET_FILE:osgrt-diff> "${scenes}/animated-shapes.osgt"
    NEEDS_FORK LABELS raytrace)
endforeach()

# Real models ($OSGRT_SHARED_DATA; skipped without it): name, reflect= rule, the fraction of
# mirror pixels allowed off the reference (see the script), and a camera where the home view
# shows too little (the glider's is edge-on).
foreach(model
    "cow|*:0.5|0.01"
    "dumptruck|dumptruck.osg:0.6|0.04"
    "glider|glider*:0.4|0.01|-1.6,-1.2,1.6,0.2,0,0,0,0,1")
  string(REPLACE "|" ";" parts "${model}")
  list(GET parts 0 name)
  list(SUBLIST parts 1 -1 arguments)
  osgrt_add_test(NAME raytrace_sample_model_${name}_reflects_like_reference
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/sample_models_reflect_like_reference.sh"
            $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
            $<TARGET_FILE:masked_difference_check> $<TARGET_FILE:image_statistics_check>
            "${name}.osgt" ${arguments}
    NEEDS_FORK LABELS raytrace)
endforeach()

# floor= under real models ($OSGRT_SHARED_DATA; skipped without it): test name, model, floor=
# value, the fraction of mirror pixels allowed off the reference and the fraction that must show
# the model (see the script; measured on llvmpipe: cow 0 off and 16.6% model, with either pattern;
# dumptruck 0.03% off, 41.7% model).
foreach(case
    "cow|cow|0.5|0.01|0.12"
    "cow_plain|cow|0.7:plain|0.01|0.12"
    "dumptruck|dumptruck|0.6|0.01|0.3")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 model)
  list(SUBLIST parts 2 -1 arguments)
  osgrt_add_test(NAME raytrace_floor_under_${name}_reflects_like_reference
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/floor_reflects_model_like_reference.sh"
            $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
            $<TARGET_FILE:masked_difference_check> $<TARGET_FILE:image_statistics_check>
            "${model}.osgt" ${arguments}
    NEEDS_FORK LABELS raytrace)
endforeach()

# Every reflection ray missing: the GL floor must be found reflecting no model, while the
# reference's still does.
osgrt_add_mutation_test(NAME mutation.raytrace_floor_under_cow.reflection_rays_miss
  SHADER scene_trace.glsl "s/return traverseBvh(origin, direction, hit)/return false/"
  EXPECT "^FAIL: the GL floor reflects no model" "^FAIL: the reflections are not the reference's"
  REJECT "^FAIL: the reference's floor reflects no model" "^FAIL: the floor changed"
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/floor_reflects_model_like_reference.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:masked_difference_check> $<TARGET_FILE:image_statistics_check>
          cow.osgt 0.5 0.01 0.12
  NEEDS_FORK)

# The fork's osgviewer under Xvfb (skipped without Xvfb or xdotool).
osgrt_add_test(NAME raytrace_osgviewer_shows_mirrors_under_xvfb
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/osgviewer_shows_mirrors_under_xvfb.sh"
          $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference>
          $<TARGET_FILE:masked_difference_check> $<TARGET_FILE:image_statistics_check>
          "${scenes}"
  NEEDS_FORK XVFB_VIEWER LABELS raytrace TIMEOUT 200)

# The debug= outputs against the reference's rays; needs osgrt-bench's renderer (OpenEXR 3).
if(TARGET osgrt_bench)
  osgrt_add_headless_executable(NAME debug_output_matches_reference_rays
    SOURCES debug_output_matches_reference_rays.cpp LINK osgrt_bench)
  # The home view of default.osgt, and a view between the facing mirrors, where rays bounce.
  osgrt_add_test(NAME raytrace_debug_output_matches_reference_rays_default
    COMMAND debug_output_matches_reference_rays "${scenes}/default.osgt"
    NEEDS_FORK LABELS raytrace)
  osgrt_add_test(NAME raytrace_debug_output_matches_reference_rays_facing_mirrors
    COMMAND debug_output_matches_reference_rays "${scenes}/facing-mirrors.osgt"
            -0.35,-0.9,0.9,0,0.98,0.55,0,0,1
    NEEDS_FORK LABELS raytrace)
  # debug=traversal-counts against a CPU walk of the same packed scene, both structures.
  osgrt_add_headless_executable(NAME traversal_counts_match_cpu_walk
    SOURCES traversal_counts_match_cpu_walk.cpp LINK osgrt_bench osgRaytrace::pack)
  # Both structures, and the BVH with stack-links off (pops fetch again).
  osgrt_add_test(NAME raytrace_traversal_counts_match_cpu_walk_bvh
    COMMAND traversal_counts_match_cpu_walk "${scenes}/default.osgt" "accel=bvh"
    NEEDS_FORK LABELS raytrace)
  osgrt_add_test(NAME raytrace_traversal_counts_match_cpu_walk_bvh_without_stack_links
    COMMAND traversal_counts_match_cpu_walk "${scenes}/default.osgt" "accel=bvh disable=stack-links"
    NEEDS_FORK LABELS raytrace)
  osgrt_add_test(NAME raytrace_traversal_counts_match_cpu_walk_spheres
    COMMAND traversal_counts_match_cpu_walk "${scenes}/default.osgt" "accel=spheres"
    NEEDS_FORK LABELS raytrace)
endif()
