// Names the file a shared library of this process was loaded from, so a test can show
// (and check) which OpenSceneGraph build, the fork or the distribution's, it exercised.
#pragma once

#include <link.h>

#include <string>

namespace osgrt_test
{

/** Path of the first loaded shared object whose file name contains namePart (e.g.
 * "libosgDB.so" or "osgdb_exr.so"), or an empty string when none is loaded. */
inline std::string loadedLibraryPath(const std::string& namePart)
{
    struct Search
    {
        const std::string* namePart;
        std::string found;
    } search{&namePart, std::string()};
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) -> int
        {
            Search& s = *static_cast<Search*>(data);
            const std::string path = info->dlpi_name ? info->dlpi_name : "";
            const std::string::size_type slash = path.rfind('/');
            const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
            if (file.find(*s.namePart) == std::string::npos) return 0;
            s.found = path;
            return 1;
        },
        &search);
    return search.found;
}

} // namespace osgrt_test
