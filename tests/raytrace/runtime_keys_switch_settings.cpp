// The root that default.osgt.raytrace returns carries an event callback whose keys switch the
// render mode, the intersection method and the depth through uniforms (no reload), and which
// lists its keys in osgViewer's help once it has seen an event through a view. The method key
// cycles the four tests that read the packed vertices; a graph loaded with method=baldwin-weber
// (packed with its rows) keeps its method.
// usage: runtime_keys_switch_settings SCENE.raytrace (needs OSG_LIBRARY_PATH to find the plugin)

#include <osg/ApplicationUsage>
#include <osg/NodeVisitor>
#include <osgDB/ReadFile>
#include <osgGA/EventQueue>
#include <osgGA/GUIEventHandler>
#include <osgViewer/Viewer>

#include <iostream>
#include <string>

namespace
{

/// Finds the first uniform called `name` anywhere in a graph's StateSets.
class UniformFinder : public osg::NodeVisitor
{
public:
    explicit UniformFinder(const std::string& name)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _name(name)
    {
    }
    void apply(osg::Node& node) override
    {
        if (!found && node.getStateSet()) found = node.getStateSet()->getUniform(_name);
        traverse(node);
    }
    osg::Uniform* found = nullptr;

private:
    std::string _name;
};

int uniformValue(osg::Node& root, const std::string& name)
{
    UniformFinder finder(name);
    root.accept(finder);
    int value = -1;
    if (!finder.found || !finder.found->get(value)) std::cout << "no int uniform " << name << "\n";
    return value;
}

int failures = 0;

void expect(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok: " : "FAIL: ") << what << "\n";
    if (!condition) ++failures;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: runtime_keys_switch_settings SCENE.raytrace\n";
        return 2;
    }
    // readRefNodeFile does not take a reference to the options: hold them here.
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options("mode=fixed-reflective depth=2");
    osg::ref_ptr<osg::Node> root = osgDB::readRefNodeFile(argv[1], options.get());
    if (!root)
    {
        std::cout << "FAIL: cannot load " << argv[1] << "\n";
        return 1;
    }
    auto* handler = dynamic_cast<osgGA::GUIEventHandler*>(root->getEventCallback());
    expect(handler != nullptr, "the root has a GUIEventHandler as event callback");
    if (!handler) return 1;

    osg::ref_ptr<osgViewer::Viewer> viewer = new osgViewer::Viewer;
    viewer->setSceneData(root.get());
    osg::ref_ptr<osgGA::EventQueue> queue = new osgGA::EventQueue;
    auto press = [&](int key)
    {
        osg::ref_ptr<osgGA::GUIEventAdapter> event = queue->keyPress(key);
        // As the scene's event traversal calls it first, then as the view's handler.
        handler->handle(*event, *viewer, root.get(), nullptr);
        // osgViewer::Viewer::eventTraversal calls a view's handlers with no object.
        for (auto& viewHandler : viewer->getEventHandlers())
            if (auto* guiHandler = dynamic_cast<osgGA::GUIEventHandler*>(viewHandler.get()))
                guiHandler->handle(*event, *viewer, nullptr, nullptr);
    };

    expect(uniformValue(*root, "osgrt_renderMode") == 0, "starts in fixed-reflective (0)");
    expect(uniformValue(*root, "osgrt_maxDepth") == 2, "starts at depth 2");
    expect(uniformValue(*root, "osgrt_intersectionMethod") == 3, "starts watertight (3)");
    expect(uniformValue(*root, "osgrt_triangleLayout") == 2,
           "packed with the shared-vertex layout (2)");

    press('r');
    expect(viewer->getEventHandlers().size() == 1, "the handler joined the view's handlers");
    expect(uniformValue(*root, "osgrt_renderMode") == 1, "r: fixed-all (1)");
    press('r');
    press('r');
    expect(uniformValue(*root, "osgrt_renderMode") == 3, "r r: shader-all (3)");
    press('r');
    expect(uniformValue(*root, "osgrt_renderMode") == 0, "r: back to fixed-reflective");
    press('i');
    expect(uniformValue(*root, "osgrt_intersectionMethod") == 0, "i: barycentric (0)");
    press('i');
    expect(uniformValue(*root, "osgrt_intersectionMethod") == 1, "i: geometric (1)");
    press('i');
    expect(uniformValue(*root, "osgrt_intersectionMethod") == 2, "i: moller-trumbore (2)");
    press('i');
    expect(uniformValue(*root, "osgrt_intersectionMethod") == 3,
           "i: watertight again, baldwin-weber skipped");
    press(']');
    expect(uniformValue(*root, "osgrt_maxDepth") == 3, "]: depth 3");
    for (int i = 0; i < 10; ++i)
        press('[');
    expect(uniformValue(*root, "osgrt_maxDepth") == 0, "[ x10: depth stops at 0");
    for (int i = 0; i < 10; ++i)
        press(']');
    expect(uniformValue(*root, "osgrt_maxDepth") == 8, "] x10: depth stops at 8");
    press('x');
    expect(uniformValue(*root, "osgrt_renderMode") == 0, "other keys change nothing");

    osg::ref_ptr<osg::ApplicationUsage> usage = new osg::ApplicationUsage;
    viewer->getUsage(*usage);
    const auto& bindings = usage->getKeyboardMouseBindings();
    for (const char* key : {"r", "i", "]", "["})
        expect(bindings.count(key) == 1 && bindings.at(key).find("raytrace") != std::string::npos,
               std::string("osgviewer's help lists key ") + key);

    // method=baldwin-weber: the rows layout, and 'i' leaves the method alone.
    osg::ref_ptr<osgDB::Options> rowsOptions = new osgDB::Options("method=baldwin-weber");
    osg::ref_ptr<osg::Node> rows = osgDB::readRefNodeFile(argv[1], rowsOptions.get());
    expect(rows.valid(), "loads with method=baldwin-weber");
    if (!rows) return 1;
    auto* rowsHandler = dynamic_cast<osgGA::GUIEventHandler*>(rows->getEventCallback());
    expect(uniformValue(*rows, "osgrt_intersectionMethod") == 4, "baldwin-weber (4)");
    expect(uniformValue(*rows, "osgrt_triangleLayout") == 1, "packed with the rows layout (1)");
    if (rowsHandler)
    {
        osg::ref_ptr<osgGA::GUIEventAdapter> event = queue->keyPress('i');
        expect(rowsHandler->handle(*event, *viewer, nullptr, nullptr), "i is handled");
        expect(uniformValue(*rows, "osgrt_intersectionMethod") == 4, "i: still baldwin-weber");
    }
    return failures == 0 ? 0 : 1;
}
