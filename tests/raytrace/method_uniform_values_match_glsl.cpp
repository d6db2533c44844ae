// The value RaytraceControls writes into osgrt_intersectionMethod for each method= name is the
// constant shaders/scene_trace.glsl (as embedded in the build) tests for it: OSGRT_METHOD_<NAME>,
// NAME the option name in capitals with '-' as '_'. Every such constant has a method, and every
// method a constant. Adding a method on one side only fails here.

#include "graph/RaytraceControls.h"
#include "graph/ShaderUniformNames.h"
#include "shadersource/ShaderSource.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <regex>

int main()
{
    const std::string glsl = osgrt::loadShaderSource("scene_trace.glsl");
    std::map<std::string, int> constants;
    static const std::regex declaration("const int (OSGRT_METHOD_[A-Z_]+) = ([0-9]+);");
    for (std::sregex_iterator it(glsl.begin(), glsl.end(), declaration), end; it != end; ++it)
        constants[(*it)[1]] = std::stoi((*it)[2]);

    int failures = 0;
    auto expect = [&](bool condition, const std::string& what)
    {
        std::cout << (condition ? "ok: " : "FAIL: ") << what << "\n";
        if (!condition) ++failures;
    };
    expect(!constants.empty(), "scene_trace.glsl declares OSGRT_METHOD_* constants");

    for (osgrt::IntersectionMethod method : osgrt::allIntersectionMethods())
    {
        std::string constant = std::string("OSGRT_METHOD_") + osgrt::intersectionMethodName(method);
        std::transform(constant.begin(), constant.end(), constant.begin(),
                       [](char c) {
                           return c == '-' ? '_'
                                           : char(std::toupper(static_cast<unsigned char>(c)));
                       });
        osgrt::RaytraceOptions options;
        options.method = method;
        osg::ref_ptr<osgrt::RaytraceControls> controls =
            new osgrt::RaytraceControls(options, nullptr);
        int value = -1;
        controls->methodUniform()->get(value);
        const auto found = constants.find(constant);
        expect(found != constants.end(), constant + " is declared");
        if (found == constants.end()) continue;
        expect(found->second == value, constant + " = " + std::to_string(found->second) +
                                           " in GLSL, RaytraceControls sets " +
                                           std::to_string(value));
        constants.erase(found);
    }
    for (const auto& constant : constants)
        expect(false, constant.first + " in scene_trace.glsl has no method= name");
    return failures == 0 ? 0 : 1;
}
