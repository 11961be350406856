#include "cache_entry.h"

#include "content_hash.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace sb::reference {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// A whole number the manifest holds. nlohmann's get<unsigned> of a float or a negative number is a
// cast whose result is undefined out of range (1e20 as a frame); a damaged manifest must not get that far.
uint64_t unsignedField(const Json& j, const char* key, uint64_t max) {
  const Json& v = j.at(key);
  if (!v.is_number_unsigned() || v.get<uint64_t>() > max) throw std::invalid_argument(std::string(key) + ": not a count");
  return v.get<uint64_t>();
}

// The file a record names, which must be one of the entry's own: the cache writes bare file names,
// and "../other-entry/frame_00000.exr" or an absolute path would hand out another entry's frame.
fs::path fileOf(const fs::path& dir, const Json& record) {
  const std::string name = record.at("name").get<std::string>();
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    throw std::invalid_argument("name: not a file of the entry");
  return dir / name;
}

// Whether the file the record names is there, with its size and hash.
bool matches(const fs::path& dir, const Json& record) {
  const fs::path file = fileOf(dir, record);
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size != unsignedField(record, "size", UINTMAX_MAX)) return false;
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
      FrameFiles files{static_cast<uint32_t>(unsignedField(f, "frame", UINT32_MAX)), fileOf(dir, f.at("exr")), {},
                       f.at("mean_std_error").get<std::vector<float>>(), f.at("max_std_error").get<std::vector<float>>()};
      if (!matches(dir, f.at("exr"))) return std::nullopt;
      if (f.contains("png")) {
        if (!matches(dir, f.at("png"))) return std::nullopt;
        files.png = fileOf(dir, f.at("png"));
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

}  // namespace sb::reference
