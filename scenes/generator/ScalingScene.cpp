#include "ScalingScene.h"

#include "SceneBuilding.h"

#include <osg/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace osgrt::scenes
{

namespace
{

const double wallMinX = -6.0, wallMaxX = 6.0;
const double wallMinZ = -4.5, wallMaxZ = 4.5;
const double wallY = 8.0;

// The wall's depth y(x, z): gentle hills of +-0.33 around wallY, so the traced surface is not a
// plane (a plane would let any acceleration structure find it trivially) yet stays far from the
// eye. Its partial derivatives give the analytic normal.
double relief(double x, double z)
{
    return wallY + 0.25 * std::sin(1.3 * x + 0.4) * std::cos(1.1 * z) +
           0.08 * std::sin(4.1 * x - 2.3 * z);
}

osg::Vec3 reliefNormal(double x, double z)
{
    const double dydx = 0.25 * 1.3 * std::cos(1.3 * x + 0.4) * std::cos(1.1 * z) +
                        0.08 * 4.1 * std::cos(4.1 * x - 2.3 * z);
    const double dydz = -0.25 * 1.1 * std::sin(1.3 * x + 0.4) * std::sin(1.1 * z) -
                        0.08 * 2.3 * std::cos(4.1 * x - 2.3 * z);
    // The surface y - relief(x, z) = 0 has gradient (-dydx, 1, -dydz); the wall faces -y.
    osg::Vec3 normal(float(dydx), -1.0f, float(dydz));
    normal.normalize();
    return normal;
}

// One tile of the wall over [x0, x1] x [z0, z1] as an indexed grid of n x n quads, each split
// into two triangles wound counter-clockwise about -y (the side facing the mirror).
osg::ref_ptr<osg::Geometry> makeReliefTile(double x0, double x1, double z0, double z1, int n)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    vertices->reserve((n + 1) * (n + 1));
    normals->reserve((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
    {
        // Shared tile edges are computed from the same expression on both sides, so
        // neighbouring tiles meet without cracks.
        const double z = z0 + (z1 - z0) * j / n;
        for (int i = 0; i <= n; ++i)
        {
            const double x = x0 + (x1 - x0) * i / n;
            vertices->push_back(osg::Vec3(float(x), float(relief(x, z)), float(z)));
            normals->push_back(reliefNormal(x, z));
        }
    }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    triangles->reserve(6 * n * n);
    const unsigned row = n + 1;
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            // +x then +z is counter-clockwise seen from -y.
            const unsigned a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            for (unsigned index : {a, b, d, a, d, c})
                triangles->push_back(index);
        }
    }
    geometry->setVertexArray(vertices);
    geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(triangles);
    return geometry;
}

} // namespace

int scalingSceneQuadsPerTileSide(long targetTriangles)
{
    const double perTile =
        double(targetTriangles) / double(scalingSceneTilesPerSide * scalingSceneTilesPerSide) / 2.0;
    return std::max(1, int(std::lround(std::sqrt(std::max(perTile, 0.0)))));
}

long scalingSceneWallTriangles(int quadsPerTileSide)
{
    return 2L * scalingSceneTilesPerSide * scalingSceneTilesPerSide * quadsPerTileSide *
           quadsPerTileSide;
}

osg::ref_ptr<osg::Node> makeScalingScene(int quadsPerTileSide)
{
    const int n = std::max(1, quadsPerTileSide);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("scaling-" + std::to_string(scalingSceneWallTriangles(n)));
    root->addDescription(
        "osgRaytrace scaling scene: a full-screen mirror (y = 0, ReflectionCoefficient 1) seen "
        "from (0, 3, 0) looking at the origin, z up, and behind the eye a relief wall around "
        "y = 8 of " +
        std::to_string(scalingSceneWallTriangles(n)) + " triangles in " +
        std::to_string(scalingSceneTilesPerSide * scalingSceneTilesPerSide) +
        " tiles, seen only in the mirror. Every size shows the same picture.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, 4.0f, 1.5f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.05f, 0.01f, *root->getOrCreateStateSet()));

    // makeQuad faces along u x v: (z, x) faces +y, towards the eye.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-1.6f, 0.0f, -1.25f), osg::Vec3(0, 0, 2.5f), osg::Vec3(3.2f, 0, 0)),
        makeMaterial(osg::Vec4(0.05f, 0.05f, 0.06f, 1), osg::Vec4(0.5f, 0.5f, 0.5f, 1), 96));
    setReflectionCoefficient(*mirror, 1.0f);
    root->addChild(mirror);

    const osg::Vec4 noSpecular(0, 0, 0, 1);
    osg::ref_ptr<osg::Material> light =
        makeMaterial(osg::Vec4(0.85f, 0.75f, 0.55f, 1), noSpecular, 0);
    osg::ref_ptr<osg::Material> dark = makeMaterial(osg::Vec4(0.3f, 0.5f, 0.7f, 1), noSpecular, 0);
    const int tiles = scalingSceneTilesPerSide;
    for (int tz = 0; tz < tiles; ++tz)
    {
        for (int tx = 0; tx < tiles; ++tx)
        {
            const double x0 = wallMinX + (wallMaxX - wallMinX) * tx / tiles;
            const double x1 = wallMinX + (wallMaxX - wallMinX) * (tx + 1) / tiles;
            const double z0 = wallMinZ + (wallMaxZ - wallMinZ) * tz / tiles;
            const double z1 = wallMinZ + (wallMaxZ - wallMinZ) * (tz + 1) / tiles;
            root->addChild(makeObject("wall-" + std::to_string(tx) + "-" + std::to_string(tz),
                                      makeReliefTile(x0, x1, z0, z1, n),
                                      ((tx + tz) % 2 == 0 ? light : dark).get()));
        }
    }
    return root;
}

} // namespace osgrt::scenes
