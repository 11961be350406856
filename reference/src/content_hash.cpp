#include "content_hash.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <OpenImageIO/hash.h>

#include <cstdio>
#include <fstream>
#include <iterator>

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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace sb::reference
