#pragma once
// Morton (Z-order) sorting of triangles and instances before an AS build. Lavapipe's BVH quality follows
// the order of the primitives it is given: an unsorted 100k-triangle scene traced about 150x slower
// (docs/decisions.md, "Lavapipe facts"). Centroids are scaled to a cube (the largest extent on every
// axis, not per axis) so the curve does not stretch along thin scenes.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace sb::vk {

// 30-bit Morton code of a point in [0, 1]^3 (10 bits per axis).
uint32_t mortonCode(glm::vec3 unit);

// The order that sorts the points by Morton code within their common bounding cube; stable, so equal
// codes keep their input order and the result is deterministic.
std::vector<uint32_t> mortonOrder(const std::vector<glm::vec3>& points);

// The triangle list with triangles in Morton order of their centroids (indices keep their vertices).
std::vector<uint32_t> mortonSortTriangles(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

}  // namespace sb::vk
