#include "pack/MaterialTable.h"

#include <cstring>

namespace osgrt
{

namespace
{

std::uint32_t bitsOf(float value)
{
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
}

} // namespace

MaterialTable::Key MaterialTable::keyOf(const PackedMaterial& material)
{
    Key key{};
    std::size_t k = 0;
    for (const osg::Vec4* colour :
         {&material.values.ambient, &material.values.diffuse, &material.values.specular,
          &material.values.emission, &material.texEnvColor})
        for (int c = 0; c < 4; ++c)
            key[k++] = bitsOf((*colour)[c]);
    key[k++] = bitsOf(material.values.shininess);
    key[k++] = std::uint32_t(material.values.colorMode);
    key[k++] = std::uint32_t(material.texEnvMode);
    return key;
}

int MaterialTable::add(const CollectedDrawable& drawable)
{
    PackedMaterial material;
    material.values = drawable.material;
    material.texEnvMode = drawable.texEnvMode;
    material.texEnvColor = drawable.texEnvColor;

    const auto inserted = _index.emplace(keyOf(material), int(_materials.size()));
    if (inserted.second)
        _materials.push_back(material);
    else
        ++_merged;
    return inserted.first->second;
}

} // namespace osgrt
