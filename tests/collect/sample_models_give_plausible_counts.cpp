// The classic OSG sample models load and collect: the collector's triangle count (accepted
// plus every drop) equals an independent count made from the primitive sets' sizes with the
// GL rules, most triangles are accepted, and nothing non-finite or non-unit comes out.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osgDB/ReadFile>

#include <cstdlib>
#include <fstream>

namespace
{

// Triangles per primitive set from its mode and count alone, without TriangleIndexFunctor.
unsigned int trianglesFor(GLenum mode, unsigned int count)
{
    switch (mode)
    {
    case GL_TRIANGLES:
        return count / 3;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN:
    case osg::PrimitiveSet::POLYGON:
        return count >= 3 ? count - 2 : 0;
    case osg::PrimitiveSet::QUADS:
        return count / 4 * 2;
    case osg::PrimitiveSet::QUAD_STRIP:
        return count >= 4 ? (count - 2) / 2 * 2 : 0;
    default:
        return 0;
    }
}

class IndependentTriangleCount : public osg::NodeVisitor
{
public:
    IndependentTriangleCount() : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN) {}
    unsigned long triangles = 0;

    void apply(osg::Geometry& geometry) override
    {
        for (unsigned int i = 0; i < geometry.getNumPrimitiveSets(); ++i)
        {
            const osg::PrimitiveSet* set = geometry.getPrimitiveSet(i);
            if (const auto* lengths = dynamic_cast<const osg::DrawArrayLengths*>(set))
            {
                for (GLint length : *lengths)
                    triangles += trianglesFor(set->getMode(), length);
            }
            else
                triangles += trianglesFor(set->getMode(), set->getNumIndices());
        }
    }
};

bool isUnit(const osg::Vec3d& n)
{
    return std::fabs(n.length() - 1.0) < 1e-9;
}

void checkModel(const std::string& path)
{
    osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(path);
    osgrt_test::report(model.valid(), __FILE__, __LINE__, "loads " + path);
    if (!model) return;

    IndependentTriangleCount independent;
    model->accept(independent);

    const osgrt::CollectedScene scene = osgrt::collectScene(*model);
    const osgrt::CollectStats& s = scene.stats;
    std::cout << path << ": independent count " << independent.triangles << "; " << scene.summary()
              << std::endl;

    const unsigned long seen = s.trianglesAccepted + s.trianglesDroppedDegenerate +
                               s.trianglesDroppedNonFinite + s.trianglesDroppedBadIndex;
    CHECK_EQ(seen, independent.triangles);
    CHECK(independent.triangles > 1000);
    // Sample models are clean meshes: dropping more than 1 % would mean a collector bug.
    CHECK(s.trianglesAccepted * 100 >= independent.triangles * 99);
    CHECK_EQ(s.trianglesDroppedNonFinite, 0u);
    CHECK_EQ(s.trianglesDroppedBadIndex, 0u);
    CHECK_EQ(scene.triangleCount(), std::size_t(s.trianglesAccepted));

    bool finite = true, unitNormals = true, sizesMatch = true;
    for (const osgrt::CollectedDrawable& d : scene.drawables)
    {
        sizesMatch = sizesMatch && d.normals.size() == d.positions.size() &&
                     (d.texCoords.empty() || d.texCoords.size() == d.positions.size()) &&
                     (d.colors.empty() || d.colors.size() == d.positions.size()) &&
                     d.positions.size() % 3 == 0;
        for (const osg::Vec3d& p : d.positions)
            finite = finite && p.valid();
        for (const osg::Vec3d& n : d.normals)
            unitNormals = unitNormals && isUnit(n);
        finite = finite && d.worldBound.valid();
    }
    CHECK(finite);
    CHECK(unitNormals);
    CHECK(sizesMatch);
}

} // namespace

int main()
{
    const char* shared = std::getenv("OSGRT_SHARED_DATA");
    if (!shared || !*shared)
    {
        std::cout << "skipped: OSGRT_SHARED_DATA is not set" << std::endl;
        return 77;
    }
    const std::string folder(shared);
    for (const char* name : {"cow.osgt", "dumptruck.osgt"})
    {
        if (!std::ifstream(folder + "/" + name))
        {
            std::cout << "skipped: " << folder << "/" << name << " does not exist" << std::endl;
            return 77;
        }
    }
    checkModel(folder + "/cow.osgt");
    checkModel(folder + "/dumptruck.osgt");
    return osgrt_test::finishChecks("sample_models_give_plausible_counts");
}
