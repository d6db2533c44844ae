// The sixteen distinctive colours of sixteen-textures.osgt, shared with nothing else
// but listed once so the scene's description and code agree on them.
#pragma once

#include <osg/Vec3>

#include <array>

namespace osgrt::scenes
{

// Channels from {0, 0.5, 1}, no two closer than 0.5 in some channel, none grey and none
// near osgViewer's clear colour (0.2, 0.2, 0.4): a test can find each one by colour.
inline constexpr std::array<std::array<float, 3>, 16> sixteenTextureColours = {{
    {1, 0, 0},
    {0, 1, 0},
    {0, 0, 1},
    {1, 1, 0},
    {1, 0, 1},
    {0, 1, 1},
    {1, 0.5f, 0},
    {1, 0, 0.5f},
    {0.5f, 1, 0},
    {0, 1, 0.5f},
    {0.5f, 0, 1},
    {0, 0.5f, 1},
    {1, 0.5f, 0.5f},
    {0.5f, 1, 0.5f},
    {0.5f, 0.5f, 1},
    {1, 1, 0.5f},
}};

} // namespace osgrt::scenes
