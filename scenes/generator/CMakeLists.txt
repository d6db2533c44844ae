add_executable(osgrt-make-scenes make_scenes.cpp SceneBuilding.cpp CornellRoom.cpp
  DefaultScene.cpp CornellBoxScene.cpp FacingMirrorsScene.cpp CurvedMirrorTexturesScene.cpp
  SixteenTexturesScene.cpp SeveralLightsScene.cpp AnimatedMirrorScene.cpp
  InstancedShapesScene.cpp AnimatedShapesScene.cpp)
target_link_libraries(osgrt-make-scenes PRIVATE osgRaytrace::osg)
