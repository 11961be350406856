#include "content_hash.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <OpenImageIO/hash.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>

namespace sb::reference {

namespace fs = std::filesystem;

std::string hashBytes(std::string_view bytes) {
  const unsigned long long a = OIIO::xxhash::XXH64(bytes.data(), bytes.size(), 0x5B0A9E11ull);
  const unsigned long long b = OIIO::xxhash::XXH64(bytes.data(), bytes.size(), 0xC3D2E1F0ull);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", a, b);
  return hex;
}

std::string readFileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  // One read of the whole file: a character at a time took most of a cached reference's time.
  const std::streamoff size = in.tellg();
  std::string bytes(static_cast<size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  if (!bytes.empty() && !in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw InputError(file.string(), "", "cannot read the file");
  return bytes;
}

std::string hashFile(const fs::path& file) {
  struct Seen {
    uintmax_t size;
    fs::file_time_type modified;
    std::string hash;
  };
  static std::mutex mutex;
  static std::map<std::string, Seen> seen;
  std::error_code ec;
  const fs::path at = fs::absolute(file, ec);
  const uintmax_t size = fs::file_size(at, ec);
  const fs::file_time_type modified = ec ? fs::file_time_type{} : fs::last_write_time(at, ec);
  if (ec) return hashBytes(readFileBytes(file));  // names the file in the error
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = seen.find(at.string());
    if (it != seen.end() && it->second.size == size && it->second.modified == modified) return it->second.hash;
  }
  std::string hash = hashBytes(readFileBytes(file));
  std::lock_guard<std::mutex> lock(mutex);
  seen[at.string()] = {size, modified, hash};
  return hash;
}

}  // namespace sb::reference
