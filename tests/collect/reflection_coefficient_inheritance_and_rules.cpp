// ReflectionCoefficient user data is inherited down the subtree until a descendant sets its
// own (0 opts out); Float and Double value objects both count; invalid values are rejected and
// the node inherits; reflect= rules mark by node and by drawable name and win over user data.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/UserDataContainer>
#include <osg/ValueObject>

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{

osg::ref_ptr<osg::Geometry> triangle(const std::string& name)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setName(name);
    geometry->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return geometry;
}

osg::ref_ptr<osg::Geode> geodeWith(const std::string& geodeName, const std::string& drawableName)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(geodeName);
    geode->addDrawable(triangle(drawableName).get());
    return geode;
}

std::map<std::string, float> coefficients(osg::Node& root, const osgrt::CollectOptions& options,
                                          osgrt::CollectStats* stats = nullptr,
                                          std::vector<std::string>* warnings = nullptr)
{
    const osgrt::CollectedScene scene = osgrt::collectScene(root, options);
    std::map<std::string, float> byName;
    for (const osgrt::CollectedDrawable& d : scene.drawables)
        byName[d.name] = d.reflectionCoefficient;
    if (stats) *stats = scene.stats;
    if (warnings) *warnings = scene.warnings;
    return byName;
}

} // namespace

int main()
{
    // root
    //  +- mirrorGroup (Float 0.8)
    //  |    +- a: inherits 0.8
    //  |    +- b (Double 0.5 on the Geode): 0.5
    //  |    +- optOut (0 on the Geode): 0
    //  |    |    +- own drawable value 0.3 on the drawable: 0.3  (set below)
    //  |    +- badHigh (1.5): rejected, inherits 0.8
    //  |    +- badNaN (NaN): rejected, inherits 0.8
    //  |    +- badString ("0.9" as a string): rejected, inherits 0.8
    //  +- plain: 0
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Group> mirrorGroup = new osg::Group;
    mirrorGroup->setName("mirrorGroup");
    mirrorGroup->setUserValue("ReflectionCoefficient", 0.8f);
    root->addChild(mirrorGroup.get());

    mirrorGroup->addChild(geodeWith("a", "a").get());
    osg::ref_ptr<osg::Geode> b = geodeWith("b", "b");
    b->setUserValue("ReflectionCoefficient", 0.5);
    mirrorGroup->addChild(b.get());

    osg::ref_ptr<osg::Geode> optOut = geodeWith("optOut", "optOut");
    optOut->setUserValue("ReflectionCoefficient", 0.0f);
    osg::ref_ptr<osg::Geometry> ownValue = triangle("ownValue");
    ownValue->setUserValue("ReflectionCoefficient", 0.3f);
    optOut->addDrawable(ownValue.get());
    mirrorGroup->addChild(optOut.get());

    osg::ref_ptr<osg::Geode> badHigh = geodeWith("badHigh", "badHigh");
    badHigh->setUserValue("ReflectionCoefficient", 1.5f);
    mirrorGroup->addChild(badHigh.get());
    osg::ref_ptr<osg::Geode> badNaN = geodeWith("badNaN", "badNaN");
    badNaN->setUserValue("ReflectionCoefficient", std::numeric_limits<double>::quiet_NaN());
    mirrorGroup->addChild(badNaN.get());
    osg::ref_ptr<osg::Geode> badString = geodeWith("badString", "badString");
    badString->setUserValue("ReflectionCoefficient", std::string("0.9"));
    mirrorGroup->addChild(badString.get());

    root->addChild(geodeWith("plain", "plain").get());

    // The .osgt form of the design (a DefaultUserDataContainer holding a FloatValueObject
    // added by hand) reads the same as setUserValue.
    osg::ref_ptr<osg::Geode> fromFile = geodeWith("fromFile", "fromFile");
    osg::ref_ptr<osg::FloatValueObject> value = new osg::FloatValueObject;
    value->setName("ReflectionCoefficient");
    value->setValue(0.95f);
    fromFile->getOrCreateUserDataContainer()->addUserObject(value.get());
    root->addChild(fromFile.get());

    {
        osgrt::CollectStats stats;
        std::vector<std::string> warnings;
        std::map<std::string, float> c = coefficients(*root, {}, &stats, &warnings);
        CHECK_EQ(c.size(), 9u);
        CHECK_EQ(c["a"], 0.8f);
        CHECK_EQ(c["b"], 0.5f);
        CHECK_EQ(c["optOut"], 0.0f);
        CHECK_EQ(c["ownValue"], 0.3f);
        CHECK_EQ(c["badHigh"], 0.8f);
        CHECK_EQ(c["badNaN"], 0.8f);
        CHECK_EQ(c["badString"], 0.8f);
        CHECK_EQ(c["plain"], 0.0f);
        CHECK_EQ(c["fromFile"], 0.95f);
        CHECK_EQ(stats.invalidReflectionValues, 3u);
        // One warning per rejected value, naming the node, for the loader to print.
        CHECK_EQ(warnings.size(), std::size_t(3));
        for (const char* name : {"\"badHigh\"", "\"badNaN\"", "\"badString\""})
            CHECK(std::any_of(warnings.begin(), warnings.end(),
                              [&](const std::string& warning)
                              {
                                  return warning.find(name) != std::string::npos &&
                                         warning.find("rejecting ReflectionCoefficient") !=
                                             std::string::npos;
                              }));
    }

    // Rules: by node name (the Geode "plain" marks its drawable), by drawable name, and a
    // rule wins over user data on the same node.
    {
        osgrt::CollectOptions options;
        options.reflectRules = {{"pla?n", 0.6f}, {"own*", 0.7f}, {"b", 0.1f}};
        std::map<std::string, float> c = coefficients(*root, options);
        CHECK_EQ(c["plain"], 0.6f);
        CHECK_EQ(c["ownValue"], 0.7f);
        CHECK_EQ(c["b"], 0.1f);
        CHECK_EQ(c["a"], 0.8f); // untouched by the rules
    }

    // The last matching rule wins; a rule of 0 opts a matched subtree out.
    {
        osgrt::CollectOptions options;
        options.reflectRules = {{"mirror*", 0.2f}, {"mirrorG*", 0.4f}, {"a", 0.0f}};
        std::map<std::string, float> c = coefficients(*root, options);
        CHECK_EQ(c["a"], 0.0f);
        CHECK_EQ(c["badHigh"], 0.4f);
        CHECK_EQ(c["b"], 0.5f); // its own user data still beats the inherited rule value
    }

    // Reflective drawables are counted in the summary.
    {
        const osgrt::CollectedScene scene = osgrt::collectScene(*root);
        CHECK_EQ(scene.reflectiveDrawableCount(), 7u);
    }

    return osgrt_test::finishChecks("reflection_coefficient_inheritance_and_rules");
}
