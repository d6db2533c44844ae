// The uniforms pass 2's program declares and those the plugin's graph sets are the same, with the
// same types: SCENE.raytrace is loaded (mode=shader-all, so the graph holds every kind of drawable
// instance) and rendered one headless frame (pass 2 attaches its program at its first cull), every
// osgrt_ uniform on its StateSets is collected, and the program found there has its shader
// sources scanned for `uniform TYPE NAME;`. Each uniform the graph sets must be
// declared with its type (a sampler takes its texture unit as an int), and each one declared must
// be set. A rename on one side only (graph/ShaderUniformNames.h, pack/SceneLayout.h or a shader)
// fails here. Likewise every preprocessor name the graph may set (shaderDefineNames() of
// options/SharedGlslConstants.h) must be imported by a shader with `#pragma import_defines`, or OSG
// would not pass it on. usage: raytrace_program_uniforms_match_graph SCENE (needs OSG_LIBRARY_PATH
// to find the plugin)

#include "headless/HeadlessViewer.h"
#include "options/SharedGlslConstants.h"

#include <osg/NodeVisitor>
#include <osg/Program>
#include <osgDB/Options>
#include <osgDB/ReadFile>
#include <osgGA/TrackballManipulator>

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

/// Every osgrt_ uniform (name -> GLSL type) and the first program on a graph's StateSets.
class GraphState : public osg::NodeVisitor
{
public:
    GraphState() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Node& node) override
    {
        if (const osg::StateSet* state = node.getStateSet())
        {
            for (const auto& entry : state->getUniformList())
            {
                const osg::Uniform* uniform = entry.second.first.get();
                if (uniform->getName().compare(0, 6, "osgrt_") == 0)
                    uniforms[uniform->getName()] = osg::Uniform::getTypename(uniform->getType());
            }
            if (!program)
                program = dynamic_cast<const osg::Program*>(
                    state->getAttribute(osg::StateAttribute::PROGRAM));
        }
        traverse(node);
    }
    std::map<std::string, std::string> uniforms;
    osg::ref_ptr<const osg::Program> program;
};

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: raytrace_program_uniforms_match_graph SCENE" << std::endl;
        return 2;
    }
    const std::string scene = std::string(argv[1]) + ".raytrace";
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options("mode=shader-all");
    osg::ref_ptr<osg::Node> root = osgDB::readRefNodeFile(scene, options.get());
    if (!root)
    {
        std::cout << "FAIL: cannot load '" << scene << "'" << std::endl;
        return 1;
    }
    osgViewer::Viewer viewer;
    viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.setSceneData(root.get());
    osgrt::HeadlessSettings settings;
    settings.width = 64;
    settings.height = 48;
    std::string error;
    if (!osgrt::setUpHeadlessViewer(viewer, settings, error))
    {
        std::cout << "FAIL: headless context: " << error << std::endl;
        return 1;
    }
    viewer.realize();
    viewer.frame();

    GraphState graph;
    root->accept(graph);
    expect(graph.program.valid(), "the graph holds pass 2's program");
    if (!graph.program) return 1;

    std::map<std::string, std::string> declared;
    std::set<std::string> imported;
    static const std::regex declaration("\\buniform\\s+(\\w+)\\s+(\\w+)\\s*;");
    static const std::regex importDefines("#pragma\\s+import_defines\\s*\\(([^)]*)\\)");
    static const std::regex word("\\w+");
    for (unsigned int i = 0; i < graph.program->getNumShaders(); ++i)
    {
        const std::string source = graph.program->getShader(i)->getShaderSource();
        for (std::sregex_iterator it(source.begin(), source.end(), declaration), end; it != end;
             ++it)
            declared[(*it)[2]] = (*it)[1];
        for (std::sregex_iterator it(source.begin(), source.end(), importDefines), end; it != end;
             ++it)
        {
            const std::string names = (*it)[1];
            for (std::sregex_iterator name(names.begin(), names.end(), word); name != end; ++name)
                imported.insert(name->str());
        }
    }
    for (const std::string& define : osgrt::shaderDefineNames())
        expect(imported.count(define) == 1,
               define + " is imported by a shader's #pragma import_defines");
    expect(!declared.empty(), "the program declares uniforms");

    for (const auto& set : graph.uniforms)
    {
        const auto found = declared.find(set.first);
        if (found == declared.end())
        {
            expect(false, set.first + " (" + set.second + ") is set but no shader declares it");
            continue;
        }
        const bool sampler = found->second.compare(0, 7, "sampler") == 0;
        expect(found->second == set.second || (sampler && set.second == "int"),
               set.first + ": declared " + found->second + ", set as " + set.second);
    }
    for (const auto& glsl : declared)
        if (!graph.uniforms.count(glsl.first))
            expect(false, glsl.first + " (" + glsl.second +
                              ") is declared but the graph sets "
                              "no such uniform");

    std::cout << (failures == 0 ? "PASS" : "FAIL") << std::endl;
    return failures == 0 ? 0 : 1;
}
