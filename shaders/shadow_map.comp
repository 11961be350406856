#version 460
// Shadow-map lookup: each pixel's surface projected into its light's view, and its visibility filtered
// from the depth map with percentage-closer soft shadows (PCSS, Fernando 2005): a blocker search over
// the region from which a blocker could hide part of the light, then percentage-closer filtering over
// the penumbra that the light's size and the mean blocker's distance give. docs/shadow-maps.md
// defines each step; host_device.h the views. One dispatch per light (PushConstants::light).
#extension GL_GOOGLE_include_directive : require
#define SB_WRITES_SHADOWMAP
#include "bindings.glsl"
#include "shading_position.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// Taps of the blocker search and of the filter: a Vogel spiral, turned per pixel.
const uint kSearchTaps = 16u;
const uint kFilterTaps = 32u;
// Neither kernel grows past this many texels of radius: beyond it a map's filter costs more than its
// shadow is worth, and the penumbra is clipped (the error the comparison then measures).
const float kMaxKernelTexels = 32.0;
const float kGoldenAngle = 2.39996323;

struct View {
  ShadowMapView v;
  uint index;
  uint res;
  bool ortho;
};

// Metres along the view's axis of a depth-buffer value: linear for an orthographic view, the
// perspective's reciprocal otherwise (depthScale the near plane, depthOffset the far one).
float metres(View w, float z) {
  if (w.ortho) return z * w.v.depthScale;
  float n = w.v.depthScale, f = w.v.depthOffset;
  return f * n / (f - z * (f - n));
}

float storedMetres(View w, ivec2 t) {
  t = clamp(t, ivec2(0), ivec2(int(w.res) - 1));
  return metres(w, shadowAtlas[w.index * w.res * w.res + uint(t.y) * w.res + uint(t.x)]);
}

// The lit share of the four texels around t (texel units), bilinearly weighted: a filtered comparison
// with the receiver at zr metres.
float litBilinear(View w, vec2 t, float zr) {
  vec2 b = t - 0.5;
  ivec2 i = ivec2(floor(b));
  vec2 f = b - vec2(i);
  float s00 = storedMetres(w, i) >= zr ? 1.0 : 0.0;
  float s10 = storedMetres(w, i + ivec2(1, 0)) >= zr ? 1.0 : 0.0;
  float s01 = storedMetres(w, i + ivec2(0, 1)) >= zr ? 1.0 : 0.0;
  float s11 = storedMetres(w, i + ivec2(1, 1)) >= zr ? 1.0 : 0.0;
  return mix(mix(s00, s10, f.x), mix(s01, s11, f.x), f.y);
}

vec2 vogel(uint i, uint n, float turn) {
  float r = sqrt((float(i) + 0.5) / float(n));
  float a = float(i) * kGoldenAngle + turn;
  return r * vec2(cos(a), sin(a));
}

// A point's texel coordinates in the view (x, y) and its depth in metres along the view's axis (z).
vec3 project(View w, vec3 rel) {
  vec4 clip = w.v.clipFromEyeRelative * vec4(rel, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  return vec3((ndc.xy * 0.5 + 0.5) * float(w.res), metres(w, ndc.z));
}

// Receiver-plane depth: how the receiver's depth changes per texel of the view across its own plane,
// so that a tap a few texels away is compared with the receiver's plane there, not with its depth at
// the centre (on a slope seen at a grazing angle the kernels' far taps would otherwise shadow the
// surface itself: PCSS's large kernels make that acne, not just the constant bias). Two steps along
// the surface, projected, give the 2x2 Jacobian from surface to texels; its inverse the gradient.
// Capped at `cap` metres per texel where the surface is edge-on to the light.
vec2 receiverGradient(View w, vec3 rel, vec3 n, vec3 here, float step, float cap) {
  vec3 helper = abs(n.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, n));
  vec3 v = cross(n, u);
  vec3 a = project(w, rel + u * step) - here;
  vec3 b = project(w, rel + v * step) - here;
  mat2 j = mat2(a.xy, b.xy);  // columns: texel steps of the two surface steps
  float det = determinant(j);
  if (abs(det) < 1e-8) return vec2(0.0);
  vec2 g = inverse(transpose(j)) * vec2(a.z, b.z);
  float len = length(g);
  return len > cap ? g * (cap / len) : g;
}

// The view of light `S` that holds a surface at p (eye-relative rel); false beyond the cascades' reach.
bool pickView(ShadowMapLight S, ShadowLight L, vec3 rel, vec3 p, out uint view) {
  view = S.firstView;
  if (S.kind == kShadowMapCascades) {
    float viewDepth = dot(rel, S.forward.xyz);
    if (viewDepth > S.maxDistance) return false;
    uint c = 0u;
    while (c + 1u < S.viewCount && viewDepth > S.cascadeFar[c]) ++c;
    view += c;
  } else if (S.kind == kShadowMapCube) {
    vec3 d = p - L.position;
    vec3 a = abs(d);
    uint face = a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0u : 1u) : a.y >= a.z ? (d.y > 0.0 ? 2u : 3u) : (d.z > 0.0 ? 4u : 5u);
    view += face;
  }
  return true;
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= frame.width || pixel.y >= frame.height) return;
  uint idx = pixel.y * frame.width + pixel.x;
  uint plane = pc.light * frame.width * frame.height + idx;
  vec4 nc = normals[idx];
  if (nc.w == 0.0) {  // no surface: V = 0 by definition, as the ray-traced buffer has it
    shadowmap[plane] = 0.0;
    return;
  }
  vec3 rel = shadingEyeRelative(pixel, idx);
  vec3 p = frame.eye.xyz + rel;
  vec3 n = nc.xyz;
  ShadowLight L = lights[pc.light];
  if (skipReason(L, p, n) != 0u) {  // faces away, out of range or outside the cone: unlit, as traced
    shadowmap[plane] = 0.0;
    return;
  }
  ShadowMapLight S = smLights[pc.light];
  uint viewIndex;
  if (!pickView(S, L, rel, p, viewIndex)) {  // beyond the shadow distance nothing casts
    shadowmap[plane] = 1.0;
    return;
  }
  View w = View(smViews[viewIndex], viewIndex, S.resolution, S.kind == kShadowMapCascades);
  vec3 here = project(w, rel);
  vec2 t = here.xy;
  float zr = here.z;
  // A texel's width at the receiver, in metres, sets the bias: constant texels plus texels that grow
  // with the slope the texel's footprint spans (tan of the angle to the light, capped where it explodes).
  vec3 toLight = L.type == kLightDirectional ? -L.direction : normalize(L.position - p);
  float cosT = clamp(dot(n, toLight), 1e-3, 1.0);
  float tanT = min(sqrt(1.0 - cosT * cosT) / cosT, 10.0);
  float texelMetres = w.ortho ? w.v.texelWorld : w.v.texelWorld * zr;
  float zt = zr - texelMetres * (S.depthBias + S.slopeBias * tanT);
  vec2 slope = receiverGradient(w, rel, n, here, texelMetres, 10.0 * texelMetres);
  // Kernel radii in texels from lateral sizes: metres over the texel for a directional light; for a
  // perspective view, tangents (lateral over depth) over the view's tangent per texel.
  float tangentPerTexel = w.v.tanHalfFov * 2.0 / float(w.res);
  float searchTexels;
  if (w.ortho) searchTexels = zr * S.lightSize / texelMetres;  // a blocker as far up as the map reaches
  else {
    float nearZ = w.v.depthScale;
    searchTexels = S.lightSize * (zr - nearZ) / (nearZ * zr) / tangentPerTexel;
  }
  searchTexels = clamp(searchTexels, 1.0, kMaxKernelTexels);
  // Interleaved gradient noise (Jimenez 2014): a fixed turn per pixel, so a still view is still.
  float turn = 6.2831853 * fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
  float blockerSum = 0.0;
  uint blockers = 0u;
  for (uint i = 0u; i < kSearchTaps; ++i) {
    vec2 o = vogel(i, kSearchTaps, turn) * searchTexels;
    float z = storedMetres(w, ivec2(floor(t + o)));
    if (z < zt + dot(slope, o)) {
      blockerSum += z;
      ++blockers;
    }
  }
  if (blockers == 0u) {
    shadowmap[plane] = 1.0;
    return;
  }
  float zb = blockerSum / float(blockers);
  float filterTexels;
  if (w.ortho) filterTexels = (zr - zb) * S.lightSize / texelMetres;
  else filterTexels = S.lightSize * (zr - zb) / (max(zb, 1e-6) * zr) / tangentPerTexel;
  filterTexels = clamp(filterTexels, 1.0, kMaxKernelTexels);
  float lit = 0.0;
  for (uint i = 0u; i < kFilterTaps; ++i) {
    vec2 o = vogel(i, kFilterTaps, turn) * filterTexels;
    lit += litBilinear(w, t + o, zt + dot(slope, o));
  }
  shadowmap[plane] = lit / float(kFilterTaps);
}
