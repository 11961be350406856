#include "shadowbench/scene/math.h"

#include <glm/gtc/matrix_transform.hpp>

namespace sb {

Bounds Bounds::transformed(const glm::mat4& m) const {
  Bounds out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) out.extend(glm::vec3(m * glm::vec4(corner(i), 1.0f)));
  return out;
}

glm::mat4 Transform::matrix() const {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::mat4(1.0f), scale);
}

Transform Transform::lerp(const Transform& a, const Transform& b, float s) {
  return {glm::mix(a.translation, b.translation, s), glm::slerp(a.rotation, b.rotation, s),
          glm::mix(a.scale, b.scale, s)};
}

}  // namespace sb
