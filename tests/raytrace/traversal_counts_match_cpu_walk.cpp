// debug=traversal-counts against a walk of the same packed scene on the CPU: the scene is
// collected and packed here as the plugin does, the GPU's own first reflection rays are read
// back (debug=reflection-origin and reflection-direction, depth 1 so each mirror pixel casts one
// ray), and this file's walk, written from the layout description in shaders/scene_layout.glsl
// (BVH nodes, instances, the spheres scan), counts per ray what the counters claim to count:
// loop steps, BVH nodes fetched and ray/triangle tests. Its closest hits are found in double
// (Moller-Trumbore), so where a ray passes within rounding of an edge the two may prune
// differently; hence per-pixel equality on most pixels and close means, not all pixels.
//
// The walk follows the options it is given: accel=, and disable=stack-links (a pop then fetches
// the node again).
//
// usage: traversal_counts_match_cpu_walk SCENE.osgt "RAYTRACE OPTIONS" [ex,ey,ez,cx,cy,cz,ux,uy,uz]

#include "Accuracy.h"
#include "TimedRender.h"

#include "cli/CommandLineValues.h"
#include "collect/SceneCollector.h"
#include "headless/GLErrorCounter.h"
#include "options/RaytraceOptions.h"
#include "pack/SceneLayout.h"
#include "pack/ScenePacker.h"

#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{

using osgrt::reference::FloatImage;

constexpr int width = 160;
constexpr int height = 120;
/// The plugin packs before a context exists, with this limit (ReaderWriterRaytrace.cpp).
constexpr GLint packingTexelLimit = 1 << 27;

/// Pixels whose three counts must equal the walk's exactly.
constexpr double minExactFraction = 0.98;
/// Each count's mean over the pixels, relative to the walk's.
constexpr double maxMeanRelativeDifference = 0.01;

int failures = 0;

void check(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok:   " : "FAIL: ") << what << std::endl;
    if (!condition) ++failures;
}

struct Counts
{
    long steps = 0;
    long nodeFetches = 0;
    long triangleTests = 0;
};

/// The packed buffers read as the shader reads them: slot i is four floats.
class PackedReader
{
public:
    explicit PackedReader(const osgrt::PackedScene& packed) : _packed(packed) {}

    osg::Vec4f slot(osgrt::PackedBufferId id, int index) const
    {
        const float* data = reinterpret_cast<const float*>(_packed.buffer(id).image->data());
        return osg::Vec4f(data[4 * index], data[4 * index + 1], data[4 * index + 2],
                          data[4 * index + 3]);
    }
    static int bits(float value)
    {
        int i;
        std::memcpy(&i, &value, sizeof i);
        return i;
    }

    struct Node
    {
        osg::Vec3f boxMin, boxMax;
        int first = 0;
        int count = 0;
    };
    Node node(bool topLevel, int index) const
    {
        const osgrt::PackedBufferId id =
            topLevel ? osgrt::PackedBufferId::instances : osgrt::PackedBufferId::bvhNodes;
        const int base =
            (topLevel ? _packed.topLevelNodesStart : 0) + index * osgrt::layout::bvhNodeSlots;
        const osg::Vec4f low = slot(id, base);
        const osg::Vec4f high = slot(id, base + 1);
        return Node{osg::Vec3f(low.x(), low.y(), low.z()), osg::Vec3f(high.x(), high.y(), high.z()),
                    bits(low.w()), bits(high.w())};
    }

    /// Rows of the instance's world -> stored matrix, its sphere and root node.
    struct Instance
    {
        osg::Vec4f toStored[3];
        osg::Vec4f sphere;
        int rootNode = -1;
    };
    Instance instance(int drawable) const
    {
        const int base = drawable * osgrt::layout::instanceSlots;
        Instance result;
        for (int row = 0; row < 3; ++row)
            result.toStored[row] = slot(osgrt::PackedBufferId::instances,
                                        base + osgrt::layout::instance::toStored + row);
        result.sphere =
            slot(osgrt::PackedBufferId::instances, base + osgrt::layout::instance::sphere);
        result.rootNode =
            bits(slot(osgrt::PackedBufferId::instances, base + osgrt::layout::instance::links).x());
        return result;
    }

    /// The three stored-frame vertices of packed triangle `index` (shared-vertex or vertex
    /// layout).
    void triangle(int index, osg::Vec3d vertices[3]) const
    {
        const bool shared = _packed.triangleLayout == osgrt::TriangleLayout::SharedVertices;
        const osg::Vec4f corners = slot(osgrt::PackedBufferId::trianglePositions,
                                        index * osgrt::layout::sharedVertexSlotsPerTriangle);
        for (int v = 0; v < 3; ++v)
        {
            const osg::Vec4f p =
                slot(osgrt::PackedBufferId::trianglePositions,
                     shared ? bits(corners[v]) : index * osgrt::layout::slotsPerTriangle + v);
            vertices[v] = osg::Vec3d(p.x(), p.y(), p.z());
        }
    }

    /// The drawable record's first triangle and triangle count.
    std::pair<int, int> drawableTriangles(int drawable) const
    {
        const osg::Vec4f ranges =
            slot(osgrt::PackedBufferId::sceneRecords, _packed.drawableRecordsStart +
                                                          drawable * osgrt::layout::drawableSlots +
                                                          osgrt::layout::drawable::ranges);
        return {bits(ranges.x()), bits(ranges.y())};
    }

    const osgrt::PackedScene& packed() const { return _packed; }

private:
    const osgrt::PackedScene& _packed;
};

osg::Vec3f toStoredPoint(const PackedReader::Instance& instance, const osg::Vec3f& p)
{
    osg::Vec3f result;
    for (int row = 0; row < 3; ++row)
        result[row] = instance.toStored[row].x() * p.x() + instance.toStored[row].y() * p.y() +
                      instance.toStored[row].z() * p.z() + instance.toStored[row].w();
    return result;
}

osg::Vec3f toStoredVector(const PackedReader::Instance& instance, const osg::Vec3f& v)
{
    osg::Vec3f result;
    for (int row = 0; row < 3; ++row)
        result[row] = instance.toStored[row].x() * v.x() + instance.toStored[row].y() * v.y() +
                      instance.toStored[row].z() * v.z();
    return result;
}

osg::Vec3f safeInverse(const osg::Vec3f& direction)
{
    osg::Vec3f inverse;
    for (int axis = 0; axis < 3; ++axis)
        inverse[axis] = 1.0f / (std::abs(direction[axis]) < 1.0e-30f ? 1.0e-30f : direction[axis]);
    return inverse;
}

/// The shader's slab test (osgrt_slabEntry), in float.
float slabEntry(const PackedReader::Node& node, const osg::Vec3f& origin, const osg::Vec3f& inverse,
                float tMax)
{
    float enter = 0.0f;
    float leave = tMax;
    for (int axis = 0; axis < 3; ++axis)
    {
        const float t0 = (node.boxMin[axis] - origin[axis]) * inverse[axis];
        const float t1 = (node.boxMax[axis] - origin[axis]) * inverse[axis];
        enter = std::max(enter, std::min(t0, t1));
        leave = std::min(leave, std::max(t0, t1));
    }
    return (enter <= leave && enter < tMax) ? enter : -1.0f;
}

/// Moller-Trumbore in double, either face, 0 < t < tMax.
bool hitTriangle(const osg::Vec3d& origin, const osg::Vec3d& direction, const osg::Vec3d v[3],
                 double tMax, double& t)
{
    const osg::Vec3d edge1 = v[1] - v[0];
    const osg::Vec3d edge2 = v[2] - v[0];
    const osg::Vec3d p = direction ^ edge2;
    const double det = edge1 * p;
    if (det == 0.0) return false;
    const osg::Vec3d s = origin - v[0];
    const double u = (s * p) / det;
    if (u < 0.0 || u > 1.0) return false;
    const osg::Vec3d q = s ^ edge1;
    const double w = (direction * q) / det;
    if (w < 0.0 || u + w > 1.0) return false;
    t = (edge2 * q) / det;
    return t > 0.0 && t < tMax;
}

void testLeaf(const PackedReader& reader, const osg::Vec3f& origin, const osg::Vec3f& direction,
              int first, int count, float& tBest, Counts& counts)
{
    counts.triangleTests += count;
    for (int i = first; i < first + count; ++i)
    {
        osg::Vec3d vertices[3];
        reader.triangle(i, vertices);
        double t = 0.0;
        if (hitTriangle(osg::Vec3d(origin), osg::Vec3d(direction), vertices, tBest, t))
            tBest = float(t);
    }
}

/// shaders/bvh_traverse.glsl's traverseBvh, step for step, counting as its counters do.
Counts walkBvh(const PackedReader& reader, bool stackLinks, const osg::Vec3f& worldOrigin,
               const osg::Vec3f& worldDirection)
{
    Counts counts;
    if (reader.packed().topLevelNodeCount == 0) return counts;
    struct Entry
    {
        int node;
        float entry;
    };
    std::vector<Entry> stack;
    float tBest = 3.0e38f;
    osg::Vec3f origin = worldOrigin, direction = worldDirection;
    const osg::Vec3f worldInverse = safeInverse(worldDirection);
    osg::Vec3f inverse = worldInverse;
    int instance = -1;
    std::size_t instanceBase = 0;

    PackedReader::Node node = reader.node(true, 0);
    ++counts.nodeFetches;
    bool visiting = slabEntry(node, origin, inverse, tBest) >= 0.0f;
    while (visiting)
    {
        ++counts.steps;
        bool descended = false;
        if (node.count == 0)
        {
            const bool top = instance < 0;
            const PackedReader::Node left = reader.node(top, node.first);
            const PackedReader::Node right = reader.node(top, node.first + 1);
            counts.nodeFetches += 2;
            const float tLeft = slabEntry(left, origin, inverse, tBest);
            const float tRight = slabEntry(right, origin, inverse, tBest);
            if (tLeft >= 0.0f && tRight >= 0.0f)
            {
                const bool leftFirst = tLeft <= tRight;
                if (stack.size() < std::size_t(osgrt::layout::bvhStackSize))
                    stack.push_back(
                        Entry{leftFirst ? node.first + 1 : node.first, leftFirst ? tRight : tLeft});
                node = leftFirst ? left : right;
                descended = true;
            }
            else if (tLeft >= 0.0f || tRight >= 0.0f)
            {
                node = tLeft >= 0.0f ? left : right;
                descended = true;
            }
        }
        else if (instance < 0)
        {
            const PackedReader::Instance entered = reader.instance(node.first);
            instance = node.first;
            instanceBase = stack.size();
            origin = toStoredPoint(entered, worldOrigin);
            direction = toStoredVector(entered, worldDirection);
            inverse = safeInverse(direction);
            node = reader.node(false, entered.rootNode);
            ++counts.nodeFetches;
            descended = slabEntry(node, origin, inverse, tBest) >= 0.0f;
        }
        else
            testLeaf(reader, origin, direction, node.first, node.count, tBest, counts);
        if (descended) continue;

        visiting = false;
        while (!stack.empty() && !visiting)
        {
            const Entry popped = stack.back();
            stack.pop_back();
            if (instance >= 0 && stack.size() < instanceBase)
            {
                instance = -1;
                origin = worldOrigin;
                direction = worldDirection;
                inverse = worldInverse;
            }
            if (popped.entry >= tBest) continue;
            // With stack links the entry itself holds the node's first and count.
            node = reader.node(instance < 0, popped.node);
            if (!stackLinks) ++counts.nodeFetches;
            visiting = true;
        }
    }
    return counts;
}

/// intersection.glsl's rayMayHitSphere, in float.
bool mayHitSphere(const osg::Vec3f& origin, const osg::Vec3f& direction, const osg::Vec4f& sphere,
                  float tMax)
{
    const osg::Vec3f toCentre = osg::Vec3f(sphere.x(), sphere.y(), sphere.z()) - origin;
    const float along = toCentre * direction;
    const float centreDistance2 = toCentre * toCentre;
    const float radius2 = sphere.w() * sphere.w();
    if (along < 0.0f && centreDistance2 > radius2) return false;
    const float rayDistance2 = centreDistance2 - along * along;
    if (rayDistance2 > radius2) return false;
    return along - std::sqrt(radius2 - rayDistance2) < tMax;
}

/// scene_trace.glsl's closestHitSpheres: one step per drawable, its triangles when its sphere
/// can still hold a nearer hit.
Counts walkSpheres(const PackedReader& reader, const osg::Vec3f& origin,
                   const osg::Vec3f& direction)
{
    Counts counts;
    float tBest = 3.0e38f;
    for (int d = 0; d < reader.packed().drawableCount; ++d)
    {
        ++counts.steps;
        const PackedReader::Instance instance = reader.instance(d);
        if (!mayHitSphere(origin, direction, instance.sphere, tBest)) continue;
        const std::pair<int, int> triangles = reader.drawableTriangles(d);
        testLeaf(reader, toStoredPoint(instance, origin), toStoredVector(instance, direction),
                 triangles.first, triangles.second, tBest, counts);
    }
    return counts;
}

bool render(const std::string& scene, const std::string& options, bool home,
            const osg::Vec3d eye[3], FloatImage& image)
{
    osgrt::bench::RenderRequest request;
    request.sceneFile = scene + ".raytrace";
    request.readerOptions = options;
    request.width = width;
    request.height = height;
    request.frames = 1;
    request.homeCamera = home;
    request.eye = eye[0];
    request.center = eye[1];
    request.up = eye[2];
    const osgrt::bench::RenderResult result = osgrt::bench::renderTimed(request);
    if (!result.ok)
    {
        std::cerr << "cannot render " << request.sceneFile << " " << options << ": " << result.error
                  << std::endl;
        return false;
    }
    image = osgrt::bench::toFloatImage(*result.image);
    return true;
}

double relativeDifference(double a, double b)
{
    return b != 0.0 ? std::abs(a - b) / std::abs(b) : std::abs(a);
}

} // namespace

int main(int argc, char** argv)
{
    osgrt::RaytraceOptions settings;
    std::string error;
    if (argc < 3 || !osgrt::applyRaytraceOptions(argv[2], settings, error))
    {
        std::cerr << "usage: traversal_counts_match_cpu_walk SCENE.osgt \"RAYTRACE OPTIONS\" "
                     "[ex,ey,ez,cx,cy,cz,ux,uy,uz]"
                  << (error.empty() ? "" : "\n" + error) << std::endl;
        return 2;
    }
    const std::string scene = argv[1];
    const bool bvh = settings.accel == osgrt::AccelerationStructure::Bvh;
    const bool stackLinks = !osgrt::isDisabled(settings, osgrt::TracerSpeedUp::StackLinks);
    bool home = true;
    osg::Vec3d camera[3];
    if (argc > 3)
    {
        home = false;
        if (!osgrt::cli::parseCameraVectors(argv[3], camera[0], camera[1], camera[2], error))
        {
            std::cerr << error << std::endl;
            return 2;
        }
    }

    osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(scene);
    if (!model)
    {
        std::cerr << "cannot read " << scene << std::endl;
        return 1;
    }
    const osgrt::CollectedScene collected = osgrt::collectScene(*model, osgrt::CollectOptions());
    osgrt::PackedScene packed;
    // Packed as the pseudo-loader packs for these options (its triangle layout).
    if (!osgrt::packScene(collected, packingTexelLimit, packed, error,
                          osgrt::triangleLayoutFor(
                              osgrt::readsPrecomputedRows(settings.method),
                              osgrt::isDisabled(settings, osgrt::TracerSpeedUp::SharedVertices))))
    {
        std::cerr << scene << ": " << error << std::endl;
        return 1;
    }
    const PackedReader reader(packed);

    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    const std::string options =
        "mode=shader-reflective depth=1 " + std::string(argv[2]) + " debug=";
    FloatImage origins, directions, counted;
    if (!render(scene, options + "reflection-origin", home, camera, origins) ||
        !render(scene, options + "reflection-direction", home, camera, directions) ||
        !render(scene, options + "traversal-counts", home, camera, counted))
        return 1;
    check(glErrors->getCount() == 0,
          "no OpenGL error (" + std::to_string(glErrors->getCount()) + ")");

    long pixels = 0, exact = 0, oneRay = 0;
    double gpuSum[3] = {0, 0, 0}, cpuSum[3] = {0, 0, 0};
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x)
        {
            if (counted.at(x, row, 3) >= 0.0f) continue;
            ++pixels;
            if (counted.at(x, row, 3) == -1.0f) ++oneRay;
            // The origin output is world coordinates (the rebasing undone in float); the walk
            // runs in the rebased frame, as the shader does.
            const osg::Vec3d world(origins.at(x, row, 0), origins.at(x, row, 1),
                                   origins.at(x, row, 2));
            const osg::Vec3f origin(world - packed.origin);
            const osg::Vec3f direction(directions.at(x, row, 0), directions.at(x, row, 1),
                                       directions.at(x, row, 2));
            const Counts cpu = bvh ? walkBvh(reader, stackLinks, origin, direction)
                                   : walkSpheres(reader, origin, direction);
            const double gpu[3] = {counted.at(x, row, 0), counted.at(x, row, 1),
                                   counted.at(x, row, 2)};
            const double model[3] = {double(cpu.steps), double(cpu.nodeFetches),
                                     double(cpu.triangleTests)};
            bool same = true;
            for (int c = 0; c < 3; ++c)
            {
                gpuSum[c] += gpu[c];
                cpuSum[c] += model[c];
                same = same && gpu[c] == model[c];
            }
            if (same) ++exact;
        }

    std::cout << scene << " " << argv[2] << ": " << pixels << " mirror pixels" << std::endl;
    check(pixels > 500, "the view shows enough mirror pixels (" + std::to_string(pixels) + ")");
    check(oneRay == pixels, "depth=1: every mirror pixel casts one ray");
    if (pixels == 0) return 1;
    const char* names[3] = {"traversal steps", "BVH node fetches", "triangle tests"};
    for (int c = 0; c < 3; ++c)
    {
        const double gpuMean = gpuSum[c] / double(pixels);
        const double cpuMean = cpuSum[c] / double(pixels);
        std::cout << names[c] << " per ray: GPU " << gpuMean << ", CPU walk " << cpuMean
                  << std::endl;
        check(relativeDifference(gpuMean, cpuMean) <= maxMeanRelativeDifference,
              std::string(names[c]) + ": means within 1%");
    }
    check(!bvh || cpuSum[1] > 0.0, "the walk fetched BVH nodes");
    check(cpuSum[2] > 0.0, "the walk tested triangles");
    const double exactFraction = double(exact) / double(pixels);
    check(exactFraction >= minExactFraction, "all three counts equal the walk's on " +
                                                 std::to_string(100.0 * exactFraction) +
                                                 "% of the pixels (at least 98%)");
    std::cout << (failures == 0 ? "PASS" : "FAIL") << std::endl;
    return failures == 0 ? 0 : 1;
}
