#include "shadowbench/image/channel_image.h"

#include <algorithm>
#include <stdexcept>

namespace sb {

std::vector<float>& ChannelImage::add(const std::string& name, float value) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) {
    auto& c = channels[static_cast<size_t>(it - names.begin())];
    c.assign(pixelCount(), value);
    return c;
  }
  names.push_back(name);
  channels.emplace_back(pixelCount(), value);
  return channels.back();
}

const std::vector<float>* ChannelImage::find(std::string_view name) const {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? nullptr : &channels[static_cast<size_t>(it - names.begin())];
}

const std::vector<float>& ChannelImage::at(std::string_view name) const {
  const std::vector<float>* c = find(name);
  if (!c) throw std::out_of_range("the image has no channel \"" + std::string(name) + "\"");
  return *c;
}

std::vector<float>& ChannelImage::at(std::string_view name) {
  return const_cast<std::vector<float>&>(static_cast<const ChannelImage&>(*this).at(name));
}

void addVectorChannels(ChannelImage& image, VectorChannel c, const std::vector<glm::vec3>& values) {
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float>& out = image.add(channelName(c, axis));
    for (size_t p = 0; p < values.size(); ++p) out[p] = values[p][axis];
  }
}

std::vector<glm::vec3> vectorChannels(const ChannelImage& image, VectorChannel c) {
  const std::vector<float>* axes[3];
  for (int axis = 0; axis < 3; ++axis) axes[axis] = &image.at(channelName(c, axis));
  std::vector<glm::vec3> out(image.pixelCount());
  for (size_t p = 0; p < out.size(); ++p) out[p] = {(*axes[0])[p], (*axes[1])[p], (*axes[2])[p]};
  return out;
}

}  // namespace sb
