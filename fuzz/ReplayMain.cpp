// main() for a fuzz target built without libFuzzer (gcc, or any normal build): runs
// LLVMFuzzerTestOneInput once on every file named, or found directly in a folder named, on the
// command line, so CTest replays the committed corpus and its regression inputs in every build,
// the sanitized one included.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace
{

std::vector<std::filesystem::path> inputsOf(const std::filesystem::path& argument)
{
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argument))
    {
        for (const auto& entry : std::filesystem::directory_iterator(argument))
            if (entry.is_regular_file()) files.push_back(entry.path());
    }
    else
        files.push_back(argument);
    return files;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: " << argv[0] << " FILE_OR_FOLDER..." << std::endl;
        return 2;
    }
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    std::size_t replayed = 0;
    for (int i = 1; i < argc; ++i)
        for (const std::filesystem::path& file : inputsOf(argv[i]))
        {
            std::ifstream in(file, std::ios::binary);
            if (!in)
            {
                std::cerr << argv[0] << ": cannot read " << file << std::endl;
                return 1;
            }
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                   bytes.size());
            ++replayed;
        }
    std::cout << argv[0] << ": replayed " << replayed << " inputs" << std::endl;
    return replayed > 0 ? 0 : 1;
}
