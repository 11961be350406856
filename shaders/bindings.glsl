// The frame's descriptor set as GLSL sees it (host_device.h numbers the bindings). Every shader includes
// this one list, so a buffer has one name and one type everywhere; unused declarations cost nothing.
#ifndef SB_BINDINGS_GLSL
#define SB_BINDINGS_GLSL
#include "host_device.h"
#include "sampling.h"
#include "ray_origin.h"

layout(std430, set = 0, binding = kBindFrame) readonly buffer FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = kBindMeshes) readonly buffer MeshBlock { GpuMesh meshes[]; };
layout(std430, set = 0, binding = kBindIndices) readonly buffer IndexBlock { uint indices[]; };
layout(std430, set = 0, binding = kBindUvs) readonly buffer UvBlock { vec2 uvs[]; };
layout(std430, set = 0, binding = kBindMaterials) readonly buffer MaterialBlock { GpuMaterial materials[]; };
layout(std430, set = 0, binding = kBindTextures) readonly buffer TextureBlock { GpuTexture textures[]; };
layout(std430, set = 0, binding = kBindTexels) readonly buffer TexelBlock { uint texels[]; };
layout(push_constant) uniform PushBlock { PushConstants pc; };

// The passes' buffers. Each is writable only in the pass that writes it (the shader defines
// SB_WRITES_SHADOWS, SB_WRITES_DENOISED, SB_WRITES_SHADOWMAP or SB_WRITES_HYBRID before including this file) and readonly everywhere else:
// the vertex stage may not even declare a writable storage buffer without vertexPipelineStoresAndAtomics.
// The TLAS is declared in shadow_common.glsl, since only the ray-tracing shaders enable its type.
#ifdef SB_WRITES_SHADOWS
#define SB_SHADOW_OUT
#else
#define SB_SHADOW_OUT readonly
#endif
#ifdef SB_WRITES_DENOISED
#define SB_DENOISE_OUT
#else
#define SB_DENOISE_OUT readonly
#endif
#ifdef SB_WRITES_SHADOWMAP
#define SB_SHADOWMAP_OUT
#else
#define SB_SHADOWMAP_OUT readonly
#endif
#ifdef SB_WRITES_HYBRID
#define SB_HYBRID_OUT
#else
#define SB_HYBRID_OUT readonly
#endif
layout(std430, set = 0, binding = kBindLights) readonly buffer LightBlock { ShadowLight lights[]; };
layout(std430, set = 0, binding = kBindDepth) readonly buffer DepthBlock { float depth[]; };
layout(std430, set = 0, binding = kBindNormal) readonly buffer NormalBlock { vec4 normals[]; };
layout(std430, set = 0, binding = kBindMotion) readonly buffer MotionBlock { vec4 motion[]; };
layout(std430, set = 0, binding = kBindPosition) SB_SHADOW_OUT buffer PositionBlock { vec4 positions[]; };
layout(std430, set = 0, binding = kBindVisibility) SB_SHADOW_OUT buffer VisibilityBlock { float visibility[]; };
layout(std430, set = 0, binding = kBindHitT) SB_SHADOW_OUT buffer HitTBlock { float hitT[]; };
layout(std430, set = 0, binding = kBindRays) SB_SHADOW_OUT buffer RaysBlock { float rays[]; };
layout(std430, set = 0, binding = kBindPhase1) SB_SHADOW_OUT buffer Phase1Block { vec2 phase1[]; };
layout(std430, set = 0, binding = kBindCounters) SB_SHADOW_OUT buffer CounterBlock { uint counters[]; };
layout(std430, set = 0, binding = kBindDenoiseScratch) SB_DENOISE_OUT buffer ScratchBlock { vec2 scratch[]; };  // (V along x, radius)
layout(std430, set = 0, binding = kBindDenoised) SB_DENOISE_OUT buffer DenoisedBlock { float denoised[]; };
layout(std430, set = 0, binding = kBindShadowMapLights) readonly buffer ShadowMapLightBlock { ShadowMapLight smLights[]; };
layout(std430, set = 0, binding = kBindShadowMapViews) readonly buffer ShadowMapViewBlock { ShadowMapView smViews[]; };
layout(std430, set = 0, binding = kBindShadowAtlas) readonly buffer ShadowAtlasBlock { float shadowAtlas[]; };  // depth per texel
layout(std430, set = 0, binding = kBindShadowMap) SB_SHADOWMAP_OUT buffer ShadowMapBlock { float shadowmap[]; };
layout(std430, set = 0, binding = kBindHybrid) SB_HYBRID_OUT buffer HybridBlock { float hybrid[]; };
#endif
