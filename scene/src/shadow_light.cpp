#include "shadowbench/scene/shadow_light.h"

#include <cmath>

namespace sb {

uint32_t shadowLightType(LightType type) {
  switch (type) {
    case LightType::Directional: return shared::kLightDirectional;
    case LightType::Spot: return shared::kLightSpot;
    case LightType::Point: return shared::kLightPoint;
    case LightType::Rect: return shared::kLightRect;
  }
  return shared::kLightDirectional;
}

shared::ShadowLight toShadowLight(const Light& l) {
  shared::ShadowLight s{};
  s.type = shadowLightType(l.type);
  s.position = l.position;
  s.range = l.range;
  s.direction = l.direction;
  s.radius = l.radius;
  switch (l.type) {
    case LightType::Directional: {
      double half = glm::radians(static_cast<double>(l.angularDiameterDeg)) / 2.0;
      s.oneMinusCosHalfAngle = static_cast<float>(2.0 * std::sin(half / 2.0) * std::sin(half / 2.0));
      s.range = shared::kRayInfinity;
      break;
    }
    case LightType::Spot:
      s.cosCone = std::cos(glm::radians(l.outerConeDeg));
      break;
    case LightType::Point:
      s.cosCone = -1.0f;
      break;
    case LightType::Rect:
      s.cosCone = std::cos(glm::radians(l.coneDeg));
      s.up = l.up;
      s.right = glm::normalize(glm::cross(l.up, l.direction));
      s.size = l.size;
      break;
  }
  return s;
}

}  // namespace sb
