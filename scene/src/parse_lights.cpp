// The `lights` array of a scenario: the talk's four light types, each optionally keyframed.
#include "shadowbench/scene/suite_keys.h"
#include "suite_parse_internal.h"

namespace sb::detail {

namespace {

constexpr double kMaxDistance = 1e7;
constexpr EnumName<LightType> kLightTypes[] = {
    {"directional", LightType::Directional}, {"spot", LightType::Spot}, {"point", LightType::Point}, {"rect", LightType::Rect}};

std::string_view nameOf(LightType t) {
  for (const auto& e : kLightTypes)
    if (e.value == t) return e.name;
  return "?";
}

void parseFields(ParseContext& c, const Node& n, Light& l) {
  Reader& r = c.r;
  switch (l.type) {
    case LightType::Directional:
      r.object(n, suiteKeys("light.directional"));
      l.direction = r.direction(n, "direction", l.direction, true);
      // The sun is 0.53 degrees; beyond 30 the cone sampling stops meaning "a distant light".
      l.angularDiameterDeg = static_cast<float>(r.number(n, "angular_diameter_deg", 0.0, 0.0, 30.0));
      break;
    case LightType::Spot: {
      r.object(n, suiteKeys("light.spot"));
      l.position = r.vec3(n, "position", l.position, true);
      l.direction = r.direction(n, "direction", l.direction, true);
      double outer = r.number(n, "outer_cone_deg", 45.0, 0.1, 89.9);
      double inner = r.number(n, "inner_cone_deg", outer, 0.0, 89.9);
      if (inner > outer) r.error(n.child("inner_cone_deg"), "inner_cone_deg must not exceed outer_cone_deg");
      l.outerConeDeg = static_cast<float>(outer);
      l.innerConeDeg = static_cast<float>(std::min(inner, outer));
      l.radius = static_cast<float>(r.number(n, "radius", 0.0, 0.0, kMaxDistance));
      l.range = static_cast<float>(r.number(n, "range", 100.0, 1e-3, kMaxDistance));
      break;
    }
    case LightType::Point:
      r.object(n, suiteKeys("light.point"));
      l.position = r.vec3(n, "position", l.position, true);
      l.radius = static_cast<float>(r.number(n, "radius", 0.0, 0.0, kMaxDistance));
      l.range = static_cast<float>(r.number(n, "range", 100.0, 1e-3, kMaxDistance));
      break;
    case LightType::Rect: {
      r.object(n, suiteKeys("light.rect"));
      l.position = r.vec3(n, "position", l.position, true);
      l.direction = r.direction(n, "direction", l.direction, true);
      l.up = r.direction(n, "up", glm::vec3(0, 0, 1), false);
      if (std::abs(glm::dot(l.up, l.direction)) > 0.999f) {
        r.error(n.has("up") ? n.child("up").path() : childPath(n.path(), "up"),
                "up must not be parallel to direction (give an up vector across the rectangle)");
      }
      l.up = orthogonalTo(l.up, l.direction);
      Node size = n.child("size");
      if (size.missing()) {
        r.error(childPath(n.path(), "size"), "missing required [width, height]");
      } else {
        std::vector<double> s = r.numbers(size, 2, 2, 1e-4, kMaxDistance);
        if (s.size() == 2) l.size = {static_cast<float>(s[0]), static_cast<float>(s[1])};
      }
      l.coneDeg = static_cast<float>(r.number(n, "cone_deg", 90.0, 0.1, 90.0));
      l.range = static_cast<float>(r.number(n, "range", 100.0, 1e-3, kMaxDistance));
      break;
    }
  }
  if ((l.type == LightType::Spot || l.type == LightType::Point) && l.radius >= l.range) {
    r.error(n.has("radius") ? n.child("radius").path() : childPath(n.path(), "radius"), "radius must be smaller than range");
  }
}

void parseKeyframes(ParseContext& c, const Node& n, LightTrack& track) {
  Node keys = n.child("keyframes");
  if (keys.missing() || !c.r.array(keys, 2, 10000)) return;
  bool positional = track.base.type != LightType::Directional;
  bool directed = track.base.type != LightType::Point;
  const std::string keyframeKind = "light." + std::string(nameOf(track.base.type)) + ".keyframes";
  double lastT = -1e300;
  for (size_t i = 0; i < keys.value().size(); ++i) {
    Node k = keys.element(i);
    c.r.object(k, suiteKeys(keyframeKind));
    if (!k.isObject()) continue;
    LightKey key{c.r.number(k, "t", 0.0, 0.0, 1e6, true), track.base};
    if (key.t <= lastT && i > 0) c.r.error(k.child("t"), "keyframe times must increase");
    lastT = key.t;
    if (positional) key.light.position = c.r.vec3(k, "position", track.base.position);
    if (directed) key.light.direction = c.r.direction(k, "direction", track.base.direction);
    track.keys.push_back(key);
  }
}

}  // namespace

std::vector<LightTrack> parseLights(ParseContext& c, const Node& n) {
  std::vector<LightTrack> out;
  if (n.missing()) {
    return out;
  }
  constexpr size_t kMaxLights = 16;
  if (!c.r.array(n, 1, kMaxLights)) return out;
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node ln = n.element(i);
    if (!ln.isObject()) {
      c.r.error(ln, "expected a light object, got " + describe(ln.value()));
      continue;
    }
    if (!ln.has("type")) {
      c.r.error(childPath(ln.path(), "type"), "missing required light type (directional, spot, point or rect)");
      continue;
    }
    LightTrack track;
    size_t before = c.r.diagnostics().items().size();
    track.base.type = c.r.enumeration(ln, "type", LightType::Directional, kLightTypes);
    if (c.r.diagnostics().items().size() != before) continue;
    parseFields(c, ln, track.base);
    parseKeyframes(c, ln, track);
    out.push_back(std::move(track));
  }
  return out;
}

}  // namespace sb::detail
