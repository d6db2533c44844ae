# Long runs (label "soak"): memory and GL objects stay flat while a scene renders and reloads.
# Under ASan, freed blocks wait in its quarantine (256 MiB by default) before reuse, so resident
# memory climbs by design; without the quarantine the same bound holds, and LeakSanitizer checks
# the leaks at exit.
set(soak_environment "")
if(OSGRT_SANITIZE)
  set(soak_environment "ASAN_OPTIONS=${OSGRT_ASAN_OPTIONS}:quarantine_size_mb=0")
endif()
osgrt_add_test(NAME soak_keeps_memory_and_gl_objects_flat
  COMMAND osgrt-soak "${PROJECT_SOURCE_DIR}/scenes/animated-mirror.osgt.raytrace"
          --frames 10000 --reload-every 1000
  NEEDS_FORK LABELS soak TIMEOUT 600 ENVIRONMENT ${soak_environment})
