#include "shadersource/ShaderIncludes.h"

#include <map>
#include <regex>
#include <sstream>

namespace osgrt
{

namespace
{

class IncludeExpander
{
public:
    IncludeExpander(const ShaderLoader& load) : _load(load) {}

    bool expand(const std::string& source, const std::string& name, std::ostream& out,
                std::string& error)
    {
        const int number = int(_numbers.size());
        _numbers[name] = number;
        static const std::regex include("^\\s*#\\s*include\\s+\"([^\"]+)\"\\s*$");
        std::istringstream lines(source);
        std::string line;
        int lineNumber = 0;
        bool first = true;
        while (std::getline(lines, line))
        {
            ++lineNumber;
            if (!first) out << "\n";
            first = false;
            std::smatch match;
            if (!std::regex_match(line, match, include))
            {
                out << line;
                continue;
            }
            const std::string included = match[1];
            if (_numbers.count(included)) continue; // already in the program, or a cycle
            const std::string text = _load(included);
            if (text.empty())
            {
                error = "cannot include \"" + included + "\" (line " + std::to_string(lineNumber) +
                        " of " + name + "): no such shader";
                return false;
            }
            out << "#line 1 " << _numbers.size() << "\n";
            if (!expand(text, included, out, error)) return false;
            out << "\n#line " << lineNumber + 1 << " " << number;
        }
        // Keep a final newline where the source had one.
        if (!source.empty() && source.back() == '\n') out << "\n";
        return true;
    }

private:
    const ShaderLoader& _load;
    std::map<std::string, int> _numbers;
};

} // namespace

std::string expandShaderIncludes(const std::string& source, const std::string& name,
                                 const ShaderLoader& load, std::string& error)
{
    error.clear();
    IncludeExpander expander(load);
    std::ostringstream out;
    if (!expander.expand(source, name, out, error)) return std::string();
    return out.str();
}

} // namespace osgrt
