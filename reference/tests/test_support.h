#pragma once
// Scenarios built in C++ for the reference's tests, and the closed forms they are checked against.
#include "shadowbench/reference/reference.h"
#include "shadowbench/scene/procedural.h"
#include "shadowbench/scene/scenario.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sb::reference::test {

inline GeometrySpec procedural(const std::string& name, const ProceduralParams& overrides = {}) {
  const GeneratorInfo* info = findGenerator(name);
  if (!info) throw std::invalid_argument("no generator " + name);
  GeometrySpec g;
  g.procedural = name;
  g.params = defaultParams(*info);
  for (const auto& [key, value] : overrides) {
    if (!g.params.contains(key)) throw std::invalid_argument(name + " has no parameter " + key);
    g.params[key] = value;
  }
  return g;
}

// A still camera looking straight down at (x, 0, z) from `height`, image x along world +x, image y
// along world +z.
inline CameraTrack topDownCamera(float x, float z, float height, float fovYDeg) {
  CameraTrack track;
  track.keys.push_back({0.0, CameraPose{{x, height, z}, {x, 0.0f, z}, {0.0f, 0.0f, -1.0f}, fovYDeg}});
  return track;
}

// A still camera at `eye` looking at `target`, world +y up.
inline CameraTrack cameraAt(glm::vec3 eye, glm::vec3 target, float fovYDeg) {
  CameraTrack track;
  track.keys.push_back({0.0, CameraPose{eye, target, {0.0f, 1.0f, 0.0f}, fovYDeg}});
  return track;
}

inline Scenario scenarioWith(std::vector<GeometrySpec> geometry, std::vector<Light> lights, CameraTrack camera,
                             uint32_t width, uint32_t height, uint32_t samples) {
  Scenario s;
  s.name = "test";
  s.width = width;
  s.height = height;
  s.frames = 1;
  s.camera = std::move(camera);
  for (const Light& l : lights) s.lights.push_back(LightTrack{l, {}});
  s.geometry = std::move(geometry);
  s.reference.samplesPerPixel = samples;
  return s;
}

inline Light directional(glm::vec3 direction, float angularDiameterDeg) {
  Light l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(direction);
  l.angularDiameterDeg = angularDiameterDeg;
  return l;
}

inline Light sphere(glm::vec3 position, float radius) {
  Light l;
  l.type = LightType::Point;
  l.position = position;
  l.radius = radius;
  l.range = 100.0f;
  return l;
}

// A spot light: a sphere of `radius` lighting the cone of half-angle outerConeDeg around `axis`.
inline Light spot(glm::vec3 position, glm::vec3 axis, float outerConeDeg, float radius) {
  Light l = sphere(position, radius);
  l.type = LightType::Spot;
  l.direction = glm::normalize(axis);
  l.innerConeDeg = outerConeDeg / 2.0f;
  l.outerConeDeg = outerConeDeg;
  return l;
}

inline Light rect(glm::vec3 position, glm::vec3 direction, glm::vec3 up, glm::vec2 size) {
  Light l;
  l.type = LightType::Rect;
  l.position = position;
  l.direction = glm::normalize(direction);
  l.up = up;
  l.size = size;
  l.coneDeg = 90.0f;
  l.range = 100.0f;
  return l;
}

// The fraction of a cone of directions (unit axis `a`, half-angle `alpha`, uniform in solid angle)
// on the side dot(w, m) > 0 of the plane through the origin with unit normal m. The plane cuts the
// cap at angular distance beta = asin(dot(a, m)) from the axis; the cut-off segment of a cap of
// half-angle alpha at distance beta has area 2 (acos(sin beta / sin alpha) - cos alpha acos(tan beta /
// tan alpha)), of the cap's 2 pi (1 - cos alpha).
inline double coneFractionAbovePlane(glm::dvec3 a, double alpha, glm::dvec3 m) {
  const double beta = std::asin(std::clamp(glm::dot(a, m), -1.0, 1.0));
  if (beta >= alpha) return 1.0;
  if (beta <= -alpha) return 0.0;
  const double b = std::fabs(beta);
  const double segment = 2.0 * (std::acos(std::sin(b) / std::sin(alpha)) - std::cos(alpha) * std::acos(std::tan(b) / std::tan(alpha)));
  const double cap = 2.0 * M_PI * (1.0 - std::cos(alpha));
  return beta >= 0.0 ? 1.0 - segment / cap : segment / cap;
}

// What a plane through a cone's apex leaves of it: the share on its side dot(w, m) > 0, and the angle
// (radians) by which the cone clears the plane, 0 where the plane cuts it (a penumbra).
struct ConeCut {
  double v;
  double margin;
};

inline ConeCut coneCut(glm::dvec3 a, double alpha, glm::dvec3 m) {
  const double beta = std::asin(std::clamp(glm::dot(a, m), -1.0, 1.0));
  return {coneFractionAbovePlane(a, alpha, m), std::fabs(beta) > alpha ? std::fabs(beta) - alpha : 0.0};
}

// straight_edge_blocker: the half-plane y = h, x <= e seen from a ground point p (y = 0) hides the
// directions w with h w.x - (e - p.x) w.y <= 0 (those that cross y = h at x <= e). The unit normal of
// the plane through p and the edge, pointing to the visible side:
inline glm::dvec3 edgePlaneNormal(glm::dvec3 p, double edgeX, double height) {
  return glm::normalize(glm::dvec3(height - p.y, -(edgeX - p.x), 0.0));
}

// The sampling error bound of a mean of n samples of values in [0, 1] with expectation v: five
// standard deviations of the independent-sample estimate (stratified samples do better), plus 1/n so a
// value at 0 or 1 may miss by a sample.
inline double sampleBound(double v, uint32_t n) { return 5.0 * std::sqrt(v * (1.0 - v) / n) + 1.0 / n; }

}  // namespace sb::reference::test
