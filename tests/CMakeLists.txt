# Test registration helper: every test gets the fork's runtime environment, and a
# test that needs something absent exits 77, which CTest reports as skipped.
set(OSGRT_TEST_LIBRARY_PATH "${CMAKE_BINARY_DIR}/lib:${OSGRT_OSG_LIBDIR}")
set(OSGRT_TEST_ENVIRONMENT
  "OSG_LIBRARY_PATH=${OSGRT_TEST_LIBRARY_PATH}"
  "OSG_FILE_PATH=${CMAKE_SOURCE_DIR}/scenes"
  "OSG_NOTIFY_LEVEL=WARN"
  "OSGRT_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "OSGRT_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "OSGRT_OSG_PREFIX=${OSGRT_OSG_PREFIX}"
  "OSGRT_HAVE_FORK=${OSGRT_HAVE_FORK}"
  "OSGRT_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/osg-data")
# Sanitized builds (OSGRT_SANITIZE): stop at the first report, with a stack, and suppress only
# the leaks tools/sanitizers/lsan.supp explains. OSGRT_SANITIZER_PRELOAD is the runtime a test
# must LD_PRELOAD into an uninstrumented program (the fork's osgviewer) that loads the
# instrumented osgdb_raytrace; it is empty in a normal build.
set(OSGRT_SANITIZER_PRELOAD "")
if(OSGRT_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE OSGRT_SANITIZER_PRELOAD OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(OSGRT_ASAN_OPTIONS
    "abort_on_error=0:detect_leaks=1:strict_string_checks=1:check_initialization_order=1")
  list(APPEND OSGRT_TEST_ENVIRONMENT
    "ASAN_OPTIONS=${OSGRT_ASAN_OPTIONS}"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/sanitizers/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "OSGRT_SANITIZER_PRELOAD=${OSGRT_SANITIZER_PRELOAD}")
endif()
if(OSGRT_HAVE_FORK)
  list(APPEND OSGRT_TEST_ENVIRONMENT "PATH=${OSGRT_OSG_BINDIR}:$ENV{PATH}")
endif()

# osgrt_add_test(NAME name COMMAND cmd... [NEEDS_FORK] [XVFB_VIEWER] [LABELS l...] [TIMEOUT s])
# XVFB_VIEWER: the test drives an osgviewer window on its own Xvfb (tests/fork/xvfb-viewer.sh).
# Such tests run one at a time: two software-GL viewers beside a third test on the 2-core CI
# machine once left a viewer without a window for 30 s.
function(osgrt_add_test)
  cmake_parse_arguments(T "NEEDS_FORK;XVFB_VIEWER" "NAME;TIMEOUT" "COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  if(T_NEEDS_FORK AND NOT OSGRT_HAVE_FORK)
    add_test(NAME ${T_NAME} COMMAND sh -c "echo 'skipped: needs the patched OSG fork (configured with OSGRT_USE_SYSTEM_OSG=ON)'; exit 77")
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES
    ENVIRONMENT "${OSGRT_TEST_ENVIRONMENT};${T_ENVIRONMENT}"
    SKIP_RETURN_CODE 77
    TIMEOUT ${T_TIMEOUT}
    LABELS "${T_LABELS}")
  if(T_XVFB_VIEWER)
    set_tests_properties(${T_NAME} PROPERTIES RESOURCE_LOCK osgrt_xvfb_viewer)
  endif()
endfunction()

# osgrt_add_mutation_test(NAME name [SHADER file sed-script...] [ENV NAME=VALUE...]
#                         EXPECT pattern... [REJECT pattern...] COMMAND cmd...
#                         [NEEDS_FORK] [TIMEOUT s])
# A test of a test (label "mutation"): runs COMMAND, another test's command, with one break
# applied (a shader with a line changed by sed, loaded through OSGRT_SHADER_DIR, or an
# environment variable the test script honours for this check only) and passes only when that
# test fails with every EXPECT line in its output and no REJECT line (mutation/expect_failure.sh).
# The sed scripts must not contain ';' (a CMake list separator).
function(osgrt_add_mutation_test)
  cmake_parse_arguments(M "NEEDS_FORK" "NAME;TIMEOUT" "SHADER;ENV;EXPECT;REJECT;COMMAND" ${ARGN})
  if(NOT M_EXPECT)
    message(FATAL_ERROR "mutation test ${M_NAME}: no EXPECT pattern")
  endif()
  set(runner sh "${PROJECT_SOURCE_DIR}/tests/mutation/expect_failure.sh")
  list(LENGTH M_SHADER shader_words)
  math(EXPR odd "${shader_words} % 2")
  if(odd)
    message(FATAL_ERROR "mutation test ${M_NAME}: SHADER takes pairs of file and sed script")
  endif()
  while(M_SHADER)
    list(POP_FRONT M_SHADER file script)
    list(APPEND runner --shader "${file}" "${script}")
  endwhile()
  foreach(assignment IN LISTS M_ENV)
    list(APPEND runner --env "${assignment}")
  endforeach()
  list(POP_FRONT M_EXPECT first_expect)
  foreach(pattern IN LISTS M_EXPECT)
    list(APPEND runner --expect "${pattern}")
  endforeach()
  foreach(pattern IN LISTS M_REJECT)
    list(APPEND runner --reject "${pattern}")
  endforeach()
  set(fork)
  if(M_NEEDS_FORK)
    set(fork NEEDS_FORK)
  endif()
  set(timeout 300)
  if(M_TIMEOUT)
    set(timeout ${M_TIMEOUT})
  endif()
  osgrt_add_test(NAME ${M_NAME} COMMAND ${runner} "${first_expect}" ${M_COMMAND}
    ${fork} LABELS mutation TIMEOUT ${timeout})
endfunction()

foreach(dir fork gl collect reference texture-lod flip accel pack graph raytrace bench soak intersection embree cli mutation runner kit view device packaging)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

osgrt_add_test(NAME clang_format_applied
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.sh" LABELS style)
# The table is written at configure time by the top-level CMakeLists.txt (layout/TargetLinks.cmake).
osgrt_add_test(NAME layout_product_targets_link_no_tests
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/layout/product_targets_link_no_tests.sh"
          "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/target-links.tsv"
  LABELS layout)
osgrt_add_test(NAME scenes_match_generator
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes_match_generator.sh"
          $<TARGET_FILE:osgrt-make-scenes>
  LABELS scenes)
