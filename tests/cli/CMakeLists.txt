# The tools' command lines (label "cli"): one refusal format for bad arguments in every tool.
set(tools
  "osgrt-render=$<TARGET_FILE:osgrt-render>:--frames:scene.osgt"
  "osgrt-soak=$<TARGET_FILE:osgrt-soak>:--frames:scene.osgt"
  "osgrt-view=$<TARGET_FILE:osgrt-view>:--samples:scene.osgt"
  "osgrt-stability=$<TARGET_FILE:osgrt-stability>:--family/text")
if(TARGET osgrt-reference)
  list(APPEND tools
    "osgrt-reference=$<TARGET_FILE:osgrt-reference>:--depth:scene.osgt"
    "osgrt-diff/5=$<TARGET_FILE:osgrt-diff>:--fail:a.exr:b.exr")
endif()
if(TARGET osgrt-bench)
  list(APPEND tools "osgrt-bench=$<TARGET_FILE:osgrt-bench>:--frames")
endif()
osgrt_add_test(NAME cli_tools_refuse_bad_arguments_alike
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tools_refuse_bad_arguments_alike.sh" ${tools}
  LABELS cli)
