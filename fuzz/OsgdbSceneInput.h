#ifndef OSGRT_FUZZ_OSGDBSCENEINPUT_H
#define OSGRT_FUZZ_OSGDBSCENEINPUT_H

#include <cstddef>
#include <cstdint>

namespace osgrt_fuzz
{

/// Loads osgDB's ReaderWriter for `extension` ("osgt", "osgb": the fork's osgdb_osg plugin,
/// found through OSG_LIBRARY_PATH as in the tests); aborts with a message when it is missing,
/// since the target would then fuzz nothing.
void requireReaderWriter(const char* extension);

/// Reads the bytes as a file of that extension from a memory stream and, when a node comes
/// back, runs collect and pack on it with the default options (PipelineChecks.h).
void readAndCollect(const char* extension, const std::uint8_t* data, std::size_t size);

} // namespace osgrt_fuzz

#endif
