#include "shadowbench/scene/texture_io.h"

#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/limits.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <fstream>
#include <functional>

namespace sb {

namespace {

// Reads `n` bytes at `offset` of an image; false past its end.
using ReadAt = std::function<bool(uint64_t offset, uint8_t* out, size_t n)>;

// Whether a PNG's chunks run whole, each within the image's `size` bytes, up to IEND. OpenImageIO
// 2.4's PNG reader leaks its error message when libpng runs out of data (png_error's longjmp skips
// the string's destructor; docs/reliability.md), so a truncated PNG is refused before it is opened.
// Anything that is not a PNG is left to OpenImageIO to judge.
bool truncatedPng(uint64_t size, const ReadAt& read) {
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  uint8_t head[8];
  if (!read(0, head, 8) || std::memcmp(head, kSignature, 8) != 0) return false;
  for (uint64_t at = 8;;) {
    if (!read(at, head, 8)) return true;
    const uint64_t length = uint64_t(head[0]) << 24 | uint64_t(head[1]) << 16 | uint64_t(head[2]) << 8 | head[3];
    at += 8 + length + 4;  // length, type, data, CRC
    if (at > size) return true;
    if (std::memcmp(head + 4, "IEND", 4) == 0) return false;
  }
}

void refuseTruncatedPng(uint64_t size, const ReadAt& read, const std::string& name) {
  if (truncatedPng(size, read)) throw InputError(name, "", "cannot read the image: the PNG is truncated");
}

OIIO::ImageSpec readConfig() {
  OIIO::ImageSpec config;
  // Keep colour as authored: OpenImageIO otherwise premultiplies PNG colour by alpha.
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

Texture readAll(OIIO::ImageInput* in, const std::string& name) {
  if (!in) throw InputError(name, "", "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  int channels = std::min(spec.nchannels, 4);
  if (spec.width <= 0 || spec.height <= 0 || channels < 1) throw InputError(name, "", "the image has no pixels");
  // Before the pixels are allocated: a few bytes of header can claim gigabytes.
  if (uint64_t(spec.width) > kMaxTextureSide || uint64_t(spec.height) > kMaxTextureSide ||
      uint64_t(spec.width) * uint64_t(spec.height) > kMaxTexturePixels) {
    throw InputError(name, "", std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                   " is larger than a texture may be (" + std::to_string(kMaxTextureSide) +
                                   " per side, " + std::to_string(kMaxTexturePixels) + " pixels)");
  }
  std::vector<uint8_t> src(static_cast<size_t>(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, src.data())) {
    throw InputError(name, "", "cannot decode the image: " + in->geterror());
  }
  Texture t;
  t.name = name;
  t.width = spec.width;
  t.height = spec.height;
  t.rgba.resize(static_cast<size_t>(t.width) * t.height * 4);
  for (size_t p = 0, n = static_cast<size_t>(t.width) * t.height; p < n; ++p) {
    const uint8_t* s = &src[p * channels];
    uint8_t* d = &t.rgba[p * 4];
    // Grey (1 channel), grey + alpha (2), RGB (3) or RGBA (4); missing alpha is opaque.
    d[0] = s[0];
    d[1] = channels >= 3 ? s[1] : s[0];
    d[2] = channels >= 3 ? s[2] : s[0];
    d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
  }
  return t;
}

}  // namespace

Texture loadTexture(const std::filesystem::path& file, const std::string& name) {
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(file, ec);
  std::ifstream bytes(file, std::ios::binary);
  if (!ec && bytes) {
    refuseTruncatedPng(size, [&](uint64_t offset, uint8_t* out, size_t n) {
      return offset + n <= size && bytes.seekg(std::streamoff(offset)) && bytes.read(reinterpret_cast<char*>(out), std::streamsize(n));
    }, name);
  }
  OIIO::ImageSpec config = readConfig();
  auto in = OIIO::ImageInput::open(file.string(), &config);
  return readAll(in.get(), name);
}

Texture decodeTexture(const std::vector<uint8_t>& bytes, const std::string& extension, const std::string& name) {
  refuseTruncatedPng(bytes.size(), [&](uint64_t offset, uint8_t* out, size_t n) {
    if (offset + n > bytes.size()) return false;
    std::memcpy(out, bytes.data() + offset, n);
    return true;
  }, name);
  OIIO::ImageSpec config = readConfig();
  OIIO::Filesystem::IOMemReader memory(const_cast<uint8_t*>(bytes.data()), bytes.size());
  // OpenImageIO 2.4's open() takes the proxy from the config once a config is given.
  OIIO::Filesystem::IOProxy* proxy = &memory;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open("embedded" + extension, &config, &memory);
  return readAll(in.get(), name);
}

}  // namespace sb
