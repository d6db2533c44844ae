#include "GeometryTriangulator.h"

#include "ArrayAccess.h"
#include "PrimitiveTriangles.h"
#include "TriangleQuality.h"

#include <osg/BoundingBox>

#include <algorithm>
#include <cmath>

namespace osgrt
{

namespace
{

// An attribute array as OSG draws it: which element feeds a given vertex of a triangle.
struct BoundArray
{
    const osg::Array* array = nullptr;

    explicit BoundArray(const osg::Array* candidate)
    {
        if (!candidate || candidate->getNumElements() == 0) return;
        switch (candidate->getBinding())
        {
        case osg::Array::BIND_PER_VERTEX:
        case osg::Array::BIND_PER_PRIMITIVE_SET:
        case osg::Array::BIND_OVERALL:
            array = candidate;
            break;
        default:
            break;
        }
    }

    unsigned int elementFor(unsigned int vertexIndex, unsigned int primitiveSet) const
    {
        switch (array->getBinding())
        {
        case osg::Array::BIND_PER_PRIMITIVE_SET:
            return primitiveSet;
        case osg::Array::BIND_OVERALL:
            return 0;
        default:
            return vertexIndex;
        }
    }
};

bool isUsableNormal(const osg::Vec3d& n)
{
    const double length2 = n.length2();
    return std::isfinite(length2) && length2 > 0.0;
}

double upperDeterminant(const osg::Matrixd& m)
{
    return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
           m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
           m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

osg::BoundingSphered enclosingSphere(const std::vector<osg::Vec3d>& points)
{
    osg::BoundingBoxd box;
    for (const osg::Vec3d& p : points)
        box.expandBy(p);
    const osg::Vec3d centre = box.center();
    double radius2 = 0.0;
    for (const osg::Vec3d& p : points)
        radius2 = std::max(radius2, (p - centre).length2());
    return osg::BoundingSphered(centre, std::sqrt(radius2));
}

} // namespace

TriangulationResult triangulateGeometry(const osg::Geometry& geometry, const osg::Matrixd& toWorld,
                                        bool textured, CollectedDrawable& drawable,
                                        CollectStats& stats)
{
    if (geometry.containsDeprecatedData()) return TriangulationResult::SkippedDeprecatedData;
    const osg::Array* vertices = geometry.getVertexArray();
    if (!vertices || vertices->getNumElements() == 0) return TriangulationResult::SkippedNoVertices;
    osg::Vec3d probe;
    if (!readPosition(*vertices, 0, probe)) return TriangulationResult::SkippedUnreadableVertices;

    const std::vector<IndexedTriangle> triangles = collectTriangleIndices(geometry, stats);

    BoundArray normals(geometry.getNormalArray());
    osg::Vec3d normalProbe;
    if (normals.array && !readDirection(*normals.array, 0, normalProbe)) normals.array = nullptr;

    BoundArray colors(geometry.getColorArray());
    osg::Vec4 colorProbe;
    if (colors.array && !readColor(*colors.array, 0, colorProbe)) colors.array = nullptr;

    // Texture coordinates are always per vertex for OSG's draw (no binding check there).
    const osg::Array* texCoords = textured ? geometry.getTexCoordArray(0) : nullptr;
    osg::Vec2 texCoordProbe;
    if (texCoords && !readTexCoord(*texCoords, 0, texCoordProbe)) texCoords = nullptr;
    if (textured && !texCoords) ++stats.texturedWithoutTexCoords;

    osg::Matrixd inverse;
    const bool invertible = inverse.invert(toWorld);
    const bool mirrored = upperDeterminant(toWorld) < 0.0;
    drawable.normalsGenerated = !normals.array;

    const unsigned int numVertices = vertices->getNumElements();
    for (const IndexedTriangle& triangle : triangles)
    {
        unsigned int index[3] = {triangle.index[0], triangle.index[1], triangle.index[2]};
        if (mirrored) std::swap(index[1], index[2]);
        if (index[0] >= numVertices || index[1] >= numVertices || index[2] >= numVertices)
        {
            ++stats.trianglesDroppedBadIndex;
            continue;
        }

        osg::Vec3d world[3];
        for (int v = 0; v < 3; ++v)
        {
            osg::Vec3d local;
            readPosition(*vertices, index[v], local);
            world[v] = local * toWorld;
        }
        const TriangleVerdict verdict = classifyTriangle(world[0], world[1], world[2]);
        if (verdict == TriangleVerdict::NonFinite)
        {
            ++stats.trianglesDroppedNonFinite;
            continue;
        }
        if (verdict == TriangleVerdict::Degenerate)
        {
            ++stats.trianglesDroppedDegenerate;
            continue;
        }
        ++stats.trianglesAccepted;

        osg::Vec3d face = (world[1] - world[0]) ^ (world[2] - world[0]);
        face.normalize();

        for (int v = 0; v < 3; ++v)
        {
            drawable.positions.push_back(world[v]);

            osg::Vec3d normal = face;
            if (normals.array)
            {
                osg::Vec3d local;
                bool usable =
                    invertible &&
                    readDirection(*normals.array,
                                  normals.elementFor(index[v], triangle.primitiveSet), local);
                if (usable)
                {
                    // Matrixd::transform3x3(m, v) is the column product m * v, i.e. the row
                    // vector v * m^T: with m = M^-1 that is n * (M^-1)^T.
                    normal = osg::Matrixd::transform3x3(inverse, local);
                    usable = isUsableNormal(normal);
                }
                if (usable)
                    normal.normalize();
                else
                {
                    normal = face;
                    ++stats.normalsRepaired;
                }
            }
            drawable.normals.push_back(normal);

            if (textured)
            {
                osg::Vec2 st(0.0f, 0.0f);
                if (texCoords) readTexCoord(*texCoords, index[v], st);
                drawable.texCoords.push_back(st);
            }
            if (colors.array)
            {
                osg::Vec4 color(1.0f, 1.0f, 1.0f, 1.0f);
                readColor(*colors.array, colors.elementFor(index[v], triangle.primitiveSet), color);
                drawable.colors.push_back(color);
            }
        }
    }

    if (drawable.positions.empty()) return TriangulationResult::NoTriangles;
    drawable.worldBound = enclosingSphere(drawable.positions);
    return TriangulationResult::Triangles;
}

} // namespace osgrt
