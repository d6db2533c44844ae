#include "KeyTranslation.h"

#include <GLFW/glfw3.h>
#include <osgGA/GUIEventAdapter>

namespace osgrt
{

using Key = osgGA::GUIEventAdapter::KeySymbol;

int osgKeyForNonTextKey(int glfwKey)
{
    if (glfwKey >= GLFW_KEY_F1 && glfwKey <= GLFW_KEY_F25)
        return Key::KEY_F1 + (glfwKey - GLFW_KEY_F1);
    if (glfwKey >= GLFW_KEY_KP_0 && glfwKey <= GLFW_KEY_KP_9)
        return Key::KEY_KP_0 + (glfwKey - GLFW_KEY_KP_0);
    switch (glfwKey)
    {
    case GLFW_KEY_ESCAPE:
        return Key::KEY_Escape;
    case GLFW_KEY_ENTER:
        return Key::KEY_Return;
    case GLFW_KEY_TAB:
        return Key::KEY_Tab;
    case GLFW_KEY_BACKSPACE:
        return Key::KEY_BackSpace;
    case GLFW_KEY_INSERT:
        return Key::KEY_Insert;
    case GLFW_KEY_DELETE:
        return Key::KEY_Delete;
    case GLFW_KEY_RIGHT:
        return Key::KEY_Right;
    case GLFW_KEY_LEFT:
        return Key::KEY_Left;
    case GLFW_KEY_DOWN:
        return Key::KEY_Down;
    case GLFW_KEY_UP:
        return Key::KEY_Up;
    case GLFW_KEY_PAGE_UP:
        return Key::KEY_Page_Up;
    case GLFW_KEY_PAGE_DOWN:
        return Key::KEY_Page_Down;
    case GLFW_KEY_HOME:
        return Key::KEY_Home;
    case GLFW_KEY_END:
        return Key::KEY_End;
    case GLFW_KEY_CAPS_LOCK:
        return Key::KEY_Caps_Lock;
    case GLFW_KEY_SCROLL_LOCK:
        return Key::KEY_Scroll_Lock;
    case GLFW_KEY_NUM_LOCK:
        return Key::KEY_Num_Lock;
    case GLFW_KEY_PRINT_SCREEN:
        return Key::KEY_Print;
    case GLFW_KEY_PAUSE:
        return Key::KEY_Pause;
    case GLFW_KEY_KP_DECIMAL:
        return Key::KEY_KP_Decimal;
    case GLFW_KEY_KP_DIVIDE:
        return Key::KEY_KP_Divide;
    case GLFW_KEY_KP_MULTIPLY:
        return Key::KEY_KP_Multiply;
    case GLFW_KEY_KP_SUBTRACT:
        return Key::KEY_KP_Subtract;
    case GLFW_KEY_KP_ADD:
        return Key::KEY_KP_Add;
    case GLFW_KEY_KP_ENTER:
        return Key::KEY_KP_Enter;
    case GLFW_KEY_KP_EQUAL:
        return Key::KEY_KP_Equal;
    case GLFW_KEY_LEFT_SHIFT:
        return Key::KEY_Shift_L;
    case GLFW_KEY_LEFT_CONTROL:
        return Key::KEY_Control_L;
    case GLFW_KEY_LEFT_ALT:
        return Key::KEY_Alt_L;
    case GLFW_KEY_LEFT_SUPER:
        return Key::KEY_Super_L;
    case GLFW_KEY_RIGHT_SHIFT:
        return Key::KEY_Shift_R;
    case GLFW_KEY_RIGHT_CONTROL:
        return Key::KEY_Control_R;
    case GLFW_KEY_RIGHT_ALT:
        return Key::KEY_Alt_R;
    case GLFW_KEY_RIGHT_SUPER:
        return Key::KEY_Super_R;
    case GLFW_KEY_MENU:
        return Key::KEY_Menu;
    default:
        return 0;
    }
}

int osgKeyForTextKeyWithoutCharacter(int glfwKey, int glfwMods)
{
    // GLFW's printable key codes are their US-layout ASCII characters ('A' for GLFW_KEY_A).
    if (glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z)
        return (glfwMods & GLFW_MOD_SHIFT) ? glfwKey : glfwKey - 'A' + 'a';
    if (glfwKey >= GLFW_KEY_SPACE && glfwKey <= GLFW_KEY_GRAVE_ACCENT) return glfwKey;
    return 0;
}

int osgModKeyMask(int glfwMods)
{
    using Mod = osgGA::GUIEventAdapter::ModKeyMask;
    int mask = 0;
    if (glfwMods & GLFW_MOD_SHIFT) mask |= Mod::MODKEY_SHIFT;
    if (glfwMods & GLFW_MOD_CONTROL) mask |= Mod::MODKEY_CTRL;
    if (glfwMods & GLFW_MOD_ALT) mask |= Mod::MODKEY_ALT;
    if (glfwMods & GLFW_MOD_SUPER) mask |= Mod::MODKEY_SUPER;
    if (glfwMods & GLFW_MOD_CAPS_LOCK) mask |= Mod::MODKEY_CAPS_LOCK;
    if (glfwMods & GLFW_MOD_NUM_LOCK) mask |= Mod::MODKEY_NUM_LOCK;
    return mask;
}

unsigned int osgMouseButton(int glfwButton)
{
    switch (glfwButton)
    {
    case GLFW_MOUSE_BUTTON_LEFT:
        return 1;
    case GLFW_MOUSE_BUTTON_MIDDLE:
        return 2;
    case GLFW_MOUSE_BUTTON_RIGHT:
        return 3;
    default:
        return unsigned(glfwButton) + 1;
    }
}

} // namespace osgrt
