#include "shadowbench/image/channel_image.h"
#include "shadowbench/vocabulary/files.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sb {

float linearToSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {

uint8_t toByte(float encoded) { return static_cast<uint8_t>(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f)); }

// The PNG is encoded in memory and written by writeFileAtomically: OpenImageIO 2.4's PNG writer does
// not check its writes, and reported success on a full disk with the file cut short. Written this
// way a failure says why, and the file is either the old one or the whole new one.
void writePng(const std::filesystem::path& file, uint32_t width, uint32_t height, int channels, const uint8_t* data) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create("png");
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), channels, OIIO::TypeDesc::UINT8);
  if (!out || !out->set_ioproxy(&memory) || !out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, data) ||
      !out->close()) {
    throw std::runtime_error(file.string() + ": cannot write PNG: " + (out ? out->geterror() : OIIO::geterror()));
  }
  writeFileAtomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

void writePngGrey(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<float>& values) {
  std::vector<uint8_t> bytes(values.size());
  std::transform(values.begin(), values.end(), bytes.begin(), [](float v) { return toByte(linearToSrgb(v)); });
  writePng(file, width, height, 1, bytes.data());
}

void writePngRgb(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<float>& rgb) {
  std::vector<uint8_t> bytes(rgb.size());
  std::transform(rgb.begin(), rgb.end(), bytes.begin(), [](float v) { return toByte(linearToSrgb(v)); });
  writePng(file, width, height, 3, bytes.data());
}

void writePngRgb8(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb) {
  writePng(file, width, height, 3, rgb.data());
}

}  // namespace sb
