#ifndef OSGRT_CLI_ARGUMENTCURSOR_H
#define OSGRT_CLI_ARGUMENTCURSOR_H

#include <osg/Vec3d>

#include <limits>
#include <string>
#include <vector>

namespace osgrt::cli
{

/// The exit status of every tool for a bad command line (osgrt-diff, whose 0-4 are idiff's
/// verdicts, returns 5 instead).
constexpr int usageExitCode = 2;
/// The maximum of number() for values bounded below only.
constexpr double noUpperBound = std::numeric_limits<double>::max();

/** Walks a tool's argv once, argument by argument, and reads option values with typed parsers,
 * so that every tool words its refusals alike. Each message names the option and what it
 * accepts:
 *
 *     option --frames needs a value: expected a whole number in 1..100000
 *     bad --frames 'ten': expected a whole number in 1..100000
 *     unknown option '--frame': expected one of -h, --help, -o, --frames, ...
 *
 * A tool's loop is `while (args.next()) { if (args.is("-o")) args.text(...); else if ... }`;
 * the first failure stops the walk (next() returns false) and error() holds its message.*/
class ArgumentCursor
{
public:
    ArgumentCursor(int argc, char** argv);

    /// Moves to the next argument; false after the last one or once a failure is recorded.
    bool next();
    /// The argument the cursor is on.
    const std::string& argument() const { return _argument; }
    /// Whether the argument is `option`. Every option asked about is remembered, so that
    /// unknownOption() can list what the tool accepts.
    bool is(const char* option);
    /// -h or --help.
    bool isHelp();
    /// --version (print ToolVersion.h's versionText and exit 0).
    bool isVersion();
    /// Whether the argument looks like an option: a dash followed by something.
    bool isOption() const;

    /// The option's value as it is; `expected` says what it should be, e.g. "a file name".
    bool text(std::string& into, const std::string& expected);
    /// A whole number (decimal digits only) in minimum..maximum; `expected` replaces the
    /// generated "a whole number in MIN..MAX" where the range needs words.
    bool wholeNumber(long& into, long minimum, long maximum, const std::string& expected = "");
    bool wholeNumber(int& into, int minimum, int maximum);
    bool wholeNumber(unsigned int& into, unsigned int minimum, unsigned int maximum);
    /// A finite number in minimum..maximum; `expected` says so in the tool's words.
    bool number(double& into, double minimum, double maximum, const std::string& expected);
    /// WIDTHxHEIGHT, each in minimum..maximum.
    bool imageSize(int& width, int& height, int minimum, int maximum);
    /// ex,ey,ez,cx,cy,cz,ux,uy,uz (parseCameraVectors).
    bool camera(osg::Vec3d& eye, osg::Vec3d& center, osg::Vec3d& up);
    /// A comma-separated list without empty items.
    bool list(std::vector<std::string>& items, const std::string& expected);

    /// The scene argument of a tool that takes one: the first plain word; an unknown option or
    /// a second plain word fails.
    bool sceneFile(std::string& sceneFile);
    /// Fails with "unknown option '...': expected one of ..." for the current argument.
    bool unknownOption();
    /// Fails with "bad OPTION 'value': reason", for checks the typed readers do not make.
    bool reject(const std::string& value, const std::string& reason);
    /// Fails with a message of the tool's own.
    bool fail(const std::string& message);

    bool failed() const { return !_error.empty(); }
    const std::string& error() const { return _error; }

private:
    bool takeValue(std::string& value, const std::string& expected);

    std::vector<std::string> _arguments;
    std::size_t _next = 0;
    std::string _argument;
    std::vector<std::string> _options;
    std::string _error;
};

/// Prints "PROGRAM: ERROR (see PROGRAM --help)" to stderr and returns usageExitCode.
int reportUsageError(const char* program, const std::string& error);

} // namespace osgrt::cli

#endif
