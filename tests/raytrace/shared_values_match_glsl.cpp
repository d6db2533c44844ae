// Every value C++ and GLSL share outside the packed layout (options/SharedGlslConstants.h: the
// codes of mode=, method=, accel= and debug=, and the bounce limit) is the same on both sides:
// - the GLSL side is what a compiled shader sees: a fragment shader including the embedded
//   shared_values.glsl writes constant i into pixel i of a float framebuffer, read back;
// - the C++ side is what the plugin's graph carries: for each value of OptionValues.def,
//   SCENE.raytrace is loaded with that option and its uniform's int must equal the value's
//   constant; depth=<maximumDepth> must give OSGRT_MAX_BOUNCES;
// - no shader declares one of those constants itself, and every OSGRT_MODE_, OSGRT_METHOD_,
//   OSGRT_ACCELERATION_ or OSGRT_DEBUG_ name a shader uses is a generated one.
// usage: raytrace_shared_values_match_glsl SCENE (needs OSG_LIBRARY_PATH to find the plugin)

#include "FullViewportViewer.h"
#include "graph/ShaderUniformNames.h"
#include "headless/FramebufferCapture.h"
#include "options/SharedGlslConstants.h"
#include "shadersource/EmbeddedShader.h"
#include "shadersource/ShaderIncludes.h"
#include "shadersource/ShaderSource.h"

#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/Program>
#include <osgDB/Options>
#include <osgDB/ReadFile>
#include <osgViewer/Viewer>

#include <iostream>
#include <map>
#include <regex>
#include <set>

namespace
{

int failures = 0;

void expect(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok: " : "FAIL: ") << what << "\n";
    if (!condition) ++failures;
}

/// A pixel's green channel when the test shader wrote it: neither the clear colour nor the
/// fixed pipeline's white (a shader that fails to build) gives it.
const float shaderRanMarker = 0.25f;

/// The value of every shared constant as a compiled shader sees it; empty when it cannot render.
std::map<std::string, int> constantsSeenByGlsl()
{
    const std::vector<osgrt::SharedGlslConstant>& constants = osgrt::sharedGlslConstants();
    std::string fragment = "#version 330 compatibility\n"
                           "#include \"shared_values.glsl\"\n"
                           "void main()\n{\n    int i = int(gl_FragCoord.x);\n    int v = -1000;\n";
    for (std::size_t i = 0; i < constants.size(); ++i)
        fragment += "    if (i == " + std::to_string(i) + ") v = " + constants[i].name + ";\n";
    fragment += "    gl_FragColor = vec4(float(v), " + std::to_string(shaderRanMarker) +
                ", 0.0, 1.0);\n}\n";
    std::string error;
    const std::string expanded = osgrt::expandShaderIncludes(fragment, "shared_values_probe.frag",
                                                             osgrt::loadShaderSource, error);
    expect(error.empty(), "the probe shader's #include resolves (" + error + ")");

    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
        osg::Vec3(-1.0f, -1.0f, 0.0f), osg::Vec3(2.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 2.0f, 0.0f));
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX,
                                       "#version 330 compatibility\n"
                                       "void main() { gl_Position = ftransform(); }\n"));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, expanded));
    quad->getOrCreateStateSet()->setAttributeAndModes(program.get());

    osgViewer::Viewer viewer;
    viewer.setSceneData(quad.get());
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::test::setUpFullViewportViewer(viewer, int(constants.size()), 1, error);
    std::map<std::string, int> seen;
    if (!context)
    {
        expect(false, "headless context: " + error);
        return seen;
    }
    viewer.realize();
    viewer.frame();
    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*viewer.getCamera(), error);
    if (!image)
    {
        expect(false, "read-back: " + error);
        return seen;
    }
    for (std::size_t i = 0; i < constants.size(); ++i)
    {
        const osg::Vec4 pixel = image->getColor(int(i), 0);
        if (pixel.g() == shaderRanMarker) seen[constants[i].name] = int(pixel.r());
    }
    expect(seen.size() == constants.size(),
           "the probe shader ran and wrote all " + std::to_string(constants.size()) + " constants");
    return seen;
}

/// The int of the first uniform called `name` on the StateSets of a graph (-1000: none).
class UniformFinder : public osg::NodeVisitor
{
public:
    explicit UniformFinder(const std::string& name)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _name(name)
    {
    }
    void apply(osg::Node& node) override
    {
        if (value == -1000 && node.getStateSet())
            if (const osg::Uniform* uniform = node.getStateSet()->getUniform(_name))
                uniform->get(value);
        traverse(node);
    }
    int value = -1000;

private:
    std::string _name;
};

/// The uniform `name` of `scene` loaded with `option`, as the plugin builds it.
int uniformAfterLoading(const std::string& scene, const std::string& option,
                        const std::string& name)
{
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options(option);
    osg::ref_ptr<osg::Node> root = osgDB::readRefNodeFile(scene, options.get());
    if (!root)
    {
        expect(false, "'" + scene + "' loads with " + option);
        return -1000;
    }
    UniformFinder finder(name);
    root->accept(finder);
    return finder.value;
}

template <typename Value>
void checkValues(const std::string& scene, const std::map<std::string, int>& seen,
                 const std::vector<Value>& values, const char* (*optionValue)(Value),
                 const std::string& key, const std::string& uniform)
{
    for (Value value : values)
    {
        const std::string option = key + "=" + optionValue(value);
        const std::string constant = osgrt::glslConstantName(value);
        const int carried = uniformAfterLoading(scene, option, uniform);
        const auto found = seen.find(constant);
        const std::string glsl = found == seen.end() ? "nothing" : std::to_string(found->second);
        expect(found != seen.end() && found->second == carried,
               option + ": " + uniform + " = " + std::to_string(carried) + ", GLSL " + constant +
                   " = " + glsl);
    }
}

void checkShaderSources()
{
    std::set<std::string> generated;
    for (const osgrt::SharedGlslConstant& constant : osgrt::sharedGlslConstants())
        generated.insert(constant.name);
    static const std::regex declaration(
        "const\\s+int\\s+(OSGRT_(MODE|METHOD|ACCELERATION|DEBUG)_[A-Z0-9_]+|OSGRT_MAX_BOUNCES)\\b");
    static const std::regex use("\\bOSGRT_(MODE|METHOD|ACCELERATION|DEBUG)_[A-Z0-9_]+");
    const int failuresBefore = failures;
    for (const osgrt::EmbeddedShader& shader : osgrt::embeddedShaders())
    {
        for (std::sregex_iterator it(shader.text.begin(), shader.text.end(), declaration), end;
             it != end; ++it)
            expect(false, shader.name + " declares " + (*it)[1].str() +
                              " itself (it belongs to the generated shared_values.glsl)");
        for (std::sregex_iterator it(shader.text.begin(), shader.text.end(), use), end; it != end;
             ++it)
            if (!generated.count(it->str()))
                expect(false, shader.name + " uses " + it->str() +
                                  ", which no option value of OptionValues.def defines");
    }
    if (failures == failuresBefore)
        expect(true, "the shaders declare no shared constant of their own and use only generated "
                     "ones");
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: raytrace_shared_values_match_glsl SCENE" << std::endl;
        return 2;
    }
    const std::string scene = std::string(argv[1]) + ".raytrace";
    checkShaderSources();
    const std::map<std::string, int> seen = constantsSeenByGlsl();

    namespace name = osgrt::uniformName;
    checkValues(scene, seen, osgrt::allRenderModes(), osgrt::renderModeName, "mode",
                name::renderMode);
    checkValues(scene, seen, osgrt::allIntersectionMethods(), osgrt::intersectionMethodName,
                "method", name::intersectionMethod);
    checkValues(scene, seen, osgrt::allAccelerationStructures(), osgrt::accelerationStructureName,
                "accel", name::accelerationStructure);
    checkValues(scene, seen, osgrt::allDebugOutputs(), osgrt::debugOutputName, "debug",
                name::debugOutput);

    const std::string deepest = "depth=" + std::to_string(osgrt::maximumDepth);
    const int depth = uniformAfterLoading(scene, deepest, name::maxDepth);
    const auto bounces = seen.find(osgrt::maxBouncesGlslName);
    expect(bounces != seen.end() && bounces->second == depth,
           deepest + ": " + name::maxDepth + " = " + std::to_string(depth) +
               ", GLSL OSGRT_MAX_BOUNCES = " +
               (bounces == seen.end() ? std::string("nothing") : std::to_string(bounces->second)));

    std::cout << (failures == 0 ? "PASS" : "FAIL") << std::endl;
    return failures == 0 ? 0 : 1;
}
