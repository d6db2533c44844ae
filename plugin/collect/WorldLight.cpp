#include "WorldLight.h"

namespace osgrt
{

CollectedLight makeCollectedLight(const osg::Light& light, const osg::Matrixd& toFrame,
                                  CollectedLight::Source source, bool eyeRelative,
                                  const std::string& name)
{
    CollectedLight collected;
    collected.source = source;
    collected.eyeRelative = eyeRelative;
    collected.lightNum = static_cast<unsigned int>(light.getLightNum());
    collected.name = name;

    osg::Vec4d position = osg::Vec4d(light.getPosition()) * toFrame;
    if (position.w() != 0.0)
    {
        position /= position.w();
    }
    else
    {
        osg::Vec3d towardsLight(position.x(), position.y(), position.z());
        towardsLight.normalize();
        position.set(towardsLight.x(), towardsLight.y(), towardsLight.z(), 0.0);
    }
    collected.position = position;

    osg::Vec3d spot = osg::Matrixd::transform3x3(osg::Vec3d(light.getDirection()), toFrame);
    spot.normalize();
    collected.spotDirection = spot;

    collected.ambient = light.getAmbient();
    collected.diffuse = light.getDiffuse();
    collected.specular = light.getSpecular();
    collected.constantAttenuation = light.getConstantAttenuation();
    collected.linearAttenuation = light.getLinearAttenuation();
    collected.quadraticAttenuation = light.getQuadraticAttenuation();
    collected.spotExponent = light.getSpotExponent();
    collected.spotCutoff = light.getSpotCutoff();
    return collected;
}

} // namespace osgrt
