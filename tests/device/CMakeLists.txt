# The GPU machine's bundle (tools/device-bundle.sh, tools/device/run-gpu.sh) end to end on
# llvmpipe (label "device"); it needs osgrt-diff and the scaling bench without Embree.
if(NOT TARGET osgrt-diff OR NOT TARGET osgrt-bench)
  return()
endif()
set(bundle_command sh "${CMAKE_CURRENT_SOURCE_DIR}/device_bundle_runs_on_llvmpipe.sh"
    "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" $<TARGET_FILE:osgrt-diff>
    "${CMAKE_CURRENT_BINARY_DIR}/work")
osgrt_add_test(NAME device_bundle_runs_on_llvmpipe COMMAND ${bundle_command}
  NEEDS_FORK LABELS device TIMEOUT 600)
# A sanitized build's instrumented code and runtimes make its bundle about 53 MiB; the 50 MiB
# limit is the release bundle's.
set(bundle_environment)
# Also without Mesa's shader disk cache there: under ctest the sanitized bundle's scaling bench,
# which compiles a program variant per debug output and speed-up, ends with LeakSanitizer's
# tracer crashing at exit ("Tracer caught signal 11", exit status 1) after writing its results;
# with MESA_SHADER_CACHE_DISABLE it passes (every shader compiled afresh: about 175 s instead of
# 24). The same commands outside ctest pass either way; the cause is not found yet.
if(OSGRT_SANITIZE)
  set(bundle_environment "OSGRT_BUNDLE_LIMIT_MIB=100" "MESA_SHADER_CACHE_DISABLE=true")
  set_property(TEST device_bundle_runs_on_llvmpipe APPEND PROPERTY
    ENVIRONMENT ${bundle_environment})
endif()
osgrt_add_mutation_test(NAME mutation.device_bundle_runs_on_llvmpipe.drop_library
  ENV "OSGRT_DEVICE_TEST_MUTATION=drop-library" ${bundle_environment}
  EXPECT "^FAIL: the bundle is not self-contained"
  REJECT "^FAIL: the bundle is .* KiB"
  COMMAND ${bundle_command} NEEDS_FORK TIMEOUT 600)
