#pragma once
// Float images with named channels: the frame buffers the renderer and the reference write and the
// harness reads (multi-channel OpenEXR), and 8-bit PNG previews of them.
#include "shadowbench/vocabulary/names.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

struct ChannelImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<std::string> names;
  std::vector<std::vector<float>> channels;  // row-major, row 0 at the top, one per name

  ChannelImage() = default;
  ChannelImage(uint32_t w, uint32_t h) : width(w), height(h) {}

  size_t pixelCount() const { return static_cast<size_t>(width) * height; }
  // Adds a channel filled with `value` and returns it; a name already present is replaced. The
  // reference lasts until the next add(), which may move the channels (their data() stays put).
  std::vector<float>& add(const std::string& name, float value = 0.0f);
  const std::vector<float>* find(std::string_view name) const;
  // Throws std::out_of_range naming the channel when absent.
  const std::vector<float>& at(std::string_view name) const;
  std::vector<float>& at(std::string_view name);
};

// A vector per pixel as the vocabulary's three channels ("N.X", "N.Y", "N.Z"), and back; reading
// throws std::out_of_range naming a missing channel.
void addVectorChannels(ChannelImage& image, VectorChannel c, const std::vector<glm::vec3>& values);
std::vector<glm::vec3> vectorChannels(const ChannelImage& image, VectorChannel c);

// Writes every channel as 32-bit float, ZIP-compressed, through a temporary file renamed into place
// so a reader never sees half a file. Throws std::runtime_error naming the file on failure.
void writeExr(const std::filesystem::path& file, const ChannelImage& image);

// Reads every channel as float. Throws InputError (file, message) for a missing, truncated or
// corrupt file, and (file, header field, message) for one larger than any frame may be
// (vocabulary/limits.h), before its pixels are allocated.
ChannelImage readExr(const std::filesystem::path& file);

// 8-bit previews. Values are linear in [0, 1] (clamped) and written with the sRGB transfer function,
// as a person should see them. `rgb` holds width * height * 3 values.
void writePngGrey(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<float>& values);
void writePngRgb(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<float>& rgb);
// Already-encoded 8-bit RGB (heat maps whose colour map is defined in display values).
void writePngRgb8(const std::filesystem::path& file, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb);

// The sRGB transfer function for a linear value in [0, 1].
float linearToSrgb(float linear);

}  // namespace sb
