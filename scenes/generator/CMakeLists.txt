# The scene-building helpers and the scaling scene, shared by the generators and the tests that
# build scenes in code.
add_library(osgrt_scene_building STATIC SceneBuilding.cpp ScalingScene.cpp)
target_include_directories(osgrt_scene_building PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgrt_scene_building PUBLIC osgRaytrace::osg)

add_executable(osgrt-make-scenes make_scenes.cpp CornellRoom.cpp
  DefaultScene.cpp CornellBoxScene.cpp FacingMirrorsScene.cpp CurvedMirrorTexturesScene.cpp
  SixteenTexturesScene.cpp SeveralLightsScene.cpp AnimatedMirrorScene.cpp
  InstancedShapesScene.cpp AnimatedShapesScene.cpp)
target_link_libraries(osgrt-make-scenes PRIVATE osgrt_scene_building osgRaytrace::osg)

add_executable(osgrt-make-scaling-scene make_scaling_scene.cpp)
target_link_libraries(osgrt-make-scaling-scene PRIVATE osgrt_scene_building osgRaytrace::osg)
