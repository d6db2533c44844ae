#ifndef OSGRT_REFERENCE_SURFACESHADER_H
#define OSGRT_REFERENCE_SURFACESHADER_H

#include "SurfacePoint.h"
#include "TextureSampler.h"
#include "ViewerCamera.h"

#include "collect/CollectedScene.h"

#include <osg/Vec3d>
#include <osg/Vec4d>

#include <string>
#include <vector>

namespace osgrt::reference
{

/// shade(hit) of docs/shading-model.md: the local colour of a surface point, without
/// reflection.
///
///   current  = vertex colour, or the colour osg::Material::apply() set (MaterialColours.h)
///   lit      = GL_LIGHTING on:  evaluateLighting(colour material applied, n, VP_e), RGB clamped
///              GL_LIGHTING off: current, clamped
///   n        = the renormalised interpolated normal; negated on a back-facing point when the
///              LightModel is two-sided (with the front material: the collector records no
///              back material), left as it is otherwise, exactly as GL does
///   result   = applyTexEnv(TexEnv mode, lit, bilinear texel of unit 0, TexEnv colour) when the
///              drawable is textured, else lit
class SurfaceShader
{
public:
    /// Places the scene's lights in world space for `camera` and prepares each drawable's
    /// texture. Problems that make the image differ from GL's (unsupported textures, TexGen)
    /// are listed in warnings().
    SurfaceShader(const CollectedScene& scene, const ViewerCamera& camera);

    /// The local RGBA of drawable `drawableIndex` at `point`; `toViewer` is VP_e, the unit
    /// vector the specular term's halfway vector uses.
    osg::Vec4d shade(std::size_t drawableIndex, const SurfacePoint& point,
                     const osg::Vec3d& toViewer) const;

    /// VP_e for a point seen directly by the camera (a primary ray of direction d): for a local
    /// viewer the unit vector to the eye, -d; for a non-local one eye-space +z in world space.
    osg::Vec3d primaryViewerDirection(std::size_t drawableIndex, const osg::Vec3d& direction) const;

    const std::vector<std::string>& warnings() const { return _warnings; }
    /// The texture sampler of drawable `drawableIndex` (valid() false when it has none).
    const TextureSampler& sampler(std::size_t drawableIndex) const
    {
        return _samplers[drawableIndex];
    }

private:
    const CollectedScene& _scene;
    std::vector<CollectedLight> _worldLights;
    std::vector<TextureSampler> _samplers;
    osg::Vec3d _eyeSpaceZ;
    std::vector<std::string> _warnings;
};

} // namespace osgrt::reference

#endif
