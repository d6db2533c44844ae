#include "NameGlob.h"

namespace osgrt
{

bool matchesGlob(const std::string& glob, const std::string& name)
{
    // Greedy matching with one backtrack point: on a mismatch, let the most recent '*' swallow
    // one more character. Only the latest star needs remembering, because any match an earlier
    // star could make by growing is also reachable by growing the later one; this keeps the
    // match O(|glob| * |name|) without recursion.
    std::size_t g = 0, n = 0;
    std::size_t starGlob = std::string::npos, starName = 0;
    while (n < name.size())
    {
        // '*' first: a glob star facing a '*' in the name is still a wildcard, not a literal.
        if (g < glob.size() && glob[g] == '*')
        {
            starGlob = g++;
            starName = n;
        }
        else if (g < glob.size() && (glob[g] == '?' || glob[g] == name[n]))
        {
            ++g;
            ++n;
        }
        else if (starGlob != std::string::npos)
        {
            g = starGlob + 1;
            n = ++starName;
        }
        else
        {
            return false;
        }
    }
    while (g < glob.size() && glob[g] == '*')
        ++g;
    return g == glob.size();
}

} // namespace osgrt
