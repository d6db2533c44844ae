# Long runs (label "soak"): memory and GL objects stay flat while a scene renders and reloads.
osgrt_add_test(NAME soak_keeps_memory_and_gl_objects_flat
  COMMAND osgrt-soak "${PROJECT_SOURCE_DIR}/scenes/animated-mirror.osgt.raytrace"
          --frames 10000 --reload-every 1000
  NEEDS_FORK LABELS soak TIMEOUT 600)
