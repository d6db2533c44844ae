// The floor=COEF[:PATTERN] option text (options/RaytraceOptions.h FloorOption): accepted forms,
// the canonical spelling describeRaytraceOptions prints and its round trip, later tokens
// winning, and the exact refusals (the plugin prefixes them with the file name).

#include "CollectTestSupport.h"

#include <options/FileNameParameters.h>
#include <options/RaytraceOptions.h>

namespace
{

void expectFloor(const std::string& text, float coefficient, osgrt::FloorPattern pattern,
                 const std::string& described)
{
    osgrt::RaytraceOptions options;
    std::string error;
    const bool parsed = osgrt::applyRaytraceOptions(text, options, error);
    osgrt_test::report(parsed && options.floor.present &&
                           options.floor.coefficient == coefficient &&
                           options.floor.pattern == pattern,
                       __FILE__, __LINE__,
                       "'" + text + "' gives a floor of " + std::to_string(coefficient) + " " +
                           osgrt::floorPatternName(pattern) + " (error: " + error + ")");
    const std::string description = osgrt::describeRaytraceOptions(options);
    osgrt_test::report(description == described, __FILE__, __LINE__,
                       "'" + text + "' describes as '" + described + "', got '" + description +
                           "'");
    osgrt::RaytraceOptions again;
    osgrt_test::report(osgrt::applyRaytraceOptions(description, again, error) &&
                           again.floor.present == options.floor.present &&
                           again.floor.coefficient == options.floor.coefficient &&
                           again.floor.pattern == options.floor.pattern,
                       __FILE__, __LINE__, "'" + description + "' reads back the same floor");
}

void expectRefusal(const std::string& text, const std::string& message)
{
    osgrt::RaytraceOptions options;
    std::string error;
    const bool parsed = osgrt::applyRaytraceOptions(text, options, error);
    osgrt_test::report(!parsed && error == message, __FILE__, __LINE__,
                       "'" + text + "' fails with '" + message + "', got '" + error + "'");
}

} // namespace

int main()
{
    const std::string defaults = "depth=4 mode=fixed-reflective method=watertight accel=bvh "
                                 "debug=off lod=off";
    {
        osgrt::RaytraceOptions options;
        CHECK(!options.floor.present);
        CHECK_EQ(osgrt::describeRaytraceOptions(options), defaults);
    }
    using osgrt::FloorPattern;
    expectFloor("floor=0.5", 0.5f, FloorPattern::Checker, defaults + " floor=0.5");
    expectFloor("floor=0.5:checker", 0.5f, FloorPattern::Checker, defaults + " floor=0.5");
    expectFloor("floor=.25:plain", 0.25f, FloorPattern::Plain, defaults + " floor=0.25:plain");
    expectFloor("floor=0", 0.0f, FloorPattern::Checker, defaults + " floor=0");
    expectFloor("floor=1", 1.0f, FloorPattern::Checker, defaults + " floor=1");
    expectFloor("floor=0.1", 0.1f, FloorPattern::Checker, defaults + " floor=0.1");
    // After reflect= rules, before stats; later floor= tokens win.
    expectFloor("stats,floor=0.9:plain reflect=a*:0.5 floor=0.7", 0.7f, FloorPattern::Checker,
                defaults + " reflect=a*:0.5 floor=0.7 stats");
    {
        osgrt::RaytraceOptions options;
        std::string error;
        CHECK(osgrt::applyRaytraceOptions("floor=0.5 floor=off", options, error));
        CHECK(!options.floor.present);
        CHECK_EQ(osgrt::describeRaytraceOptions(options), defaults);
    }

    const std::string expected =
        "raytrace option '%': floor must be COEF[:checker|plain]|off with COEF in [0,1] (";
    auto refusal = [&](const std::string& token, const std::string& reason)
    {
        std::string message = expected;
        message.replace(message.find('%'), 1, token);
        return message + reason + ")";
    };
    expectRefusal("floor=abc", refusal("floor=abc", "COEF 'abc' is not a number"));
    expectRefusal("floor=2", refusal("floor=2", "COEF 2 is outside [0,1]"));
    expectRefusal("floor=-0.5", refusal("floor=-0.5", "COEF -0.5 is outside [0,1]"));
    expectRefusal("floor=nan", refusal("floor=nan", "COEF nan is outside [0,1]"));
    expectRefusal("floor=0.5x", refusal("floor=0.5x", "COEF '0.5x' is not a number"));
    expectRefusal("floor=", refusal("floor=", "empty COEF"));
    expectRefusal("floor=:plain", refusal("floor=:plain", "empty COEF"));
    expectRefusal("floor=0.5:shiny",
                  refusal("floor=0.5:shiny", "PATTERN 'shiny' is not one of checker|plain"));
    expectRefusal("floor=0.5:", refusal("floor=0.5:", "PATTERN '' is not one of checker|plain"));
    expectRefusal("depth=2 floor=0.5:plain:x",
                  refusal("floor=0.5:plain:x", "PATTERN 'plain:x' is not one of checker|plain"));
    // A bare "floor" is no key=value token.
    {
        osgrt::RaytraceOptions options;
        std::string error;
        CHECK(!osgrt::applyRaytraceOptions("floor", options, error));
        CHECK(error.find("unknown raytrace option 'floor' (accepted: ") == 0);
        CHECK(error.find("floor=COEF[:checker|plain]|off") != std::string::npos);
    }
    // The file-name form: model.osgt.floor=0.5.raytrace splits at the right dot.
    for (const char* parameters : {"floor=0.5", "floor=0.5:plain,depth=2"})
    {
        std::string model, split;
        CHECK(osgrt::splitFileNameParameters(std::string("cow.osgt.") + parameters, model, split));
        CHECK_EQ(model, std::string("cow.osgt"));
        CHECK_EQ(split, std::string(parameters));
    }

    return osgrt_test::finishChecks("floor_option_parsing_and_round_trip");
}
