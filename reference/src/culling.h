#pragma once
// Why a light casts no ray at a pixel, worked out by the reference on its own: the renderer's raygen
// classifies skipped pixels with shared::skipReason, and a comparison with the same function would
// agree with any bug in it. This one reads the scene's light (degrees, the suite's own units) in
// double precision and shares no code with the shaders; the harness compares the shares of pixels
// each side skipped for each reason (culled_share_difference, docs/metrics.md).
#include "shadowbench/reference/reference.h"
#include "shadowbench/scene/light.h"

#include <cstdint>
#include <vector>

namespace sb::reference {

// The renderer's counter order: 0 the light reaches p (or there is no surface), 1 p faces away from
// the light, 2 p is beyond its range, 3 p is outside its cone. The first that applies is the reason.
enum class CullReason : uint8_t { Reached = 0, FacesAway = 1, OutOfRange = 2, OutsideCone = 3 };

CullReason cullReason(const Light& light, const glm::dvec3& p, const glm::dvec3& n);

// One reason a pixel, as a float channel (0 to 3); 0 where coverage is 0.
std::vector<float> cullChannel(const Light& light, const MatchedGBuffer& g);

}  // namespace sb::reference
