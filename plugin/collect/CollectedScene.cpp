#include "CollectedScene.h"

#include <sstream>

namespace osgrt
{

std::size_t CollectedScene::triangleCount() const
{
    std::size_t count = 0;
    for (const CollectedDrawable& drawable : drawables)
        count += drawable.triangleCount();
    return count;
}

std::size_t CollectedScene::reflectiveDrawableCount() const
{
    std::size_t count = 0;
    for (const CollectedDrawable& drawable : drawables)
        if (drawable.reflectionCoefficient > 0.0f) ++count;
    return count;
}

std::string CollectedScene::summary() const
{
    std::ostringstream out;
    out << "collected " << drawables.size() << " drawables (" << reflectiveDrawableCount()
        << " reflective), " << stats.trianglesAccepted << " triangles, " << lights.size()
        << " lights";

    // Only non-zero counters are listed so the line stays readable for ordinary scenes.
    const std::pair<const char*, unsigned int> details[] = {
        {"drawables visited", stats.drawablesVisited},
        {"without triangles", stats.drawablesWithoutTriangles},
        {"with generated normals", stats.drawablesWithGeneratedNormals},
        {"degenerate triangles dropped", stats.trianglesDroppedDegenerate},
        {"non-finite triangles dropped", stats.trianglesDroppedNonFinite},
        {"out-of-range triangles dropped", stats.trianglesDroppedBadIndex},
        {"normals repaired", stats.normalsRepaired},
        {"textured without texcoords", stats.texturedWithoutTexCoords},
        {"unsupported primitive sets", stats.primitiveSetsUnsupported},
        {"truncated primitive sets", stats.primitiveSetsTruncated},
        {"vertex runs clipped to the vertex array", stats.vertexRunsClipped},
        {"skipped: not osg::Geometry", stats.skippedNotGeometry},
        {"skipped: no vertices", stats.skippedNoVertices},
        {"skipped: unreadable vertices", stats.skippedUnreadableVertices},
        {"skipped: deprecated data", stats.skippedDeprecatedData},
        {"skipped: billboard drawables", stats.skippedBillboardDrawables},
        {"nested cameras skipped", stats.camerasSkipped},
        {"invalid ReflectionCoefficient values", stats.invalidReflectionValues},
        {"lights replaced", stats.lightsReplaced},
        {"cycles cut", stats.cyclesCut},
    };
    for (const auto& detail : details)
        if (detail.second != 0) out << "; " << detail.first << ": " << detail.second;
    return out.str();
}

} // namespace osgrt
