#include "PrimitiveTriangles.h"

#include <osg/TriangleIndexFunctor>

#include <cstdint>

namespace osgrt
{

namespace
{

struct IndexSink
{
    std::vector<IndexedTriangle>* triangles = nullptr;
    unsigned int primitiveSet = 0;

    void operator()(unsigned int a, unsigned int b, unsigned int c)
    {
        triangles->push_back(IndexedTriangle{{a, b, c}, primitiveSet});
    }
};

/// TriangleIndexFunctor with its vertex runs (DrawArrays, DrawArrayLengths, MultiDrawArrays)
/// clipped to the vertex array; see the header for why.
class TriangleIndexCollector : public osg::TriangleIndexFunctor<IndexSink>
{
public:
    unsigned int numVertices = 0;
    CollectStats* stats = nullptr;

    void drawArrays(GLenum mode, GLint first, GLsizei count) override
    {
        if (count <= 0) return;
        // The functor reads `first` as unsigned, so a negative one would wrap to huge indices.
        const unsigned int start = static_cast<unsigned int>(first);
        if (first < 0 || start >= numVertices)
        {
            ++stats->vertexRunsClipped;
            return;
        }
        // A triangle whose indices are all valid starts at most three vertices before the
        // array's end (a quad spans four), so this reach keeps every one of them.
        const std::uint64_t reach = std::uint64_t(numVertices - start) + 3;
        if (std::uint64_t(count) > reach)
        {
            ++stats->vertexRunsClipped;
            count = static_cast<GLsizei>(reach);
        }
        osg::TriangleIndexFunctor<IndexSink>::drawArrays(mode, first, count);
    }
};

bool isPointOrLineMode(GLenum mode)
{
    switch (mode)
    {
    case osg::PrimitiveSet::POINTS:
    case osg::PrimitiveSet::LINES:
    case osg::PrimitiveSet::LINE_STRIP:
    case osg::PrimitiveSet::LINE_LOOP:
        return true;
    default:
        return false;
    }
}

bool isTriangleMode(GLenum mode)
{
    switch (mode)
    {
    case osg::PrimitiveSet::TRIANGLES:
    case osg::PrimitiveSet::TRIANGLE_STRIP:
    case osg::PrimitiveSet::TRIANGLE_FAN:
    case osg::PrimitiveSet::QUADS:
    case osg::PrimitiveSet::QUAD_STRIP:
    case osg::PrimitiveSet::POLYGON:
        return true;
    default:
        return false;
    }
}

// Feeds a DrawElements GL_TRIANGLES set whose count is not a multiple of 3 with only its
// complete triangles; see the header for the TriangleIndexFunctor defect this avoids.
void acceptCompleteTriangles(const osg::PrimitiveSet& primitiveSet,
                             TriangleIndexCollector& collector)
{
    const unsigned int count = primitiveSet.getNumIndices() - primitiveSet.getNumIndices() % 3;
    if (count == 0) return;
    switch (primitiveSet.getType())
    {
    case osg::PrimitiveSet::DrawElementsUBytePrimitiveType:
        collector.drawElements(GL_TRIANGLES, count,
                               &static_cast<const osg::DrawElementsUByte&>(primitiveSet).front());
        break;
    case osg::PrimitiveSet::DrawElementsUShortPrimitiveType:
        collector.drawElements(GL_TRIANGLES, count,
                               &static_cast<const osg::DrawElementsUShort&>(primitiveSet).front());
        break;
    case osg::PrimitiveSet::DrawElementsUIntPrimitiveType:
        collector.drawElements(GL_TRIANGLES, count,
                               &static_cast<const osg::DrawElementsUInt&>(primitiveSet).front());
        break;
    default:
        break;
    }
}

} // namespace

std::vector<IndexedTriangle> collectTriangleIndices(const osg::Geometry& geometry,
                                                    CollectStats& stats)
{
    std::vector<IndexedTriangle> triangles;
    TriangleIndexCollector collector;
    collector.triangles = &triangles;
    collector.stats = &stats;
    const osg::Array* vertices = geometry.getVertexArray();
    collector.numVertices = vertices ? vertices->getNumElements() : 0;

    for (unsigned int i = 0; i < geometry.getNumPrimitiveSets(); ++i)
    {
        const osg::PrimitiveSet* primitiveSet = geometry.getPrimitiveSet(i);
        if (!primitiveSet) continue;
        const GLenum mode = primitiveSet->getMode();
        if (isPointOrLineMode(mode)) continue;
        if (!isTriangleMode(mode))
        {
            ++stats.primitiveSetsUnsupported;
            continue;
        }

        collector.primitiveSet = i;
        if (mode == osg::PrimitiveSet::TRIANGLES && primitiveSet->getDrawElements() &&
            primitiveSet->getNumIndices() % 3 != 0)
        {
            ++stats.primitiveSetsTruncated;
            acceptCompleteTriangles(*primitiveSet, collector);
        }
        else
        {
            primitiveSet->accept(collector);
        }
    }
    return triangles;
}

} // namespace osgrt
