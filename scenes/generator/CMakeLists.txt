add_executable(osgrt-make-scenes make_scenes.cpp SceneBuilding.cpp DefaultScene.cpp)
target_link_libraries(osgrt-make-scenes PRIVATE osgRaytrace::osg)
