#pragma once
// A scene light in the form the shared sampling code (shaders/shared/sampling.h) reads.
#include "shadowbench/scene/light.h"
#include "shared/sampling.h"

namespace sb {

shared::ShadowLight toShadowLight(const Light& light);
// shared::kLight* of a light type: ShadowLight::type, and which raygen the renderer traces it with.
uint32_t shadowLightType(LightType type);

}  // namespace sb
