#pragma once
// Vector math for the scene model. glm is used because its types and functions spell the same as
// GLSL's, so the sampling code shared with the shaders (shaders/shared/) compiles on both sides.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <limits>

namespace sb {

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds& b) {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
  // Corner i of 8: bit 0 picks hi.x, bit 1 hi.y, bit 2 hi.z.
  glm::vec3 corner(int i) const { return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z}; }
  Bounds transformed(const glm::mat4& m) const;
};

// Translation, then rotation, then scale, as glTF composes a node's TRS.
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};

  glm::mat4 matrix() const;
  // Linear in translation and scale, slerp in rotation.
  static Transform lerp(const Transform& a, const Transform& b, float s);
  bool operator==(const Transform&) const = default;
};

}  // namespace sb
