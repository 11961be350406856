#pragma once
// Content hashes for the reference cache: 128 bits from two XXH64 (OpenImageIO's) with different
// seeds, written as 32 hex digits. Not cryptographic: the cache guards against change and damage,
// not against an adversary.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sb::reference {

std::string hashBytes(std::string_view bytes);
// Throws InputError (file, message) when the file cannot be read.
std::string readFileBytes(const std::filesystem::path& file);
// hashBytes of the file's bytes, remembered for the process while its size and modification time
// stay the same: a scenario's key is asked for every frame, and Sponza's textures are 40 MB.
std::string hashFile(const std::filesystem::path& file);

}  // namespace sb::reference
