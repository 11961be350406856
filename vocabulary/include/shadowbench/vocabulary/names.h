#pragma once
// The closed sets of names that cross module boundaries: EXR channels, the buffers a gate reads,
// regions, render passes, verdicts. Each is an enum with its spelling in one table (names.cpp), so
// the suite parser, the renderer, the reference, the harness and the reports cannot disagree.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

// A name and the value it spells, for the tables below and the suite parser's enumerations.
template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

// ---- Buffers a gate, a curve or a preview reads (docs/metrics.md, "Buffers").
// Raytraced: the rays' own V where the hybrid blends them with the shadow maps into `visibility`.
enum class BufferName : uint8_t { Visibility, Denoised, Final, Accumulated, Shadowmap, Raytraced };
const std::vector<EnumName<BufferName>>& bufferNames();
std::string_view toString(BufferName v);

// ---- Regions of the reference's image that a metric is pooled over.
// BeforeBlend, Blend, AfterBlend: view depths nearer than, inside and beyond the hybrid's blend band
// (renderer.shadow_maps.ray_traced_distance); only scenarios with the hybrid have them.
// Contact: shadowed pixels whose nearest blocker (the reference's hitT) is close, where a caster meets
// its receiver.
enum class Region : uint8_t { All, Lit, Umbra, Penumbra, DepthEdge, Contact, BeforeBlend, Blend, AfterBlend };
const std::vector<EnumName<Region>>& regionNames();
std::string_view toString(Region v);

// ---- EXR channels of a frame. Per-light channels are "<prefix>.<light>", vector channels
// "<prefix>.X|Y|Z".
// Culled: the reference's reason a light casts no ray at a pixel (reference/src/culling.h).
enum class LightChannel : uint8_t { Visibility, StdError, HitT, Rays, Denoised, Culled, Shadowmap, Raytraced };
std::string channelName(LightChannel c, size_t light);
enum class VectorChannel : uint8_t { Normal, Position, Motion };
std::string channelName(VectorChannel c, int axis);  // axis 0..2 (motion has X and Y only)
inline constexpr std::string_view kCoverageChannel = "coverage";
inline constexpr std::string_view kDepthChannel = "depth";

// The renderer's channel that holds a buffer, or none where a buffer is not one frame's channel
// (accumulated is a mean over frames; final has no writer yet).
std::optional<LightChannel> bufferChannel(BufferName b);

// ---- Render passes, in the order a frame runs them; their names key timings, cost gates and delays.
enum class Pass : uint8_t {
  VertexTransform,
  Blas,
  Tlas,
  Gbuffer,
  GbufferUnjittered,
  ShadowMaps,
  Shadows,
  Adaptive,
  Denoise,
  Hybrid,
  Composite,
};
const std::vector<EnumName<Pass>>& passTable();
std::string_view toString(Pass p);
std::optional<Pass> findPass(std::string_view name);
const std::vector<std::string_view>& passNames();
// Why no frame is ever timed as `p` (a pass still to come, or work timed under another name); empty
// for the passes the renderer times. A cost gate or a debug delay on such a pass could never be judged.
std::string_view untimedReason(Pass p);

// ---- Verdicts. A gate's, a control's (against its expectation to fail) and a scenario's.
enum class Verdict { Pass, Fail, Inconclusive, Skipped };
const char* toString(Verdict v);

enum class ControlVerdict { FailsAsExpected, Passed, Inconclusive, Error };
const char* toString(ControlVerdict v);  // "fails as expected", "passed", "inconclusive", "error"
std::optional<ControlVerdict> parseControlVerdict(std::string_view s);

enum class Status { Pass, Fail, Inconclusive, Error };
const char* toString(Status s);
std::optional<Status> parseStatus(std::string_view s);

}  // namespace sb
