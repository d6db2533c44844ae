#include "GlfwEventBridge.h"

#include "KeyTranslation.h"

#include <GLFW/glfw3.h>

#include <iostream>

namespace osgrt
{

GlfwEventBridge::GlfwEventBridge(GLFWwindow* window, osgViewer::GraphicsWindow& osgWindow,
                                 DropCallback drop)
    : _window(window), _osgWindow(&osgWindow), _drop(std::move(drop))
{
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, onKey);
    glfwSetCharCallback(window, onCharacter);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetMouseButtonCallback(window, onButton);
    glfwSetScrollCallback(window, onScroll);
    glfwSetFramebufferSizeCallback(window, onFramebufferSize);
    glfwSetWindowSizeCallback(window, onWindowSize);
    glfwSetWindowCloseCallback(window, onClose);
    glfwSetDropCallback(window, onDrop);
    updateScale();
}

GlfwEventBridge::~GlfwEventBridge()
{
    glfwSetKeyCallback(_window, nullptr);
    glfwSetCharCallback(_window, nullptr);
    glfwSetCursorPosCallback(_window, nullptr);
    glfwSetMouseButtonCallback(_window, nullptr);
    glfwSetScrollCallback(_window, nullptr);
    glfwSetFramebufferSizeCallback(_window, nullptr);
    glfwSetWindowSizeCallback(_window, nullptr);
    glfwSetWindowCloseCallback(_window, nullptr);
    glfwSetDropCallback(_window, nullptr);
    glfwSetWindowUserPointer(_window, nullptr);
}

GlfwEventBridge& GlfwEventBridge::of(GLFWwindow* window)
{
    return *static_cast<GlfwEventBridge*>(glfwGetWindowUserPointer(window));
}

osgGA::EventQueue& GlfwEventBridge::queue()
{
    return *_osgWindow->getEventQueue();
}

void GlfwEventBridge::setModifiers(int glfwMods)
{
    queue().getCurrentEventState()->setModKeyMask(osgModKeyMask(glfwMods));
}

void GlfwEventBridge::updateScale()
{
    int windowWidth = 0, windowHeight = 0, pixelWidth = 0, pixelHeight = 0;
    glfwGetWindowSize(_window, &windowWidth, &windowHeight);
    glfwGetFramebufferSize(_window, &pixelWidth, &pixelHeight);
    _scaleX = windowWidth > 0 ? double(pixelWidth) / windowWidth : 1.0;
    _scaleY = windowHeight > 0 ? double(pixelHeight) / windowHeight : 1.0;
}

void GlfwEventBridge::toPixels(double x, double y, float& px, float& py) const
{
    px = float(x * _scaleX);
    py = float(y * _scaleY);
}

void GlfwEventBridge::onKey(GLFWwindow* window, int key, int, int action, int mods)
{
    GlfwEventBridge& self = of(window);
    self.setModifiers(mods);
    osgGA::EventQueue& queue = self.queue();
    if (action == GLFW_RELEASE)
    {
        auto pressed = self._pressedSymbol.find(key);
        if (pressed == self._pressedSymbol.end()) return;
        queue.keyRelease(pressed->second);
        self._pressedSymbol.erase(pressed);
        return;
    }
    // Press or repeat. A key without text is its own symbol; a text key's symbol is the
    // character GLFW reports next (layout and Shift applied), except with Ctrl or Alt held,
    // when GLFW sends no character.
    if (const int symbol = osgKeyForNonTextKey(key))
    {
        self._pressedSymbol[key] = symbol;
        queue.keyPress(symbol);
    }
    else if (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))
    {
        if (const int symbol = osgKeyForTextKeyWithoutCharacter(key, mods))
        {
            self._pressedSymbol[key] = symbol;
            queue.keyPress(symbol);
        }
    }
    else
        self._textKeyAwaitingCharacter = key;
}

void GlfwEventBridge::onCharacter(GLFWwindow* window, unsigned int codepoint)
{
    GlfwEventBridge& self = of(window);
    const int symbol = int(codepoint);
    if (self._textKeyAwaitingCharacter >= 0)
        self._pressedSymbol[self._textKeyAwaitingCharacter] = symbol;
    self._textKeyAwaitingCharacter = -1;
    self.queue().keyPress(symbol);
}

void GlfwEventBridge::onCursor(GLFWwindow* window, double x, double y)
{
    GlfwEventBridge& self = of(window);
    self._cursorX = x;
    self._cursorY = y;
    float px = 0.0f, py = 0.0f;
    self.toPixels(x, y, px, py);
    self.queue().mouseMotion(px, py);
}

void GlfwEventBridge::onButton(GLFWwindow* window, int button, int action, int mods)
{
    GlfwEventBridge& self = of(window);
    self.setModifiers(mods);
    float px = 0.0f, py = 0.0f;
    self.toPixels(self._cursorX, self._cursorY, px, py);
    if (action == GLFW_PRESS)
        self.queue().mouseButtonPress(px, py, osgMouseButton(button));
    else
        self.queue().mouseButtonRelease(px, py, osgMouseButton(button));
}

void GlfwEventBridge::onScroll(GLFWwindow* window, double dx, double dy)
{
    using Motion = osgGA::GUIEventAdapter::ScrollingMotion;
    osgGA::EventQueue& queue = of(window).queue();
    if (dy > 0.0) queue.mouseScroll(Motion::SCROLL_UP);
    if (dy < 0.0) queue.mouseScroll(Motion::SCROLL_DOWN);
    if (dx > 0.0) queue.mouseScroll(Motion::SCROLL_RIGHT);
    if (dx < 0.0) queue.mouseScroll(Motion::SCROLL_LEFT);
}

void GlfwEventBridge::onFramebufferSize(GLFWwindow* window, int width, int height)
{
    GlfwEventBridge& self = of(window);
    self.updateScale();
    if (width <= 0 || height <= 0) return; // minimised
    // resized() updates the traits and every camera's viewport and projection, as
    // GraphicsWindowX11 does on a ConfigureNotify; the event tells the handlers.
    self._osgWindow->resized(0, 0, width, height);
    self.queue().windowResize(0, 0, width, height);
    // Said on the output because a resize arrives asynchronously: tests wait for this line.
    std::cout << "osgrt-view: framebuffer resized to " << width << "x" << height << std::endl;
}

void GlfwEventBridge::onWindowSize(GLFWwindow* window, int, int)
{
    of(window).updateScale();
}

// Not closeWindow(): osgViewer answers CLOSE_WINDOW by closing the OSG window, which frees its
// osg::State, and an embedded window stays "valid", so the next frame would render through the
// freed state (a crash, seen in view_x11_close). QUIT_APPLICATION ends the viewer's loop instead,
// and GLFW destroys the window after it.
void GlfwEventBridge::onClose(GLFWwindow* window)
{
    of(window).queue().quitApplication();
}

void GlfwEventBridge::onDrop(GLFWwindow* window, int count, const char** paths)
{
    GlfwEventBridge& self = of(window);
    if (!self._drop) return;
    std::vector<std::string> list;
    for (int i = 0; i < count; ++i)
        if (paths[i]) list.push_back(paths[i]);
    self._drop(list);
}

} // namespace osgrt
