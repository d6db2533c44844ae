#ifndef OSGRT_VIEW_GLFWWINDOW_H
#define OSGRT_VIEW_GLFWWINDOW_H

#include <memory>
#include <string>

struct GLFWwindow;

namespace osgrt
{

struct WindowSettings
{
    int width = 640; ///< screen coordinates; the framebuffer is larger on a HiDPI output
    int height = 480;
    bool fullscreen = false;
    int samples = 0;
    int vsync = -1; ///< 1 on, 0 off, -1 leave the driver's default
    std::string title;
};

/** A GLFW window with a current OpenGL context (compatibility profile, RGBA8, 24-bit depth,
 * 8-bit stencil, double-buffered), owning GLFW's initialisation for its lifetime.*/
class GlfwWindow
{
public:
    /** nullptr on failure, error carrying GLFW's reason.*/
    static std::unique_ptr<GlfwWindow> create(const WindowSettings& settings, std::string& error);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return _window; }
    void framebufferSize(int& width, int& height) const;
    void windowSize(int& width, int& height) const;

    /** Full screen on the primary monitor at its current video mode, or back to the window's
     * last windowed position and size, through glfwSetWindowMonitor.*/
    void toggleFullscreen();
    bool isFullscreen() const;

    /** GLFW's version string, which names its window system ("3.3.8 X11 GLX ..." or
     * "3.3.8 Wayland EGL ..."), and the context's creation API.*/
    std::string describe() const;

private:
    explicit GlfwWindow(GLFWwindow* window) : _window(window) {}

    GLFWwindow* _window;
    int _windowedX = 0, _windowedY = 0, _windowedWidth = 0, _windowedHeight = 0;
};

} // namespace osgrt

#endif
