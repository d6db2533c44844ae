#include "EffectiveState.h"

#include <osg/LightModel>

namespace osgrt
{

namespace
{

MaterialValues frontFace(const osg::Material& material)
{
    MaterialValues values;
    values.ambient = material.getAmbient(osg::Material::FRONT);
    values.diffuse = material.getDiffuse(osg::Material::FRONT);
    values.specular = material.getSpecular(osg::Material::FRONT);
    values.emission = material.getEmission(osg::Material::FRONT);
    values.shininess = material.getShininess(osg::Material::FRONT);
    values.colorMode = material.getColorMode();
    return values;
}

// GL's defaults for state no StateSet on the path sets. OSG attributes have protected
// destructors, hence the ref_ptr; they are never modified.
const osg::Material& defaultMaterial()
{
    static const osg::ref_ptr<osg::Material> material = new osg::Material;
    return *material;
}

const osg::LightModel& defaultLightModel()
{
    static const osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
    return *lightModel;
}

} // namespace

void readEffectiveState(const StateAccumulator& state, CollectedDrawable& drawable)
{
    const auto* material =
        dynamic_cast<const osg::Material*>(state.attribute(osg::StateAttribute::MATERIAL));
    drawable.material = frontFace(material ? *material : defaultMaterial());

    const osg::StateAttribute* textureAttribute =
        state.textureAttribute(0, osg::StateAttribute::TEXTURE);
    const osg::Texture* texture = textureAttribute ? textureAttribute->asTexture() : nullptr;
    drawable.texture =
        texture && state.isTextureModeOn(0, texture->getTextureTarget()) ? texture : nullptr;

    const auto* texEnv =
        dynamic_cast<const osg::TexEnv*>(state.textureAttribute(0, osg::StateAttribute::TEXENV));
    drawable.texEnvMode = texEnv ? texEnv->getMode() : osg::TexEnv::MODULATE;
    drawable.texEnvColor = texEnv ? texEnv->getColor() : osg::Vec4(0.0f, 0.0f, 0.0f, 0.0f);

    const auto* texGen =
        dynamic_cast<const osg::TexGen*>(state.textureAttribute(0, osg::StateAttribute::TEXGEN));
    drawable.texGen = texGen && state.isTextureModeOn(0, GL_TEXTURE_GEN_S) ? texGen : nullptr;

    drawable.lightingEnabled = state.isModeOn(GL_LIGHTING, false);

    const auto* lightModel =
        dynamic_cast<const osg::LightModel*>(state.attribute(osg::StateAttribute::LIGHTMODEL));
    const osg::LightModel& effectiveLightModel = lightModel ? *lightModel : defaultLightModel();
    drawable.lightModelAmbient = effectiveLightModel.getAmbientIntensity();
    drawable.twoSidedLighting = effectiveLightModel.getTwoSided();
    drawable.localViewer = effectiveLightModel.getLocalViewer();
}

} // namespace osgrt
