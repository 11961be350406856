#include "cache_entry.h"

#include "content_hash.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace sb::reference {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// Whether the file the record names is there, with its size and hash.
bool matches(const fs::path& dir, const Json& record) {
  const fs::path file = dir / record.at("name").get<std::string>();
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size != record.at("size").get<uintmax_t>()) return false;
  return hashBytes(readFileBytes(file)) == record.at("hash").get<std::string>();
}

}  // namespace

std::optional<CacheEntry> readCacheEntry(const fs::path& dir, const std::string& key, const std::vector<uint32_t>& frames) {
  std::ifstream in(dir / kManifest);
  if (!in) return std::nullopt;
  try {
    const Json manifest = Json::parse(in);
    if (manifest.at("key").get<std::string>() != key) return std::nullopt;
    CacheEntry entry{key, dir, {}, true};
    for (const Json& f : manifest.at("frames")) {
      FrameFiles files{f.at("frame").get<uint32_t>(), dir / f.at("exr").at("name").get<std::string>(), {},
                       f.at("mean_std_error").get<std::vector<float>>(), f.at("max_std_error").get<std::vector<float>>()};
      if (!matches(dir, f.at("exr"))) return std::nullopt;
      if (f.contains("png")) {
        if (!matches(dir, f.at("png"))) return std::nullopt;
        files.png = dir / f.at("png").at("name").get<std::string>();
      }
      entry.frames.push_back(std::move(files));
    }
    if (entry.frames.size() != frames.size()) return std::nullopt;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (entry.frames[i].frame != frames[i]) return std::nullopt;
    }
    return entry;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable, truncated or malformed manifest
  }
}

std::optional<CacheEntry> validCacheEntry(const fs::path& dir, const std::string& key, const std::vector<uint32_t>& frames) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return std::nullopt;
  std::optional<CacheEntry> entry = readCacheEntry(dir, key, frames);
  if (!entry) fs::remove_all(dir, ec);
  return entry;
}

}  // namespace sb::reference
