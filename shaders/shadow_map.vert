#version 460
// Shadow-map depth, vertex stage: object -> world -> the view's light clip, camera-relative as the
// G-buffer is (world - eye through a matrix with no large translation), so a scene far from the origin
// keeps its depth precision. The view is PushConstants::camera, an index into ShadowMapView[].
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"

layout(std430, set = 0, binding = kBindInstances) readonly buffer InstanceBlock { GpuInstance instances[]; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 0) out vec2 outUv;
layout(location = 1) flat out uint outMaterial;

void main() {
  GpuInstance inst = instances[pc.instance];
  vec4 world = inst.worldFromObject * vec4(inPosition, 1.0);
  gl_Position = smViews[pc.camera].clipFromEyeRelative * vec4(world.xyz - frame.eye.xyz, 1.0);
  outUv = inUv;
  outMaterial = inst.material;
}
