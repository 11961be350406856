#include "exr_header_check.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace sb {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kMagic = 20000630;   // 76 2f 31 01
constexpr uint32_t kLongNames = 0x400;  // names of up to 255 bytes, else 31
constexpr uint32_t kMultiPart = 0x1000; // headers follow each other up to an empty one

// A damaged name as text: bytes outside printable ASCII as \xNN.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

class HeaderReader {
 public:
  explicit HeaderReader(const fs::path& file) : mFile(file), mIn(file, std::ios::binary) {
    std::error_code ec;
    mSize = fs::file_size(file, ec);
    if (ec || !mIn) fail("cannot read the file");
  }

  uint32_t u32() {
    uint8_t b[4];
    if (!mIn.read(reinterpret_cast<char*>(b), 4)) fail("the header is truncated");
    mAt += 4;
    return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  }

  // A NUL-terminated name of at most `max` bytes; empty at the end of a header.
  std::string name(size_t max) {
    std::string s;
    for (char c; mIn.get(c);) {
      ++mAt;
      if (c == '\0') return s;
      if (s.size() == max) fail("an attribute name is longer than " + std::to_string(max) + " bytes");
      s += c;
    }
    fail("the header is truncated");
  }

  void skip(const std::string& attribute, uint32_t size) {
    if (size > 0x7fffffff || size > mSize - mAt) {
      fail("attribute \"" + printable(attribute) + "\" claims " + std::to_string(size) + " bytes, more than the " +
           std::to_string(mSize - mAt) + " left in the file");
    }
    mIn.seekg(static_cast<std::streamoff>(size), std::ios::cur);
    mAt += size;
  }

  [[noreturn]] void fail(const std::string& message) const { throw InputError(mFile.string(), "header", message); }

 private:
  fs::path mFile;
  std::ifstream mIn;
  uint64_t mSize = 0;
  uint64_t mAt = 0;
};

}  // namespace

void checkExrHeader(const fs::path& file) {
  HeaderReader r(file);
  if (r.u32() != kMagic) return;  // not OpenEXR: OpenEXR itself says so
  const uint32_t flags = r.u32();
  const size_t maxName = flags & kLongNames ? 255 : 31;
  for (;;) {
    std::string attribute = r.name(maxName);
    // An empty header ends a multi-part file's list (a single empty header OpenEXR refuses itself).
    if (attribute.empty()) return;
    for (; !attribute.empty(); attribute = r.name(maxName)) {
      r.name(maxName);  // the type
      r.skip(attribute, r.u32());
    }
    if (!(flags & kMultiPart)) return;
  }
}

}  // namespace sb
