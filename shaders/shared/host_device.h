// Bindings, push constants, payloads and GPU-side structs shared by the renderer's C++ and GLSL, so a
// binding number or a field offset means the same on both sides. std430 layout throughout; the C++ side
// checks every size. No bool (its size differs between the languages).
#ifndef SB_SHARED_HOST_DEVICE_H
#define SB_SHARED_HOST_DEVICE_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstdint>
namespace sb::shared {
using namespace glm;
using uint = uint32_t;
#define SB_CONST inline constexpr
#else
#define SB_CONST const
#endif

// One descriptor set (set 0) for the whole frame: every pass reads and writes named buffers through it,
// so a pass's declared inputs and outputs are binding numbers from this list.
SB_CONST uint kBindTlas = 0;        // accelerationStructureEXT
SB_CONST uint kBindFrame = 1;       // FrameUniforms
SB_CONST uint kBindLights = 2;      // ShadowLight[] (sampling.h)
SB_CONST uint kBindDepth = 3;       // float per pixel: depth-buffer value of the shading G-buffer
SB_CONST uint kBindNormal = 4;      // vec4 per pixel: world geometric normal facing the camera, coverage
SB_CONST uint kBindMotion = 5;      // vec4 per pixel: motion (pixels), ddx(depth), ddy(depth) (jittered pass)
SB_CONST uint kBindPosition = 6;    // vec4 per pixel: world position the shadow rays start from, coverage
SB_CONST uint kBindVisibility = 7;  // float per pixel per light
SB_CONST uint kBindHitT = 8;        // float per pixel per light
SB_CONST uint kBindRays = 9;        // float per pixel per light: rays (samples) taken
SB_CONST uint kBindPhase1 = 10;     // vec2 per pixel per light: phase-1 (V, hitT); V < 0 where no ray
SB_CONST uint kBindCounters = 11;   // uint[kCounterCount] per light
SB_CONST uint kBindMeshes = 12;     // GpuMesh[]
SB_CONST uint kBindIndices = 13;    // uint[]: every mesh's (Morton-sorted) triangles
SB_CONST uint kBindUvs = 14;        // vec2[]: per vertex
SB_CONST uint kBindMaterials = 15;  // GpuMaterial[]
SB_CONST uint kBindTextures = 16;   // GpuTexture[]
SB_CONST uint kBindTexels = 17;     // uint[]: RGBA8 texels, row 0 at the top
SB_CONST uint kBindInstances = 18;  // GpuInstance[] (raster)
SB_CONST uint kBindDenoiseScratch = 19;  // vec2 per pixel per light: the denoiser's pass along x, its radius
SB_CONST uint kBindDenoised = 20;   // float per pixel per light: denoised visibility
SB_CONST uint kBindShadowMapLights = 21;  // ShadowMapLight per light: its views, cascades and filter
SB_CONST uint kBindShadowMapViews = 22;   // ShadowMapView[]: every light's views, light by light
SB_CONST uint kBindShadowAtlas = 23;      // float[]: each view's depth map, resolution^2 each, view by view
SB_CONST uint kBindShadowMap = 24;        // float per pixel per light: shadow-mapped visibility
SB_CONST uint kBindHybrid = 25;           // float per pixel per light: the rays and the maps blended by view depth
SB_CONST uint kBindingCount = 26;

// Counters per light, in this order (skip reasons as sampling.h's skipReason numbers them).
SB_CONST uint kCounterRaysTraced = 0u;
SB_CONST uint kCounterSkipFacesAway = 1u;
SB_CONST uint kCounterSkipOutOfRange = 2u;
SB_CONST uint kCounterSkipOutsideCone = 3u;
SB_CONST uint kCounterSamplesBelowHorizon = 4u;
SB_CONST uint kCounterRaysRetraced = 5u;  // debug.retrace's extra traces, not in kCounterRaysTraced
SB_CONST uint kCounterCount = 8u;  // room to grow without changing the stride

SB_CONST uint kDepthJittered = 0u;
SB_CONST uint kDepthUnjittered = 1u;
SB_CONST uint kDepthReconstructed = 2u;

// Hit group index by material kind: the instance's sbtRecordOffset (MaterialKind order).
SB_CONST uint kHitGroupOpaque = 0u;
SB_CONST uint kHitGroupAlphaTested = 1u;
SB_CONST uint kHitGroupTranslucent = 2u;

SB_CONST uint kMaterialOpaque = 0u;
SB_CONST uint kMaterialAlphaTested = 1u;
SB_CONST uint kMaterialTranslucent = 2u;

// How a light's shadow map is laid out (ShadowMapLight::kind).
SB_CONST uint kShadowMapCascades = 0u;    // directional: orthographic cascades split along the view depth
SB_CONST uint kShadowMapPerspective = 1u; // spot, rect: one perspective map along the light's axis
SB_CONST uint kShadowMapCube = 2u;        // point: six 90-degree perspective faces, +x -x +y -y +z -z

// Which camera a raster pass draws with (PushConstants::camera).
SB_CONST uint kCameraJittered = 0u;
SB_CONST uint kCameraUnjittered = 1u;

// The cameras are camera-relative: they map (world - eye), not world, so no matrix holds a translation
// as large as the scene's coordinates. With a scene 1e4 m from the origin a clip-from-world matrix in
// float cancels 1e4-sized terms to get a depth, and its inverse rebuilt positions from depth with
// errors of 0.2 m, far beyond any normal offset (docs/architecture.md, "Positions far from the origin").
struct FrameUniforms {
  mat4 clipFromEyeRelative[2];     // [kCameraJittered], [kCameraUnjittered]: clip from world - eye
  mat4 prevClipFromEyeRelative;    // last frame's unjittered camera, from world - prevEye (motion vectors)
  mat4 eyeRelativeFromClipShading; // world - eye from the clip space of the camera the shading depth came from
  vec4 eye;                        // xyz: camera position (normals are turned to face it)
  vec4 prevEye;                    // xyz: last frame's camera position
  vec2 jitterPixels;            // this frame's subpixel offset (reconstructed depth undoes it)
  vec2 size;                    // width, height in pixels
  uint width;
  uint height;
  uint depthMode;               // kDepth*
  uint frameIndex;
  uint tileSize;
  uint raysPerPixel;
  uint seedFrameIndex;
  uint seedBase;
  float normalOffset;
  uint alphaTest;               // debug.alphaTest
  float translucentLayerWeight; // debug.translucentLayerWeight
  uint adaptiveIncludeCenter;
  float visibilityThreshold;
  float hitTThreshold;
  uint adaptivePhase2Never;
  uint lightCount;
  float pixelSpread;            // a pixel's width at 1 m from the eye: 2 tan(fov_y / 2) / height
  uint denoiseRadius;           // renderer.denoiser: the kernel radius's cap, pixels
  uint denoiseEdgeStopping;
  float denoiseDepthSigma;
  float denoiseNormalSigma;
  float retrace;                // debug.retrace: extra traces of each phase-1 ray, on average
  uint pad1, pad2;              // to a multiple of 16 bytes, as std430 rounds the struct
};

// One shadow-map view: the camera a depth map is drawn with and read back through. Depth is stored as
// the depth-buffer value; `depthScale` and `depthOffset` turn it into metres along the view's axis
// (orthographic: z * depthScale + depthOffset; perspective: the usual reciprocal, near and far below).
struct ShadowMapView {
  mat4 clipFromEyeRelative;  // light clip from world - eye, as the cameras are (see above)
  float depthScale;          // orthographic: metres per unit of depth; perspective: the near plane
  float depthOffset;         // orthographic: metres at depth 0; perspective: the far plane
  float texelWorld;          // orthographic: a texel's width in metres; perspective: per metre of depth
  float tanHalfFov;          // perspective: tan(fov / 2); 0 orthographic
};

// A light's shadow map: which views hold it and how it is filtered (docs/shadow-maps.md).
struct ShadowMapLight {
  vec4 cascadeFar;     // cascades: each cascade's far end, metres of view depth along `forward`
  vec4 forward;        // xyz, the camera's unit view direction: which cascade a pixel reads, the hybrid's view depth
  uint firstView;      // into ShadowMapView[] and the atlas
  uint viewCount;
  uint kind;           // kShadowMap*
  uint resolution;     // texels along each side of each view
  float lightSize;     // cascades: tan(angular diameter / 2); others: the emitter's radius, metres
  float depthBias;     // texels
  float slopeBias;     // texels per unit of tan(angle between normal and light)
  float maxDistance;   // cascades: beyond this view depth nothing is shadowed (V 1)
  // The hybrid: rays up to rayTracedDistance of view depth, the maps beyond rayTracedDistance +
  // blendWidth, linearly between (a step at rayTracedDistance when blendWidth is 0).
  float rayTracedDistance;
  float blendWidth;
  uint blends;         // 1: the hybrid blends this light (0: its `hybrid` plane is its rays)
  float pad0;
};

struct PushConstants {
  uint instance;  // raster: index into GpuInstance[]
  uint light;     // shadows: index into ShadowLight[] and the per-light output planes
  uint camera;    // raster: kCamera*; denoise: the pass (0 along x, 1 along y)
  uint pad0;
};

struct GpuInstance {
  mat4 worldFromObject;
  mat4 prevWorldFromObject;
  uint mesh;
  uint material;
  uint pad0;
  uint pad1;
};

struct GpuMesh {
  uint firstIndex;    // into kBindIndices
  uint vertexOffset;  // added to each index, into kBindUvs (and the position buffer)
  uint material;
  uint pad0;
};

struct GpuMaterial {
  vec4 baseColorFactor;
  float alphaCutoff;
  int texture;  // index into GpuTexture[], -1 for none
  uint kind;    // kMaterial*
  uint pad0;
};

struct GpuTexture {
  uint offset;  // first texel in kBindTexels
  int width;
  int height;
  uint pad0;
};

// A translucent pane is one surface, one layer (docs/definitions.md, "Visibility, defined"), but a
// ray through an edge that two of its triangles share hits both, at the same distance:
// NO_DUPLICATE_ANY_HIT stops a primitive counting twice, not two primitives. So the payload remembers
// the layers it has counted (instance and distance), and a hit on the same instance within
// kSameSurface (relative) of a counted layer's distance is that layer again; the reference's filter
// applies the same rule (its kSameSurface).
SB_CONST float kSameSurface = 1e-5f;
// Three layers of 1/3 end the ray, so three slots cover the talk's rule; one spare for a debug layer
// weight that takes more (beyond the slots, layers are counted without the check).
SB_CONST uint kLayerSlots = 4u;

// The shadow ray's payload: the talk's (visibility, hitT), and the translucent layers counted so far.
struct ShadowPayload {
  float visibility;  // 1 unblocked; translucent layers lower it; opaque hits set 0
  float hitT;        // distance to the hit the anyhit accepted; kNoBlocker when none
  uint layerCount;   // translucent layers counted
  uint pad0;
  uint layerInstance[kLayerSlots];  // gl_InstanceID of each counted layer
  float layerT[kLayerSlots];        // its distance along the ray
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 4 * 64 + 2 * 16 + 16 + 24 * 4, "FrameUniforms must match std430");
static_assert(sizeof(ShadowMapView) == 80, "ShadowMapView must match std430");
static_assert(sizeof(ShadowMapLight) == 80, "ShadowMapLight must match std430");
static_assert(sizeof(PushConstants) == 16, "PushConstants must match std430");
static_assert(sizeof(GpuInstance) == 144, "GpuInstance must match std430");
static_assert(sizeof(GpuMesh) == 16, "GpuMesh must match std430");
static_assert(sizeof(GpuMaterial) == 32, "GpuMaterial must match std430");
static_assert(sizeof(GpuTexture) == 16, "GpuTexture must match std430");
static_assert(sizeof(ShadowPayload) == 16 + 8 * kLayerSlots, "ShadowPayload must match its GLSL layout");
}  // namespace sb::shared
#endif
#undef SB_CONST

#endif  // SB_SHARED_HOST_DEVICE_H
