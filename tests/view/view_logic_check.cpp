// The parts of osgrt-view that need no window: the drop handler (which name is loaded, what a
// failed load leaves), the GLFW-to-osgGA key, modifier and button translation, and the
// command line. Each check prints what it compared; the exit status counts the failures.

#include "DropHandler.h"
#include "KeyTranslation.h"
#include "ViewOptions.h"

#include <GLFW/glfw3.h>
#include <osg/Group>
#include <osgGA/GUIEventAdapter>

#include <iostream>
#include <string>
#include <vector>

namespace
{

int failures = 0;

template <typename T> void expectEqual(const std::string& what, const T& got, const T& expected)
{
    if (got == expected)
        std::cout << "ok:   " << what << " = " << got << "\n";
    else
    {
        std::cout << "FAIL: " << what << " = " << got << ", expected " << expected << "\n";
        ++failures;
    }
}

void checkDropNames()
{
    using osgrt::dropTargetName;
    expectEqual<std::string>("drop cow.osgt onto a .raytrace scene",
                             dropTargetName("/m/cow.osgt", true), "/m/cow.osgt.raytrace");
    expectEqual<std::string>("drop cow.osgt onto a plain scene",
                             dropTargetName("/m/cow.osgt", false), "/m/cow.osgt");
    expectEqual<std::string>("drop cow.osgt.raytrace onto a .raytrace scene",
                             dropTargetName("/m/cow.osgt.raytrace", true), "/m/cow.osgt.raytrace");
    expectEqual<std::string>("drop a name with spaces", dropTargetName("/a b/c d.obj", true),
                             "/a b/c d.obj.raytrace");
    expectEqual("isRaytraceName(x.osgt.depth=2.raytrace)",
                osgrt::isRaytraceName("x.osgt.depth=2.raytrace"), true);
    expectEqual("isRaytraceName(raytrace.osgt)", osgrt::isRaytraceName("raytrace.osgt"), false);
}

void checkDropHandler()
{
    std::vector<std::string> loaded;
    int shown = 0;
    osgrt::DropHandler handler(
        true,
        [&loaded](const std::string& name, std::string& error) -> osg::ref_ptr<osg::Node>
        {
            loaded.push_back(name);
            if (name.find("broken") != std::string::npos)
            {
                error = "cannot read '" + name + "'";
                return nullptr;
            }
            return new osg::Group;
        },
        [&shown](osg::Node&) { ++shown; });

    std::string error;
    expectEqual("drop of nothing succeeds", handler.drop({}, error), false);
    expectEqual("drop of nothing loads nothing", loaded.size(), std::size_t(0));
    expectEqual("drop of a readable file succeeds", handler.drop({"/m/cow.osgt"}, error), true);
    expectEqual<std::string>("it loads", loaded.back(), "/m/cow.osgt.raytrace");
    expectEqual("it is shown", shown, 1);
    expectEqual<std::string>("current scene", handler.currentSceneName(), "/m/cow.osgt.raytrace");
    expectEqual("drop of two files succeeds", handler.drop({"/m/a.osgt", "/m/b.obj"}, error), true);
    expectEqual<std::string>("the last of them loads", loaded.back(), "/m/b.obj.raytrace");
    expectEqual("drop of an unreadable file succeeds", handler.drop({"/m/broken.osgt"}, error),
                false);
    expectEqual<std::string>("its error names the file", error,
                             "cannot read '/m/broken.osgt.raytrace'");
    expectEqual("nothing new is shown", shown, 2);
    expectEqual<std::string>("the current scene stays", handler.currentSceneName(),
                             "/m/b.obj.raytrace");
}

void checkKeys()
{
    using Key = osgGA::GUIEventAdapter::KeySymbol;
    using Mod = osgGA::GUIEventAdapter::ModKeyMask;
    expectEqual("Escape", osgrt::osgKeyForNonTextKey(GLFW_KEY_ESCAPE), int(Key::KEY_Escape));
    expectEqual("F12", osgrt::osgKeyForNonTextKey(GLFW_KEY_F12), int(Key::KEY_F12));
    expectEqual("keypad 7", osgrt::osgKeyForNonTextKey(GLFW_KEY_KP_7), int(Key::KEY_KP_7));
    expectEqual("Left", osgrt::osgKeyForNonTextKey(GLFW_KEY_LEFT), int(Key::KEY_Left));
    expectEqual("right Shift", osgrt::osgKeyForNonTextKey(GLFW_KEY_RIGHT_SHIFT),
                int(Key::KEY_Shift_R));
    expectEqual("'r' is text", osgrt::osgKeyForNonTextKey(GLFW_KEY_R), 0);
    expectEqual("']' is text", osgrt::osgKeyForNonTextKey(GLFW_KEY_RIGHT_BRACKET), 0);
    expectEqual("space is text", osgrt::osgKeyForNonTextKey(GLFW_KEY_SPACE), 0);
    expectEqual("Ctrl+s", osgrt::osgKeyForTextKeyWithoutCharacter(GLFW_KEY_S, GLFW_MOD_CONTROL),
                int('s'));
    expectEqual(
        "Ctrl+Shift+s",
        osgrt::osgKeyForTextKeyWithoutCharacter(GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT),
        int('S'));
    expectEqual("Alt+[",
                osgrt::osgKeyForTextKeyWithoutCharacter(GLFW_KEY_LEFT_BRACKET, GLFW_MOD_ALT),
                int('['));
    expectEqual("Shift|Ctrl mask", osgrt::osgModKeyMask(GLFW_MOD_SHIFT | GLFW_MOD_CONTROL),
                int(Mod::MODKEY_SHIFT | Mod::MODKEY_CTRL));
    expectEqual("Alt|Super mask", osgrt::osgModKeyMask(GLFW_MOD_ALT | GLFW_MOD_SUPER),
                int(Mod::MODKEY_ALT | Mod::MODKEY_SUPER));
    expectEqual("left button", osgrt::osgMouseButton(GLFW_MOUSE_BUTTON_LEFT), 1u);
    expectEqual("middle button", osgrt::osgMouseButton(GLFW_MOUSE_BUTTON_MIDDLE), 2u);
    expectEqual("right button", osgrt::osgMouseButton(GLFW_MOUSE_BUTTON_RIGHT), 3u);
}

osgrt::ViewParseResult parse(std::vector<std::string> words, osgrt::ViewOptions& options,
                             std::string& error)
{
    words.insert(words.begin(), "osgrt-view");
    std::vector<char*> argv;
    for (std::string& word : words)
        argv.push_back(&word[0]);
    return osgrt::parseViewOptions(int(argv.size()), argv.data(), options, error);
}

void checkOptions()
{
    using R = osgrt::ViewParseResult;
    osgrt::ViewOptions options;
    std::string error;
    expectEqual("several files, -O, --size, --samples, --vsync off",
                parse({"a.osgt", "-O", "depth=2", "b.osgt.raytrace", "--size", "300x200",
                       "--samples", "4", "--vsync", "off", "--fullscreen"},
                      options, error) == R::Run,
                true);
    expectEqual("files", options.sceneFiles.size(), std::size_t(2));
    expectEqual<std::string>("second file", options.sceneFiles[1], "b.osgt.raytrace");
    expectEqual<std::string>("-O", options.readerOptions, "depth=2");
    expectEqual("width", options.width, 300);
    expectEqual("height", options.height, 200);
    expectEqual("samples", options.samples, 4);
    expectEqual("vsync", options.vsync, 0);
    expectEqual("fullscreen", options.fullscreen, true);

    osgrt::ViewOptions bad;
    expectEqual("no file", parse({}, bad, error) == R::Invalid, true);
    expectEqual("--vsync maybe", parse({"a.osgt", "--vsync", "maybe"}, bad, error) == R::Invalid,
                true);
    expectEqual<std::string>("its message", error, "bad --vsync 'maybe': expected on or off");
    osgrt::ViewOptions framesAlone;
    expectEqual("--frames without --screenshot",
                parse({"a.osgt", "--frames", "3"}, framesAlone, error) == R::Invalid, true);
}

} // namespace

int main()
{
    checkDropNames();
    checkDropHandler();
    checkKeys();
    checkOptions();
    std::cout << (failures ? "FAILED: " : "all passed: ") << failures << " failure(s)\n";
    return failures ? 1 : 0;
}
