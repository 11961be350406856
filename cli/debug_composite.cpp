#include "debug_composite.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace sb::cli {

namespace {
constexpr float kAmbient = 0.15f;  // keeps shadowed surfaces readable
}

std::vector<float> debugComposite(const ChannelImage& frame, const std::vector<Light>& lights) {
  const size_t n = frame.pixelCount();
  std::vector<float> out(n, 0.0f);
  const std::vector<float>& coverage = frame.at(kCoverageChannel);
  const std::vector<glm::vec3> normal = vectorChannels(frame, VectorChannel::Normal);
  const std::vector<glm::vec3> position = vectorChannels(frame, VectorChannel::Position);
  std::vector<const std::vector<float>*> visibility;
  for (size_t i = 0; i < lights.size(); ++i) visibility.push_back(frame.find(channelName(LightChannel::Visibility, i)));
  const float share = lights.empty() ? 0.0f : (1.0f - kAmbient) / static_cast<float>(lights.size());
  for (size_t p = 0; p < n; ++p) {
    if (coverage[p] == 0.0f) continue;
    float c = kAmbient;
    for (size_t i = 0; i < lights.size(); ++i) {
      if (!visibility[i]) continue;
      const Light& l = lights[i];
      const glm::vec3 toLight = l.type == LightType::Directional ? -l.direction : glm::normalize(l.position - position[p]);
      c += share * (*visibility[i])[p] * std::max(0.0f, glm::dot(normal[p], toLight));
    }
    out[p] = std::clamp(c, 0.0f, 1.0f);
  }
  return out;
}

}  // namespace sb::cli
