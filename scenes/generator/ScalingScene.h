// The scaling scene: the same picture at any triangle count, so that frame-time differences
// between its sizes come from the number of triangles the reflections are traced against, not
// from how much of the screen they cover.
#pragma once

#include <osg/Node>
#include <osg/Vec3d>

namespace osgrt::scenes
{

/// The view every size of the scaling scene is measured from (osgrt-render's --camera): the
/// mirror fills the whole image at any aspect ratio up to 2:1, and every reflection ray hits the
/// relief wall behind the eye.
struct ScalingSceneCamera
{
    osg::Vec3d eye{0.0, 3.0, 0.0};
    osg::Vec3d centre{0.0, 0.0, 0.0};
    osg::Vec3d up{0.0, 0.0, 1.0};
};

/// Tiles per side of the relief wall: its drawables are a fixed 8 x 8 grid at every size, so
/// only the triangles per drawable change with the size.
constexpr int scalingSceneTilesPerSide = 8;

/// Quads per tile side for about `targetTriangles` triangles in the wall (at least 1).
int scalingSceneQuadsPerTileSide(long targetTriangles);

/// Triangles the wall has with `quadsPerTileSide` (2 per quad); the mirror adds 2.
long scalingSceneWallTriangles(int quadsPerTileSide);

/// A full-screen flat mirror (ReflectionCoefficient 1) at y = 0 facing the camera, and behind
/// the camera a relief wall around y = 8 facing the mirror: a smooth height field over
/// x in [-6, 6], z in [-4.5, 4.5], split into scalingSceneTilesPerSide^2 tiles of
/// quadsPerTileSide^2 quads each, with analytic normals and two alternating materials. The wall
/// lies wholly behind the eye, so pass 1 culls it and only the reflections see it.
osg::ref_ptr<osg::Node> makeScalingScene(int quadsPerTileSide);

} // namespace osgrt::scenes
