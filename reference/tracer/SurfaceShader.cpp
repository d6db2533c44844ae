#include "SurfaceShader.h"

#include "FixedFunctionLighting.h"
#include "LightPlacement.h"
#include "MaterialColours.h"
#include "TexEnvFunction.h"

#include <algorithm>

namespace osgrt::reference
{

namespace
{

osg::Vec4d clamped(osg::Vec4d colour)
{
    for (int c = 0; c < 4; ++c)
        colour[c] = std::clamp(colour[c], 0.0, 1.0);
    return colour;
}

std::string describe(const CollectedDrawable& drawable, std::size_t index)
{
    return "drawable " + std::to_string(index) + " \"" + drawable.name + "\"";
}

} // namespace

SurfaceShader::SurfaceShader(const CollectedScene& scene, const ViewerCamera& camera)
    : _scene(scene), _worldLights(placeLightsInWorld(scene.lights, camera))
{
    _eyeSpaceZ = camera.eyeDirectionToWorld(osg::Vec3d(0.0, 0.0, 1.0));
    _eyeSpaceZ.normalize();

    for (std::size_t i = 0; i < scene.drawables.size(); ++i)
    {
        const CollectedDrawable& drawable = scene.drawables[i];
        _samplers.emplace_back(drawable.texture.get());
        if (!_samplers.back().unsupportedReason().empty())
            _warnings.push_back(describe(drawable, i) +
                                ": drawn untextured: " + _samplers.back().unsupportedReason());
        if (drawable.texGen.valid() && drawable.texture.valid())
            _warnings.push_back(describe(drawable, i) +
                                ": TexGen is not modelled; its texcoord array (or (0,0)) is used");
    }
}

osg::Vec3d SurfaceShader::primaryViewerDirection(std::size_t drawableIndex,
                                                 const osg::Vec3d& direction) const
{
    return _scene.drawables[drawableIndex].localViewer ? -direction : _eyeSpaceZ;
}

osg::Vec4d SurfaceShader::shade(std::size_t drawableIndex, const SurfacePoint& point,
                                const osg::Vec3d& toViewer) const
{
    const CollectedDrawable& drawable = _scene.drawables[drawableIndex];
    const osg::Vec4d current = currentColour(drawable.material, point);

    osg::Vec4d colour;
    if (drawable.lightingEnabled)
    {
        const bool flip = drawable.twoSidedLighting && !point.frontFacing;
        const osg::Vec3d normal = flip ? -point.shadingNormal : point.shadingNormal;
        colour = evaluateLighting(applyColorMaterial(drawable.material, current),
                                  osg::Vec4d(drawable.lightModelAmbient), _worldLights,
                                  point.position, normal, toViewer);
    }
    else
    {
        colour = clamped(current);
    }

    const TextureSampler& sampler = _samplers[drawableIndex];
    if (sampler.valid() && point.hasTexCoord)
        colour = applyTexEnv(drawable.texEnvMode, sampler.format(), colour,
                             sampler.sample(point.texCoord, point.textureLod),
                             osg::Vec4d(drawable.texEnvColor));
    return colour;
}

} // namespace osgrt::reference
