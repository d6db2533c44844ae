#ifndef OSGRT_COLLECT_PRIMITIVETRIANGLES_H
#define OSGRT_COLLECT_PRIMITIVETRIANGLES_H

#include "CollectedScene.h"

#include <osg/Geometry>

#include <vector>

namespace osgrt
{

/// Three vertex indices of one triangle and the primitive set it came from (needed for
/// BIND_PER_PRIMITIVE_SET attributes). The order is the one osg::TriangleIndexFunctor emits: it
/// already flips every other strip triangle so all come out with the strip's winding.
struct IndexedTriangle
{
    unsigned int index[3];
    unsigned int primitiveSet;
};

/// Turns every primitive set of `geometry` into index triangles with osg::TriangleIndexFunctor:
/// TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP and POLYGON (as a fan) from
/// DrawArrays, DrawArrayLengths, MultiDrawArrays and DrawElementsUByte/UShort/UInt. Points and
/// lines give nothing; adjacency and patch modes give nothing and are counted in
/// stats.primitiveSetsUnsupported. Indices are not range-checked here.
///
/// One OSG 3.6.5 defect is worked around: TriangleIndexFunctor::drawElements(GL_TRIANGLES)
/// steps three indices at a time while iptr < end, so an index count that is not a multiple of
/// 3 reads up to two indices past the array. Such sets are fed with the count rounded down (the
/// incomplete tail is what GL ignores too) and counted in stats.primitiveSetsTruncated.
/// Vertex runs (DrawArrays, DrawArrayLengths, MultiDrawArrays) are clipped to the vertex array:
/// they name their vertices by first and count alone, so a file can claim billions over a short
/// array, and the functor would enumerate (and this function store) every triangle, with
/// GLsizei loop counters that overflow near 2^31. A run with a negative first or one past the
/// array gives nothing; a longer one is cut three vertices past the end, which keeps every
/// triangle with valid indices (the few past the end are dropped later as out-of-range).
/// Both count in stats.vertexRunsClipped; the triangles not enumerated are not counted as
/// out-of-range.
/// Instanced sets (getNumInstances() > 1) contribute one instance: the per-instance placement
/// lives in shaders the collector cannot evaluate.
std::vector<IndexedTriangle> collectTriangleIndices(const osg::Geometry& geometry,
                                                    CollectStats& stats);

} // namespace osgrt

#endif
