// Checks, without a GL context, the texture-buffer facts the rest of the project relies on in
// the OSG headers and libosg it is built and run with:
// - at compile time, the GL_TEXTURE_BUFFER enums have their upstream (Khronos) values;
// - at run time, GL_TEXTURE_BUFFER is one of osg::StateSet's texture modes, and
//   setTextureAttributeAndModes() with an osg::TextureBuffer files the attribute in that unit's
//   texture attribute list. With "--expect fixed" (the fork) it must set no GL_TEXTURE_BUFFER
//   mode; with "--expect stock-bug" (Debian's OSG 3.6.5) the mode is set, which is what makes
//   stock OSG call glEnable(GL_TEXTURE_BUFFER). Guards the StateSet side of
//   osg-patches/0001-TextureBuffer-declare-no-mode-usage.patch.

#include <osg/GL>
#include <osg/StateSet>
#include <osg/TextureBuffer>
#include <osg/Version>

#include <cstring>
#include <iostream>

static_assert(GL_TEXTURE_BUFFER == 0x8C2A, "GL_TEXTURE_BUFFER");
static_assert(GL_MAX_TEXTURE_BUFFER_SIZE == 0x8C2B, "GL_MAX_TEXTURE_BUFFER_SIZE");
static_assert(GL_TEXTURE_BINDING_BUFFER == 0x8C2C, "GL_TEXTURE_BINDING_BUFFER");
static_assert(GL_TEXTURE_BUFFER_DATA_STORE_BINDING == 0x8C2D,
              "GL_TEXTURE_BUFFER_DATA_STORE_BINDING");
// Core OpenGL has no unsuffixed GL_TEXTURE_BUFFER_FORMAT (3.1 replaced the query by
// GL_TEXTURE_INTERNAL_FORMAT); neither OSG 3.6.5 nor Mesa's glext.h defines it, only the
// ARB_texture_buffer_object and EXT_texture_buffer_object names.
static_assert(GL_TEXTURE_BUFFER_FORMAT_ARB == 0x8C2E, "GL_TEXTURE_BUFFER_FORMAT_ARB");
static_assert(GL_TEXTURE_BUFFER_FORMAT_EXT == 0x8C2E, "GL_TEXTURE_BUFFER_FORMAT_EXT");
#ifdef GL_TEXTURE_BUFFER_FORMAT
static_assert(GL_TEXTURE_BUFFER_FORMAT == 0x8C2E, "GL_TEXTURE_BUFFER_FORMAT");
#endif

namespace
{

bool check(bool condition, const char* what)
{
    std::cout << (condition ? "ok:   " : "FAIL: ") << what << std::endl;
    return condition;
}

} // namespace

int main(int argc, char** argv)
{
    const bool expectFixed =
        argc == 3 && std::strcmp(argv[1], "--expect") == 0 && std::strcmp(argv[2], "fixed") == 0;
    const bool expectStockBug = argc == 3 && std::strcmp(argv[1], "--expect") == 0 &&
                                std::strcmp(argv[2], "stock-bug") == 0;
    if (!expectFixed && !expectStockBug)
    {
        std::cerr << "usage: " << argv[0] << " --expect fixed|stock-bug" << std::endl;
        return 2;
    }
    std::cout << "OpenSceneGraph " << osgGetVersion() << "; GL_TEXTURE_BUFFER_FORMAT is "
#ifdef GL_TEXTURE_BUFFER_FORMAT
              << "defined"
#else
              << "not defined (only the _ARB/_EXT names)"
#endif
              << std::endl;

    const unsigned int unit = 2;
    osg::ref_ptr<osg::TextureBuffer> buffer = new osg::TextureBuffer;
    osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;
    stateSet->setTextureAttributeAndModes(unit, buffer.get(), osg::StateAttribute::ON);

    bool pass = check(osg::isTextureMode(GL_TEXTURE_BUFFER),
                      "osg::isTextureMode(GL_TEXTURE_BUFFER) is true");
    pass &= check(stateSet->getTextureAttribute(unit, osg::StateAttribute::TEXTURE) == buffer.get(),
                  "the TextureBuffer is the TEXTURE attribute of its unit");
    pass &= check(stateSet->getTextureAttributeList().size() == unit + 1 &&
                      stateSet->getTextureAttributeList()[unit].size() == 1,
                  "it is the only entry in that unit's texture attribute list");
    pass &=
        check(stateSet->getAttributeList().empty(), "nothing was filed as a non-texture attribute");
    pass &= check(stateSet->getModeList().count(GL_TEXTURE_BUFFER) == 0,
                  "GL_TEXTURE_BUFFER is not in the non-texture mode list");

    const osg::StateAttribute::GLModeValue mode = stateSet->getTextureMode(unit, GL_TEXTURE_BUFFER);
    if (expectFixed)
        pass &= check(mode == osg::StateAttribute::INHERIT,
                      "fixed: no GL_TEXTURE_BUFFER texture mode is set (nothing to glEnable)");
    else
        pass &= check(mode == osg::StateAttribute::ON,
                      "stock bug: GL_TEXTURE_BUFFER is set as texture mode ON (glEnable follows)");

    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
