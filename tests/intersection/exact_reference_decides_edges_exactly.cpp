// The exact reference on hand-made cases whose answers are known: a ray exactly through an edge
// or a vertex hits (on the boundary), one float step outside misses, t = tMax misses, and
// zero-area, parallel and in-plane cases are told apart. And the generators do aim exactly:
// most rays of the shared-edge family meet their triangles exactly on an edge or a vertex.

#include "CaseFamilies.h"
#include "CollectTestSupport.h"
#include "ExactReference.h"

#include <cmath>

using namespace osgrt::stability;

namespace
{

RayTriangleCase downwards(float x, float y, float tMax = 3.0e38f)
{
    RayTriangleCase c;
    c.origin.set(x, y, 1.0f);
    c.direction.set(0.0f, 0.0f, -1.0f);
    c.a.set(0.0f, 0.0f, 0.0f);
    c.b.set(1.0f, 0.0f, 0.0f);
    c.c.set(0.0f, 1.0f, 0.0f);
    c.tMax = tMax;
    return c;
}

} // namespace

int main()
{
    const ExactResult inside = intersectExactly(downwards(0.25f, 0.25f));
    CHECK(inside.kind == ExactKind::Regular && inside.hit && !inside.onBoundary);
    CHECK(inside.t == 1.0 && inside.margin == 0.25 && inside.cosine == 1.0);

    const ExactResult edge = intersectExactly(downwards(0.5f, 0.0f));
    CHECK(edge.hit && edge.onBoundary && edge.margin == 0.0);
    const ExactResult hypotenuse = intersectExactly(downwards(0.375f, 0.625f));
    CHECK(hypotenuse.hit && hypotenuse.onBoundary);
    const ExactResult vertex = intersectExactly(downwards(1.0f, 0.0f));
    CHECK(vertex.hit && vertex.onBoundary);

    // One float step outside each: no rounding may decide these.
    const float below = std::nextafter(0.0f, -1.0f);
    CHECK(!intersectExactly(downwards(0.5f, below)).hit);
    CHECK(!intersectExactly(downwards(std::nextafter(0.375f, 1.0f), 0.625f)).hit);
    CHECK(!intersectExactly(downwards(std::nextafter(1.0f, 2.0f), 0.0f)).hit);

    // The hit must lie in (0, tMax).
    CHECK(!intersectExactly(downwards(0.25f, 0.25f, 1.0f)).hit);
    CHECK(intersectExactly(downwards(0.25f, 0.25f, std::nextafter(1.0f, 2.0f))).hit);
    RayTriangleCase away = downwards(0.25f, 0.25f);
    away.direction.set(0.0f, 0.0f, 1.0f);
    CHECK(!intersectExactly(away).hit);

    RayTriangleCase degenerate = downwards(0.25f, 0.25f);
    degenerate.c.set(2.0f, 0.0f, 0.0f);
    CHECK(intersectExactly(degenerate).kind == ExactKind::Degenerate);
    RayTriangleCase parallel = downwards(0.25f, 0.25f);
    parallel.direction.set(1.0f, 0.0f, 0.0f);
    CHECK(intersectExactly(parallel).kind == ExactKind::Parallel);
    parallel.origin.set(-1.0f, 0.25f, 0.0f);
    CHECK(intersectExactly(parallel).kind == ExactKind::InPlane);

    // Two triangles meeting the ray at one point share its t exactly; a parallel one does not.
    RayTriangleCase other = downwards(0.5f, 0.0f);
    other.c.set(0.5f, -1.0f, 0.0f);
    CHECK(sameExactT(downwards(0.5f, 0.0f), other));
    for (osg::Vec3f* v : {&other.a, &other.b, &other.c})
        v->z() = -std::ldexp(1.0f, -20); // the same triangle 2^-20 lower
    CHECK(!sameExactT(downwards(0.5f, 0.0f), other));

    CaseFamily family;
    CHECK(generateFamily("shared_edges_vertices", family));
    int boundaryHits = 0, hits = 0;
    for (const RayTriangleCase& c : family.sets.at(0).cases)
    {
        const ExactResult r = intersectExactly(c);
        hits += r.hit ? 1 : 0;
        boundaryHits += r.hit && r.onBoundary ? 1 : 0;
    }
    std::cout << "closed mesh: " << boundaryHits << " of " << hits
              << " exact hits on an edge or vertex" << std::endl;
    CHECK(hits > 0 && boundaryHits * 2 > hits);
    return osgrt_test::finishChecks("exact_reference_decides_edges_exactly");
}
