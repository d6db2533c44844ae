// Every triangle-producing primitive mode and index type yields the triangles GL would draw,
// with the vertex order written out by hand here from the GL rules (strips alternate winding,
// fans and polygons pivot on the first vertex, quads split along their first diagonal).

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>

#include <array>
#include <vector>

namespace
{

using Triple = std::array<unsigned int, 3>;

// Points on the parabola y = x^2: no three distinct ones are collinear, so no triangle of any
// mode is dropped as degenerate.
osg::Vec3 vertex(unsigned int i)
{
    return osg::Vec3(float(i), float(i * i), 0.0f);
}

osg::ref_ptr<osg::Geometry> geometryWith(osg::PrimitiveSet* primitiveSet, unsigned int numVertices)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(osg::Array::BIND_PER_VERTEX);
    for (unsigned int i = 0; i < numVertices; ++i)
        vertices->push_back(vertex(i));
    geometry->setVertexArray(vertices.get());
    geometry->addPrimitiveSet(primitiveSet);
    return geometry;
}

osgrt::CollectedScene collect(osg::Geometry* geometry)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    return osgrt::collectScene(*geode);
}

// Checks that `scene` holds exactly the triangles `expected`, vertex by vertex.
void expectTriangles(const char* label, osg::Geometry* geometry,
                     const std::vector<Triple>& expected)
{
    const osgrt::CollectedScene scene = collect(geometry);
    const std::size_t got = scene.triangleCount();
    osgrt_test::report(got == expected.size(), __FILE__, __LINE__,
                       std::string(label) + ": " + std::to_string(got) + " triangles, expected " +
                           std::to_string(expected.size()));
    CHECK_EQ(scene.stats.trianglesAccepted, unsigned(expected.size()));
    CHECK_EQ(scene.stats.trianglesDroppedDegenerate, 0u);
    if (got != expected.size() || scene.drawables.size() != 1) return;
    const std::vector<osg::Vec3d>& positions = scene.drawables[0].positions;
    for (std::size_t t = 0; t < expected.size(); ++t)
        for (std::size_t v = 0; v < 3; ++v)
            osgrt_test::report(
                positions[3 * t + v] == osg::Vec3d(vertex(expected[t][v])), __FILE__, __LINE__,
                std::string(label) + ": triangle " + std::to_string(t) + " vertex " +
                    std::to_string(v) + " is " + osgrt_test::show(positions[3 * t + v]) +
                    ", expected " + osgrt_test::show(vertex(expected[t][v])));
}

template <class DrawElementsT>
osg::ref_ptr<DrawElementsT> elements(GLenum mode, std::initializer_list<unsigned int> indices)
{
    osg::ref_ptr<DrawElementsT> primitiveSet = new DrawElementsT(mode);
    for (unsigned int index : indices)
        primitiveSet->push_back(index);
    return primitiveSet;
}

} // namespace

int main()
{
    expectTriangles("DrawArrays TRIANGLES",
                    geometryWith(new osg::DrawArrays(GL_TRIANGLES, 0, 6), 6).get(),
                    {{0, 1, 2}, {3, 4, 5}});
    expectTriangles("DrawArrays TRIANGLES from first=3",
                    geometryWith(new osg::DrawArrays(GL_TRIANGLES, 3, 3), 6).get(), {{3, 4, 5}});
    // Odd-numbered strip triangles are emitted as (i, i+2, i+1) to keep one winding.
    expectTriangles("DrawArrays TRIANGLE_STRIP",
                    geometryWith(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 5), 5).get(),
                    {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}});
    expectTriangles("DrawArrays TRIANGLE_FAN",
                    geometryWith(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 5), 5).get(),
                    {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
    expectTriangles("DrawArrays POLYGON",
                    geometryWith(new osg::DrawArrays(GL_POLYGON, 0, 5), 5).get(),
                    {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
    expectTriangles("DrawArrays QUADS", geometryWith(new osg::DrawArrays(GL_QUADS, 0, 8), 8).get(),
                    {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}});
    // A quad strip of N quads has 2N + 2 vertices and gives 2N triangles: here N = 3.
    expectTriangles("DrawArrays QUAD_STRIP",
                    geometryWith(new osg::DrawArrays(GL_QUAD_STRIP, 0, 8), 8).get(),
                    {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4}, {4, 5, 6}, {5, 7, 6}});

    expectTriangles(
        "DrawElementsUByte TRIANGLES",
        geometryWith(elements<osg::DrawElementsUByte>(GL_TRIANGLES, {0, 2, 4, 1, 3, 5}).get(), 6)
            .get(),
        {{0, 2, 4}, {1, 3, 5}});
    expectTriangles(
        "DrawElementsUShort TRIANGLE_STRIP",
        geometryWith(elements<osg::DrawElementsUShort>(GL_TRIANGLE_STRIP, {5, 1, 4, 0}).get(), 6)
            .get(),
        {{5, 1, 4}, {1, 0, 4}});
    expectTriangles(
        "DrawElementsUInt QUADS",
        geometryWith(elements<osg::DrawElementsUInt>(GL_QUADS, {7, 6, 5, 4, 0, 1, 2, 3}).get(), 8)
            .get(),
        {{7, 6, 5}, {7, 5, 4}, {0, 1, 2}, {0, 2, 3}});
    expectTriangles(
        "DrawElementsUInt TRIANGLE_FAN",
        geometryWith(elements<osg::DrawElementsUInt>(GL_TRIANGLE_FAN, {3, 0, 1, 2}).get(), 4).get(),
        {{3, 0, 1}, {3, 1, 2}});
    expectTriangles(
        "DrawElementsUShort QUAD_STRIP",
        geometryWith(elements<osg::DrawElementsUShort>(GL_QUAD_STRIP, {0, 1, 2, 3, 4, 5}).get(), 6)
            .get(),
        {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4}});

    // Two fans back to back: lengths 4 and 5 from first = 0.
    osg::ref_ptr<osg::DrawArrayLengths> lengths = new osg::DrawArrayLengths(GL_TRIANGLE_FAN, 0);
    lengths->push_back(4);
    lengths->push_back(5);
    expectTriangles("DrawArrayLengths TRIANGLE_FAN", geometryWith(lengths.get(), 9).get(),
                    {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {4, 7, 8}});

    // Points and lines next to a triangle contribute nothing.
    {
        osg::ref_ptr<osg::Geometry> mixed =
            geometryWith(new osg::DrawArrays(GL_TRIANGLES, 0, 3), 6);
        mixed->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, 6));
        mixed->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 6));
        mixed->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, 6));
        mixed->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 0, 6));
        expectTriangles("TRIANGLES with points and lines", mixed.get(), {{0, 1, 2}});
    }

    // Several primitive sets of different kinds add up in order.
    {
        osg::ref_ptr<osg::Geometry> several =
            geometryWith(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 4), 8);
        several->addPrimitiveSet(elements<osg::DrawElementsUByte>(GL_TRIANGLES, {7, 6, 5}).get());
        expectTriangles("strip then elements", several.get(), {{0, 1, 2}, {1, 3, 2}, {7, 6, 5}});
    }

    // An index count that is not a multiple of 3: the complete triangles count, the tail is
    // ignored (and OSG's functor is not allowed to read past the indices).
    {
        osg::ref_ptr<osg::Geometry> ragged = geometryWith(
            elements<osg::DrawElementsUShort>(GL_TRIANGLES, {0, 1, 2, 3, 4, 5, 0}).get(), 6);
        const osgrt::CollectedScene scene = collect(ragged.get());
        CHECK_EQ(scene.triangleCount(), 2u);
        CHECK_EQ(scene.stats.primitiveSetsTruncated, 1u);
    }

    // Indices past the vertex array are dropped and counted, the rest kept.
    {
        osg::ref_ptr<osg::Geometry> outOfRange = geometryWith(
            elements<osg::DrawElementsUInt>(GL_TRIANGLES, {0, 1, 2, 0, 1, 99}).get(), 3);
        const osgrt::CollectedScene scene = collect(outOfRange.get());
        CHECK_EQ(scene.triangleCount(), 1u);
        CHECK_EQ(scene.stats.trianglesDroppedBadIndex, 1u);
    }

    // Vertex runs far past the vertex array are clipped, not enumerated: a count near 2^31
    // gives the two triangles the six vertices hold, a negative first nothing (no wrap-around
    // to indices 0, 1, 2), and one reaching a little past the end its complete quad.
    {
        osg::ref_ptr<osg::Geometry> huge =
            geometryWith(new osg::DrawArrays(GL_TRIANGLES, 0, 0x7fffffff), 6);
        huge->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, -3, 60));
        osg::ref_ptr<osg::DrawArrayLengths> lengths = new osg::DrawArrayLengths(GL_QUADS, 2);
        lengths->push_back(0x7ffffff0);
        huge->addPrimitiveSet(lengths.get());
        const osgrt::CollectedScene scene = collect(huge.get());
        CHECK_EQ(scene.triangleCount(), 4u);
        CHECK_EQ(scene.stats.vertexRunsClipped, 3u);
    }

    // Adjacency and patches have no triangles for the fixed pipeline: counted as unsupported.
    {
        osg::ref_ptr<osg::Geometry> patches =
            geometryWith(new osg::DrawArrays(GL_PATCHES, 0, 6), 6);
        patches->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES_ADJACENCY, 0, 6));
        const osgrt::CollectedScene scene = collect(patches.get());
        CHECK_EQ(scene.triangleCount(), 0u);
        CHECK_EQ(scene.stats.primitiveSetsUnsupported, 2u);
        CHECK_EQ(scene.stats.drawablesWithoutTriangles, 1u);
    }

    return osgrt_test::finishChecks("primitive_modes_and_index_types_triangulate");
}
