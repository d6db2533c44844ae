#ifndef OSGRT_VIEW_GLFWEVENTBRIDGE_H
#define OSGRT_VIEW_GLFWEVENTBRIDGE_H

#include <osgGA/EventQueue>
#include <osgViewer/GraphicsWindow>

#include <functional>
#include <map>
#include <string>
#include <vector>

struct GLFWwindow;

namespace osgrt
{

/** Installs GLFW callbacks on a window that turn its input into osgGA events on an embedded OSG
 * window's queue, the way osgViewer's own X11 window does: keys with their modifiers, mouse
 * buttons, motion and scroll (in framebuffer pixels, the viewport's units), framebuffer
 * resizes (which also resize the OSG window, so cameras get the new viewport) and closing.
 * Dropped files go to the drop callback. One bridge per window; it must outlive the window's
 * event processing.*/
class GlfwEventBridge
{
public:
    using DropCallback = std::function<void(const std::vector<std::string>& paths)>;

    GlfwEventBridge(GLFWwindow* window, osgViewer::GraphicsWindow& osgWindow, DropCallback drop);
    ~GlfwEventBridge();

private:
    static GlfwEventBridge& of(GLFWwindow* window);
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onCharacter(GLFWwindow* window, unsigned int codepoint);
    static void onCursor(GLFWwindow* window, double x, double y);
    static void onButton(GLFWwindow* window, int button, int action, int mods);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onFramebufferSize(GLFWwindow* window, int width, int height);
    static void onWindowSize(GLFWwindow* window, int width, int height);
    static void onClose(GLFWwindow* window);
    static void onDrop(GLFWwindow* window, int count, const char** paths);

    osgGA::EventQueue& queue();
    void setModifiers(int glfwMods);
    /// window coordinates to framebuffer pixels (they differ on a HiDPI output)
    void toPixels(double x, double y, float& px, float& py) const;
    void updateScale();

    GLFWwindow* _window;
    osg::observer_ptr<osgViewer::GraphicsWindow> _osgWindow;
    DropCallback _drop;
    double _scaleX = 1.0, _scaleY = 1.0;
    double _cursorX = 0.0, _cursorY = 0.0;
    int _textKeyAwaitingCharacter = -1; ///< a GLFW key pressed whose character comes next
    std::map<int, int> _pressedSymbol;  ///< GLFW key -> the osgGA symbol its press sent
};

} // namespace osgrt

#endif
