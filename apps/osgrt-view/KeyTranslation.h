#ifndef OSGRT_VIEW_KEYTRANSLATION_H
#define OSGRT_VIEW_KEYTRANSLATION_H

namespace osgrt
{

/** osgGA's key symbol for a GLFW key that produces no text (Escape, arrows, F1, keypad, Shift,
 * ...), or 0 for a key whose symbol is the character it types (letters, digits, punctuation,
 * space), which GLFW reports through its character callback, layout and Shift applied.*/
int osgKeyForNonTextKey(int glfwKey);

/** osgGA's symbol for a text key when GLFW sends no character for it (Ctrl or Alt held): the
 * key's unshifted US-layout character, upper case for letters with Shift; 0 if none.*/
int osgKeyForTextKeyWithoutCharacter(int glfwKey, int glfwMods);

/** osgGA::GUIEventAdapter::ModKeyMask bits for GLFW's modifier bits.*/
int osgModKeyMask(int glfwMods);

/** osgGA's mouse button number (1 left, 2 middle, 3 right, then 4...) for a GLFW button.*/
unsigned int osgMouseButton(int glfwButton);

} // namespace osgrt

#endif
