#ifndef OSGRT_GRAPH_SCENEFEATUREDEFINES_H
#define OSGRT_GRAPH_SCENEFEATUREDEFINES_H

#include "collect/CollectedScene.h"
#include "pack/PackedScene.h"

#include <osg/StateSet>

#include <string>
#include <utility>
#include <vector>

namespace osgrt
{

/// What of the shading model a packed scene uses: pass 2's program is compiled for it
/// (the `scene-features` speed-up of options/OptionValues.def), so a scene without textures
/// carries no texture code instead of a branch on every hit that is never taken.
struct SceneFeatures
{
    /// Some drawable is packed with a texture (packed.drawableTexture >= 0): a rejected texture
    /// does not count, it is drawn untextured.
    bool textures = false;
    /// Some drawable has vertex colours (its record's colour offset is >= 0).
    bool vertexColors = false;
    /// Some light is a spot light (spotCutoff != 180).
    bool spotLights = false;
    int lightCount = 0;
};

/// The features of `packed`, which must be the packing of `collected`. Read from what the
/// records hold, the same facts the shader's run-time branches test.
SceneFeatures sceneFeatures(const CollectedScene& collected, const PackedScene& packed);

/// The preprocessor names (and values, "" for none) that compile pass 2's program for
/// `features` (options/SharedGlslConstants.h): a HAS name per feature present and the light
/// count. Empty when `specialize` is false: the general program, which tests each at run time.
std::vector<std::pair<std::string, std::string>> sceneFeatureDefines(const SceneFeatures& features,
                                                                     bool specialize);

/// Sets sceneFeatureDefines() on `state` (pass 2's StateSet).
void setSceneFeatureDefines(osg::StateSet& state, const SceneFeatures& features, bool specialize);

} // namespace osgrt

#endif
