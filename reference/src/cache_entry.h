#pragma once
// Reading one entry of the reference cache back: its manifest, and every file it names checked
// against the size and hash recorded for it. Apart from reference_cache.cpp (which writes entries),
// so the reader can be fuzzed without the renderer that fills the cache (fuzz/cache_input.cpp).
#include "shadowbench/reference/reference_cache.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sb::reference {

inline constexpr const char* kManifest = "manifest.json";

// The entry in `dir`, or nullopt when the manifest is unreadable or malformed, is not the one `key`
// and `frames` need, or any file it names fails its record or is not a bare file name in `dir`.
std::optional<CacheEntry> readCacheEntry(const std::filesystem::path& dir, const std::string& key,
                                         const std::vector<uint32_t>& frames);

}  // namespace sb::reference
