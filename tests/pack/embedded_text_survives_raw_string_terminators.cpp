// osgrt_embed_shaders (plugin/shadersource/EmbedShaders.cmake) keeps a file's exact bytes
// even when it contains `)"`, the generator's own first delimiters, a trailing backslash,
// CMake variable and bracket syntax, semicolons and no final newline: the copy compiled into
// this test equals the file read at run time.
//
// Usage: pack_embedded_text_survives_raw_string_terminators FILE

#include "CollectTestSupport.h"

#include <shadersource/EmbeddedShader.h>

#include <fstream>
#include <sstream>

namespace osgrt
{
// Generated for this test by osgrt_embed_shaders in tests/pack/CMakeLists.txt.
const std::vector<EmbeddedShader>& trickyEmbeddedShaders();
} // namespace osgrt

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " FILE" << std::endl;
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    const std::string onDisk = content.str();
    CHECK(!onDisk.empty());

    const std::vector<osgrt::EmbeddedShader>& embedded = osgrt::trickyEmbeddedShaders();
    CHECK_EQ(embedded.size(), 1u);
    if (embedded.size() == 1)
    {
        CHECK_EQ(embedded[0].name, std::string("raw_string_terminators.glsl"));
        CHECK_EQ(embedded[0].text.size(), onDisk.size());
        CHECK(embedded[0].text == onDisk);
    }
    return osgrt_test::finishChecks("embedded_text_survives_raw_string_terminators");
}
