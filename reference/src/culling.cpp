#include "culling.h"

#include <algorithm>
#include <cmath>

namespace sb::reference {

CullReason cullReason(const Light& light, const glm::dvec3& p, const glm::dvec3& n) {
  if (light.type == LightType::Directional) {
    // The sun's centre must be above p's horizon: the light comes from -direction.
    return glm::dot(n, -glm::dvec3(light.direction)) > 0.0 ? CullReason::Reached : CullReason::FacesAway;
  }
  const glm::dvec3 toLight = glm::dvec3(light.position) - p;
  const double distance = glm::length(toLight);
  if (glm::dot(n, toLight) <= 0.0) return CullReason::FacesAway;
  if (distance > light.range) return CullReason::OutOfRange;
  if (light.type == LightType::Spot || light.type == LightType::Rect) {
    const double halfAngle = glm::radians(static_cast<double>(light.type == LightType::Spot ? light.outerConeDeg : light.coneDeg));
    // The angle between the light's axis and the way from the light to p.
    const double cosAngle = glm::dot(-toLight / distance, glm::normalize(glm::dvec3(light.direction)));
    if (std::acos(std::clamp(cosAngle, -1.0, 1.0)) > halfAngle) return CullReason::OutsideCone;
  }
  return CullReason::Reached;
}

std::vector<float> cullChannel(const Light& light, const MatchedGBuffer& g) {
  std::vector<float> out(g.coverage.size(), 0.0f);
  for (size_t i = 0; i < out.size(); ++i) {
    if (g.coverage[i] == 0.0f) continue;
    out[i] = static_cast<float>(cullReason(light, glm::dvec3(g.position[i]), glm::dvec3(g.normal[i])));
  }
  return out;
}

}  // namespace sb::reference
