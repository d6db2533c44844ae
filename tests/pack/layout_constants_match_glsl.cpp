// The packed layout's numbers and samplers have one definition, plugin/pack/SceneLayout.h and
// the buffer table (pack/PackedBufferTable.h), and reach the shaders only through the generated
// scene_layout_values.glsl. Checked on the shaders as the plugin loads them (every
// shaders/*.glsl embedded in the build, read from OSGRT_SHADER_DIR when that is set, which the
// mutation tests use to break them) and on the generated files as embedded:
// - the generated file declares exactly pack's list (layoutGlslConstants(): names, values,
//   order) and the buffer table's samplers in table order, and nothing else;
// - no hand-written shader (shaders/*.glsl) declares an int OSGRT_ constant, an OSGRT_ macro or
//   a samplerBuffer of its own;
// - every OSGRT_ name the shaders' code uses is declared by a generated file, is a preprocessor
//   name the graph sets (options' shaderDefineNames()), or is one of the GLSL-only float
//   constants a shader declares for itself (ray_offset.glsl's), never both;
// - the layout comment of scene_layout.glsl agrees: its buffer table names the buffer table's
//   samplers and texel formats in order, each record heading "N slots (B bytes) [NAME]" has
//   N = NAME's generated value and B = 16 N, and every bracketed name is a generated one;
// - every other uniform the binding sets is declared by scene_layout.glsl.

#include "CollectTestSupport.h"

#include <options/SharedGlslConstants.h>
#include <pack/LayoutGlslConstants.h>
#include <pack/PackedBufferTable.h>
#include <pack/SceneLayout.h>
#include <shadersource/EmbeddedShader.h>
#include <shadersource/ShaderSource.h>

#include <osg/GL>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace
{

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text;
}

const osgrt::EmbeddedShader* shaderNamed(const std::vector<osgrt::EmbeddedShader>& shaders,
                                         const std::string& name)
{
    for (const osgrt::EmbeddedShader& shader : shaders)
        if (shader.name == name) return &shader;
    return nullptr;
}

/// GLSL source without its comments, so that a name a comment mentions is not taken for a use.
std::string withoutComments(const std::string& text)
{
    std::string code;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if (text.compare(i, 2, "//") == 0)
        {
            while (i < text.size() && text[i] != '\n')
                ++i;
            if (i < text.size()) code += '\n';
        }
        else if (text.compare(i, 2, "/*") == 0)
        {
            const std::size_t end = text.find("*/", i + 2);
            i = end == std::string::npos ? text.size() : end + 1;
            code += ' ';
        }
        else
            code += text[i];
    }
    return code;
}

struct GeneratedDeclarations
{
    std::vector<std::pair<std::string, long>> constants;
    std::vector<std::string> samplers;
};

/// Parses a generated file line by line: comments, int constants and sampler declarations are
/// all it may hold.
GeneratedDeclarations parseGenerated(const osgrt::EmbeddedShader& shader)
{
    static const std::regex constant("const int (OSGRT_[A-Z0-9_]+) = (0x[0-9A-F]+|-?[0-9]+);");
    static const std::regex sampler("uniform samplerBuffer (osgrt_[A-Za-z0-9]+);");
    GeneratedDeclarations declarations;
    std::istringstream lines(shader.text);
    std::string line;
    while (std::getline(lines, line))
    {
        std::smatch match;
        if (line.empty() || line.compare(0, 3, "// ") == 0) continue;
        if (std::regex_match(line, match, constant))
            declarations.constants.push_back({match[1], std::stol(match[2], nullptr, 0)});
        else if (std::regex_match(line, match, sampler))
            declarations.samplers.push_back(match[1]);
        else
            FAIL(shader.name +
                 " holds a line that is neither a comment nor a declaration: " + line);
    }
    return declarations;
}

/// The generated file against pack's list and the buffer table.
void checkGeneratedLayoutValues(const GeneratedDeclarations& generated)
{
    std::vector<std::pair<std::string, long>> expected;
    for (const osgrt::LayoutGlslConstant& constant : osgrt::layoutGlslConstants())
        expected.push_back({constant.name, constant.value});
    CHECK_EQ(generated.constants.size(), expected.size());
    for (std::size_t i = 0; i < expected.size() && i < generated.constants.size(); ++i)
        osgrt_test::report(generated.constants[i] == expected[i], __FILE__, __LINE__,
                           "generated declaration " + std::to_string(i) + ": " +
                               generated.constants[i].first + " = " +
                               std::to_string(generated.constants[i].second) +
                               ", layoutGlslConstants(): " + expected[i].first + " = " +
                               std::to_string(expected[i].second));

    std::vector<std::string> tableSamplers;
    for (osgrt::PackedBufferId id : osgrt::packedBufferIds())
        tableSamplers.push_back(osgrt::packedBufferKind(id).sampler);
    osgrt_test::report(generated.samplers == tableSamplers, __FILE__, __LINE__,
                       "generated samplerBuffer declarations (" + joined(generated.samplers) +
                           ") are the buffer table's (" + joined(tableSamplers) + ")");
}

/// The hand-written shaders declare no shared value and use only declared ones.
void checkHandWrittenShaders(const std::set<std::string>& generatedNames)
{
    static const std::regex constant(
        "\\bconst\\s+(?:(?:highp|mediump|lowp)\\s+)?([A-Za-z0-9_]+)\\s+(OSGRT_[A-Za-z0-9_]*)");
    static const std::regex macro("#\\s*define\\s+(OSGRT_[A-Za-z0-9_]*)");
    static const std::regex sampler("\\b[iu]?samplerBuffer\\s+([A-Za-z0-9_]+)");
    static const std::regex use("\\bOSGRT_[A-Za-z0-9_]*");

    std::set<std::string> ownFloats;
    std::vector<std::pair<std::string, std::string>> uses; // shader, name
    for (const osgrt::EmbeddedShader& shader : osgrt::embeddedShaders())
    {
        const std::string code = withoutComments(osgrt::loadShaderSource(shader.name));
        for (std::sregex_iterator it(code.begin(), code.end(), constant), end; it != end; ++it)
        {
            const std::string type = (*it)[1], name = (*it)[2];
            if (type != "float")
                FAIL(shader.name + " declares const " + type + " " + name +
                     " itself (the layout's and the options' ints are generated from C++)");
            else if (generatedNames.count(name))
                FAIL(shader.name + " declares " + name + ", which a generated file declares");
            else
                ownFloats.insert(name);
        }
        for (std::sregex_iterator it(code.begin(), code.end(), macro), end; it != end; ++it)
            FAIL(shader.name + " defines the macro " + (*it)[1].str());
        for (std::sregex_iterator it(code.begin(), code.end(), sampler), end; it != end; ++it)
            FAIL(shader.name + " declares samplerBuffer " + (*it)[1].str() +
                 " itself (scene_layout_values.glsl declares the buffer table's samplers)");
        for (std::sregex_iterator it(code.begin(), code.end(), use), end; it != end; ++it)
            uses.push_back({shader.name, it->str()});
    }
    CHECK(!uses.empty());
    for (const auto& used : uses)
        if (!generatedNames.count(used.second) && !ownFloats.count(used.second))
            FAIL(used.first + " uses " + used.second + ", which no generated file declares");
}

/// The layout comment of scene_layout.glsl against the buffer table and the generated values.
void checkLayoutComment(const std::string& glsl, const std::map<std::string, long>& generated)
{
    std::vector<std::string> tableSamplers, tableFormats;
    for (osgrt::PackedBufferId id : osgrt::packedBufferIds())
    {
        const osgrt::PackedBufferKind& kind = osgrt::packedBufferKind(id);
        tableSamplers.push_back(kind.sampler);
        const bool rgba8 = kind.internalFormat == GL_RGBA8;
        CHECK_EQ(kind.bytesPerTexel, rgba8 ? 4u : 16u);
        CHECK(rgba8 || kind.internalFormat == GL_RGBA32F_ARB);
        tableFormats.push_back(rgba8 ? "RGBA8" : "RGBA32F");
    }
    std::vector<std::string> documentedSamplers, documentedFormats;
    static const std::regex documentedBuffer("\\n//   (osgrt_[A-Za-z0-9]+) +(RGBA32F|RGBA8) ");
    for (std::sregex_iterator it(glsl.begin(), glsl.end(), documentedBuffer), end; it != end; ++it)
    {
        documentedSamplers.push_back((*it)[1]);
        documentedFormats.push_back((*it)[2]);
    }
    osgrt_test::report(documentedSamplers == tableSamplers, __FILE__, __LINE__,
                       "the layout comment's buffers (" + joined(documentedSamplers) +
                           ") are the buffer table's (" + joined(tableSamplers) + ")");
    osgrt_test::report(documentedFormats == tableFormats, __FILE__, __LINE__,
                       "the layout comment's formats (" + joined(documentedFormats) +
                           ") are the buffer table's (" + joined(tableFormats) + ")");

    // "Light, 7 slots (112 bytes) ... [OSGRT_LIGHT_SLOTS]": the heading may wrap to a second line.
    static const std::regex heading(
        "([0-9]+) slots \\(([0-9]+) bytes\\)[^\\[]*\\[(OSGRT_[A-Z_]+)\\]");
    std::set<std::string> headed;
    for (std::sregex_iterator it(glsl.begin(), glsl.end(), heading), end; it != end; ++it)
    {
        const std::string name = (*it)[3];
        const long slots = std::stol((*it)[1]), bytes = std::stol((*it)[2]);
        const auto found = generated.find(name);
        headed.insert(name);
        osgrt_test::report(found != generated.end() && found->second == slots &&
                               bytes == slots * osgrt::layout::floatSlotBytes,
                           __FILE__, __LINE__,
                           "the layout comment's heading \"" + std::to_string(slots) + " slots (" +
                               std::to_string(bytes) + " bytes) [" + name + "]\" against " +
                               (found == generated.end()
                                    ? std::string("no generated constant")
                                    : "the generated " + std::to_string(found->second)));
    }
    for (const char* record :
         {"OSGRT_LIGHT_SLOTS", "OSGRT_MATERIAL_SLOTS", "OSGRT_DRAWABLE_SLOTS",
          "OSGRT_TEXTURE_SLOTS", "OSGRT_BVH_NODE_SLOTS", "OSGRT_INSTANCE_SLOTS"})
        osgrt_test::report(headed.count(record) == 1, __FILE__, __LINE__,
                           std::string("the layout comment has a record heading for ") + record);

    static const std::regex bracketed("\\[(OSGRT_[A-Za-z0-9_]*)\\]");
    for (std::sregex_iterator it(glsl.begin(), glsl.end(), bracketed), end; it != end; ++it)
        osgrt_test::report(generated.count((*it)[1]) == 1, __FILE__, __LINE__,
                           "the layout comment's [" + (*it)[1].str() + "] is a generated constant");
}

/// The non-sampler uniforms the binding sets (graph/PackedSceneBinding.cpp).
void checkUniformDeclarations(const std::string& glsl)
{
    namespace uniform = osgrt::layout::uniform;
    for (const char* name :
         {uniform::lightCount, uniform::materialCount, uniform::drawableCount,
          uniform::textureCount, uniform::triangleCount, uniform::materialRecordsStart,
          uniform::drawableRecordsStart, uniform::textureRecordsStart, uniform::sceneOrigin,
          uniform::triangleLayout, uniform::topLevelNodesStart, uniform::topLevelNodeCount})
    {
        const std::regex declaration("uniform [a-zA-Z0-9]+ " + std::string(name) + ";");
        osgrt_test::report(std::regex_search(glsl, declaration), __FILE__, __LINE__,
                           std::string("scene_layout.glsl declares uniform ") + name);
    }
}

} // namespace

int main()
{
    const osgrt::EmbeddedShader* layoutValues =
        shaderNamed(osgrt::generatedShaders(), "scene_layout_values.glsl");
    const osgrt::EmbeddedShader* sharedValues =
        shaderNamed(osgrt::generatedShaders(), "shared_values.glsl");
    const std::string sceneLayout = osgrt::loadShaderSource("scene_layout.glsl");
    CHECK(layoutValues != nullptr);
    CHECK(sharedValues != nullptr);
    CHECK(!sceneLayout.empty());
    if (!layoutValues || !sharedValues || sceneLayout.empty())
        return osgrt_test::finishChecks("layout_constants_match_glsl");

    const GeneratedDeclarations generated = parseGenerated(*layoutValues);
    checkGeneratedLayoutValues(generated);

    std::map<std::string, long> generatedValues;
    std::set<std::string> generatedNames;
    for (const GeneratedDeclarations& file : {generated, parseGenerated(*sharedValues)})
        for (const auto& constant : file.constants)
        {
            osgrt_test::report(generatedNames.insert(constant.first).second, __FILE__, __LINE__,
                               constant.first + " is declared once by the generated files");
            generatedValues[constant.first] = constant.second;
        }
    // The preprocessor names the graph sets on pass 2's StateSet come from C++ too (the shaders
    // import them with #pragma import_defines; raytrace.program_uniforms_match_graph checks that).
    std::set<std::string> knownNames = generatedNames;
    for (const std::string& define : osgrt::shaderDefineNames())
        knownNames.insert(define);
    checkHandWrittenShaders(knownNames);
    checkLayoutComment(sceneLayout, generatedValues);
    checkUniformDeclarations(sceneLayout);
    return osgrt_test::finishChecks("layout_constants_match_glsl");
}
