#pragma once
// Where the fuzz inputs become files: the readers take paths, as the harness gives them. One folder
// per process (two fuzzers may run at once), removed at exit.
#include <filesystem>
#include <string_view>

namespace sb::fuzz {

const std::filesystem::path& scratchDir();
// Writes `bytes` to scratchDir() / relative (creating its folder) and returns the path.
std::filesystem::path writeScratchFile(const std::filesystem::path& relative, std::string_view bytes);

}  // namespace sb::fuzz
