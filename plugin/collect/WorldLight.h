#ifndef OSGRT_COLLECT_WORLDLIGHT_H
#define OSGRT_COLLECT_WORLDLIGHT_H

#include "CollectedScene.h"

#include <osg/Light>
#include <osg/Matrixd>

namespace osgrt
{

/// Converts `light` to a CollectedLight in the frame `toFrame` maps its local coordinates to
/// (the LightSource's local-to-world matrix, or identity for eye-relative lights).
///
/// This is what glLight does with the modelview current when the light is applied:
/// - the position is a homogeneous point, p' = p * M (OSG's row vectors), so a directional
///   light (w = 0) ignores the translation; a positional one is then divided by w, and a
///   directional one has its xyz normalised (GL uses the unit VP vector for w = 0);
/// - the spot direction is multiplied by the upper 3x3 of M (GL spec: "transformed by the upper
///   3x3 of the modelview", not by the normal matrix) and normalised.
CollectedLight makeCollectedLight(const osg::Light& light, const osg::Matrixd& toFrame,
                                  CollectedLight::Source source, bool eyeRelative,
                                  const std::string& name);

} // namespace osgrt

#endif
