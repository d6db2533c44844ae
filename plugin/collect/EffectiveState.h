#ifndef OSGRT_COLLECT_EFFECTIVESTATE_H
#define OSGRT_COLLECT_EFFECTIVESTATE_H

#include "CollectedScene.h"
#include "StateAccumulator.h"

namespace osgrt
{

/// Fills the state-derived fields of `drawable` (material, unit-0 texture, TexEnv and TexGen,
/// GL_LIGHTING, LightModel) from the state accumulated down its NodePath.
///
/// A texture counts only while its target mode (e.g. GL_TEXTURE_2D) is ON on unit 0, as in
/// fixed-function GL: StateSet::setTextureAttribute without the mode does not texture. Without a
/// Material, TexEnv or LightModel anywhere on the path, GL's defaults apply (osg::Material(),
/// MODULATE, LightModel ambient 0.2); GL_LIGHTING defaults to off.
void readEffectiveState(const StateAccumulator& state, CollectedDrawable& drawable);

} // namespace osgrt

#endif
