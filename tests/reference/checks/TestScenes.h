#ifndef OSGRT_TESTS_REFERENCE_TESTSCENES_H
#define OSGRT_TESTS_REFERENCE_TESTSCENES_H

// Scene pieces the reference tests need beyond scenes/generator/SceneBuilding.h (whose quads,
// spheres, materials and reflection marking they reuse).

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Light>
#include <osg/LightSource>
#include <osg/Vec4>

#include <string>

namespace osgrt_test
{

/// A Geode drawn unlit (GL_LIGHTING off) in `colour`: its Material's diffuse, which
/// osg::Material::apply() makes the current colour (ColorMode OFF).
osg::ref_ptr<osg::Geode> makeUnlitObject(const std::string& name, osg::Geometry* geometry,
                                         const osg::Vec4& colour);

/// A LightSource holding `light` (RELATIVE_RF: placed by the path above it, here the root).
osg::ref_ptr<osg::LightSource> makeLightSource(osg::Light* light);

} // namespace osgrt_test

#endif
