#include "headless/HeadlessGraphicsContext.h"

#include <cstdlib>
#include <ostream>

namespace osgrt
{

void printBackend(std::ostream& out, const std::string& prefix,
                  const HeadlessGraphicsContext& context)
{
    const char* chosenBy = std::getenv("OSGRT_BACKEND_CHOSEN_BY");
    out << prefix << ": backend: " << context.getBackendName() << " ("
        << (chosenBy && *chosenBy ? chosenBy : "direct") << "): " << context.describeBackend()
        << std::endl;
}

} // namespace osgrt
