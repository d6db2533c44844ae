#include "GlfwWindow.h"

#include <GLFW/glfw3.h>

#include <cstdio>

namespace osgrt
{

namespace
{

std::string lastGlfwError;
bool printGlfwErrors = false;

// GLFW reports errors through a callback only. Until the window exists the last one becomes
// the reason create() gives (one message, not two); later ones (a platform refusing a request
// at run time) are printed as they come.
void onGlfwError(int code, const char* description)
{
    lastGlfwError = description ? description : "unknown GLFW error";
    if (printGlfwErrors)
        std::fprintf(stderr, "osgrt-view: GLFW error 0x%x: %s\n", code, lastGlfwError.c_str());
}

} // namespace

std::unique_ptr<GlfwWindow> GlfwWindow::create(const WindowSettings& settings, std::string& error)
{
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
    {
        error = "cannot initialise GLFW (no display to open a window on?): " + lastGlfwError;
        return nullptr;
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    // No version or profile hint: GLFW then asks for a legacy context, which Mesa gives as its
    // highest compatibility profile; osgviewer's fixed-function modes need it.
    glfwWindowHint(GLFW_RED_BITS, 8);
    glfwWindowHint(GLFW_GREEN_BITS, 8);
    glfwWindowHint(GLFW_BLUE_BITS, 8);
    glfwWindowHint(GLFW_ALPHA_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, settings.samples);
    // The framebuffer, not the window, follows the monitor's scale (HiDPI); OSG's viewport is
    // set from the framebuffer size.
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
    glfwWindowHintString(GLFW_X11_CLASS_NAME, "osgrt-view");
    glfwWindowHintString(GLFW_X11_INSTANCE_NAME, "osgrt-view");

    GLFWmonitor* monitor = settings.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    int width = settings.width, height = settings.height;
    if (monitor)
        if (const GLFWvidmode* mode = glfwGetVideoMode(monitor))
        {
            width = mode->width;
            height = mode->height;
        }
    GLFWwindow* window = glfwCreateWindow(width, height, settings.title.c_str(), monitor, nullptr);
    if (!window)
    {
        error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                " OpenGL window: " + lastGlfwError;
        glfwTerminate();
        return nullptr;
    }
    printGlfwErrors = true;
    glfwMakeContextCurrent(window);
    if (settings.vsync >= 0) glfwSwapInterval(settings.vsync);

    std::unique_ptr<GlfwWindow> result(new GlfwWindow(window));
    result->_windowedWidth = settings.width;
    result->_windowedHeight = settings.height;
    return result;
}

GlfwWindow::~GlfwWindow()
{
    glfwDestroyWindow(_window);
    glfwTerminate();
}

void GlfwWindow::framebufferSize(int& width, int& height) const
{
    glfwGetFramebufferSize(_window, &width, &height);
}

void GlfwWindow::windowSize(int& width, int& height) const
{
    glfwGetWindowSize(_window, &width, &height);
}

bool GlfwWindow::isFullscreen() const
{
    return glfwGetWindowMonitor(_window) != nullptr;
}

void GlfwWindow::toggleFullscreen()
{
    if (isFullscreen())
    {
        glfwSetWindowMonitor(_window, nullptr, _windowedX, _windowedY, _windowedWidth,
                             _windowedHeight, GLFW_DONT_CARE);
        return;
    }
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode)
    {
        std::fprintf(stderr, "osgrt-view: no monitor to go full screen on\n");
        return;
    }
    // Wayland has no window positions (GLFW reports an error and leaves 0, 0); only the size
    // matters there.
    glfwGetWindowPos(_window, &_windowedX, &_windowedY);
    glfwGetWindowSize(_window, &_windowedWidth, &_windowedHeight);
    glfwSetWindowMonitor(_window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

std::string GlfwWindow::describe() const
{
    const int api = glfwGetWindowAttrib(_window, GLFW_CONTEXT_CREATION_API);
    return std::string("GLFW ") + glfwGetVersionString() + ", context through " +
           (api == GLFW_EGL_CONTEXT_API      ? "EGL"
            : api == GLFW_OSMESA_CONTEXT_API ? "OSMesa"
                                             : "the native API (GLX on X11, EGL on Wayland)");
}

} // namespace osgrt
