#include "TestScenes.h"

#include <osg/Material>

namespace osgrt_test
{

osg::ref_ptr<osg::Geode> makeUnlitObject(const std::string& name, osg::Geometry* geometry,
                                         const osg::Vec4& colour)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(name);
    geometry->setName(name);
    geode->addDrawable(geometry);
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
    osg::StateSet* stateSet = geode->getOrCreateStateSet();
    stateSet->setAttributeAndModes(material.get());
    stateSet->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    return geode;
}

osg::ref_ptr<osg::LightSource> makeLightSource(osg::Light* light)
{
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setLight(light);
    return source;
}

} // namespace osgrt_test
