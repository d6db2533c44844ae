# The reference ray tracer: camera, BVH, GL fixed-function shading per fragment, reflections.
add_library(osgrt_reference_tracer STATIC
  Bvh.cpp
  FixedFunctionLighting.cpp
  LightPlacement.cpp
  MaterialColours.cpp
  PathSignature.cpp
  ReferenceRenderer.cpp
  RayCones.cpp
  ReflectionTracer.cpp
  SubPixelPattern.cpp
  SurfacePoint.cpp
  SurfaceShader.cpp
  TexEnvFunction.cpp
  TextureSampler.cpp
  TraceScene.cpp
  TriangleIntersection.cpp
  ViewerCamera.cpp)
target_link_libraries(osgrt_reference_tracer PUBLIC osgRaytrace::collect osgrt_reference_image)
