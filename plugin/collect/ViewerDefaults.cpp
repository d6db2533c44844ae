#include "ViewerDefaults.h"

#include <osg/LightModel>
#include <osg/Material>

namespace osgrt
{

osg::ref_ptr<osg::StateSet> createViewerGlobalStateSet()
{
    osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;

    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    stateSet->setAttributeAndModes(material.get(), osg::StateAttribute::ON);

    stateSet->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    stateSet->setMode(GL_LIGHT0, osg::StateAttribute::ON);

    osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
    lightModel->setAmbientIntensity(osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
    stateSet->setAttributeAndModes(lightModel.get(), osg::StateAttribute::ON);
    return stateSet;
}

osg::ref_ptr<osg::Light> createViewerHeadlight()
{
    osg::ref_ptr<osg::Light> light = new osg::Light;
    light->setLightNum(0);
    light->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    light->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
    light->setSpecular(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
    return light;
}

} // namespace osgrt
