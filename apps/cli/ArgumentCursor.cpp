#include "ArgumentCursor.h"

#include "CommandLineValues.h"

#include <algorithm>
#include <iostream>

namespace osgrt::cli
{

ArgumentCursor::ArgumentCursor(int argc, char** argv)
    : _arguments(argv + (argc > 0 ? 1 : 0), argv + std::max(argc, 0))
{
}

bool ArgumentCursor::next()
{
    if (failed() || _next >= _arguments.size()) return false;
    _argument = _arguments[_next++];
    return true;
}

bool ArgumentCursor::is(const char* option)
{
    if (std::find(_options.begin(), _options.end(), option) == _options.end())
        _options.push_back(option);
    return _argument == option;
}

bool ArgumentCursor::isHelp()
{
    // Both are asked about, so both are listed as accepted.
    const bool shortForm = is("-h");
    const bool longForm = is("--help");
    return shortForm || longForm;
}

bool ArgumentCursor::isVersion()
{
    return is("--version");
}

bool ArgumentCursor::isOption() const
{
    return _argument.size() > 1 && _argument[0] == '-';
}

bool ArgumentCursor::takeValue(std::string& value, const std::string& expected)
{
    if (_next >= _arguments.size())
        return fail("option " + _argument + " needs a value: expected " + expected);
    value = _arguments[_next++];
    return true;
}

bool ArgumentCursor::text(std::string& into, const std::string& expected)
{
    return takeValue(into, expected);
}

bool ArgumentCursor::wholeNumber(long& into, long minimum, long maximum,
                                 const std::string& expected)
{
    const std::string accepted =
        !expected.empty()
            ? expected
            : "a whole number in " + std::to_string(minimum) + ".." + std::to_string(maximum);
    std::string value;
    if (!takeValue(value, accepted)) return false;
    long parsed = 0;
    if (!parseWholeNumber(value, parsed) || parsed < minimum || parsed > maximum)
        return reject(value, "expected " + accepted);
    into = parsed;
    return true;
}

bool ArgumentCursor::wholeNumber(int& into, int minimum, int maximum)
{
    long value = 0;
    if (!wholeNumber(value, minimum, maximum)) return false;
    into = int(value);
    return true;
}

bool ArgumentCursor::wholeNumber(unsigned int& into, unsigned int minimum, unsigned int maximum)
{
    long value = 0;
    if (!wholeNumber(value, long(minimum), long(maximum))) return false;
    into = (unsigned int)value;
    return true;
}

bool ArgumentCursor::number(double& into, double minimum, double maximum,
                            const std::string& expected)
{
    std::string value;
    if (!takeValue(value, expected)) return false;
    double parsed = 0.0;
    if (!parseFiniteNumber(value, parsed) || parsed < minimum || parsed > maximum)
        return reject(value, "expected " + expected);
    into = parsed;
    return true;
}

bool ArgumentCursor::imageSize(int& width, int& height, int minimum, int maximum)
{
    std::string value, error;
    if (!takeValue(value, "WIDTHxHEIGHT in pixels, each in " + std::to_string(minimum) + ".." +
                              std::to_string(maximum)))
        return false;
    if (!parseImageSize(value, minimum, maximum, width, height, error, _argument))
        return fail(error);
    return true;
}

bool ArgumentCursor::camera(osg::Vec3d& eye, osg::Vec3d& center, osg::Vec3d& up)
{
    std::string value, error;
    if (!takeValue(value, "9 comma-separated numbers ex,ey,ez,cx,cy,cz,ux,uy,uz")) return false;
    if (!parseCameraVectors(value, eye, center, up, error, _argument)) return fail(error);
    return true;
}

bool ArgumentCursor::list(std::vector<std::string>& items, const std::string& expected)
{
    std::string value;
    if (!takeValue(value, expected)) return false;
    std::vector<std::string> parts = split(value, ',');
    if (std::find(parts.begin(), parts.end(), std::string()) != parts.end())
        return reject(value, "expected " + expected + ", without empty items");
    items = std::move(parts);
    return true;
}

bool ArgumentCursor::sceneFile(std::string& sceneFile)
{
    if (isOption()) return unknownOption();
    if (!sceneFile.empty())
        return fail("more than one scene file given ('" + sceneFile + "' and '" + _argument + "')");
    sceneFile = _argument;
    return true;
}

bool ArgumentCursor::unknownOption()
{
    std::string accepted;
    for (const std::string& option : _options)
        accepted += (accepted.empty() ? "" : ", ") + option;
    return fail("unknown option '" + _argument + "': expected one of " + accepted);
}

bool ArgumentCursor::reject(const std::string& value, const std::string& reason)
{
    return fail("bad " + _argument + " '" + value + "': " + reason);
}

bool ArgumentCursor::fail(const std::string& message)
{
    if (_error.empty()) _error = message;
    return false;
}

int reportUsageError(const char* program, const std::string& error)
{
    std::cerr << program << ": " << error << " (see " << program << " --help)" << std::endl;
    return usageExitCode;
}

} // namespace osgrt::cli
