#ifndef OSGRT_PACK_MATERIALTABLE_H
#define OSGRT_PACK_MATERIALTABLE_H

#include "collect/CollectedScene.h"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace osgrt
{

/// What a material record holds (shaders/scene_layout.glsl): a drawable's MaterialValues and
/// its TexEnv mode and colour.
struct PackedMaterial
{
    MaterialValues values;
    osg::TexEnv::Mode texEnvMode = osg::TexEnv::MODULATE;
    osg::Vec4 texEnvColor;
};

/// Deduplicates materials: drawables whose material record would be identical share one.
///
/// "Identical" is bit-identical float fields (compared as their 32-bit patterns), so the order
/// is strict even for NaNs; a -0 and a +0 count as different, which only costs a record.
class MaterialTable
{
public:
    /// Index of the record holding `drawable`'s material, adding one when it is new.
    int add(const CollectedDrawable& drawable);

    const std::vector<PackedMaterial>& materials() const { return _materials; }
    /// How many add() calls found their material already stored.
    unsigned int mergedCount() const { return _merged; }

private:
    using Key = std::array<std::uint32_t, 23>;
    static Key keyOf(const PackedMaterial& material);

    std::map<Key, int> _index;
    std::vector<PackedMaterial> _materials;
    unsigned int _merged = 0;
};

} // namespace osgrt

#endif
