#include "shadowbench/vocabulary/names.h"

#include <algorithm>

namespace sb {

namespace {

template <class E>
std::string_view nameIn(const std::vector<EnumName<E>>& table, E v) {
  for (const auto& e : table)
    if (e.value == v) return e.name;
  return "?";
}

}  // namespace

const std::vector<EnumName<BufferName>>& bufferNames() {
  static const std::vector<EnumName<BufferName>> k = {{"visibility", BufferName::Visibility},
                                                      {"denoised", BufferName::Denoised},
                                                      {"shadowmap", BufferName::Shadowmap},
                                                      {"raytraced", BufferName::Raytraced},
                                                      {"final", BufferName::Final},
                                                      {"accumulated", BufferName::Accumulated}};
  return k;
}
std::string_view toString(BufferName v) { return nameIn(bufferNames(), v); }

const std::vector<EnumName<Region>>& regionNames() {
  static const std::vector<EnumName<Region>> k = {{"all", Region::All},
                                                  {"lit", Region::Lit},
                                                  {"umbra", Region::Umbra},
                                                  {"penumbra", Region::Penumbra},
                                                  {"depth_edge", Region::DepthEdge},
                                                  {"contact", Region::Contact},
                                                  {"before_blend", Region::BeforeBlend},
                                                  {"blend", Region::Blend},
                                                  {"after_blend", Region::AfterBlend}};
  return k;
}
std::string_view toString(Region v) { return nameIn(regionNames(), v); }

std::string channelName(LightChannel c, size_t light) {
  static constexpr const char* kPrefix[] = {"V", "V_stderr", "hitT", "rays", "denoised", "culled", "shadowmap", "raytraced"};
  return std::string(kPrefix[static_cast<size_t>(c)]) + "." + std::to_string(light);
}

std::string channelName(VectorChannel c, int axis) {
  static constexpr const char* kPrefix[] = {"N", "P", "motion"};
  static constexpr const char* kAxes[] = {"X", "Y", "Z"};
  return std::string(kPrefix[static_cast<size_t>(c)]) + "." + kAxes[axis];
}

std::optional<LightChannel> bufferChannel(BufferName b) {
  switch (b) {
    case BufferName::Visibility: return LightChannel::Visibility;
    case BufferName::Denoised: return LightChannel::Denoised;
    case BufferName::Shadowmap: return LightChannel::Shadowmap;
    case BufferName::Raytraced: return LightChannel::Raytraced;
    case BufferName::Final: return std::nullopt;
    case BufferName::Accumulated: return std::nullopt;
  }
  return std::nullopt;
}

const std::vector<EnumName<Pass>>& passTable() {
  static const std::vector<EnumName<Pass>> k = {
      {"vertex_transform", Pass::VertexTransform}, {"blas", Pass::Blas},
      {"tlas", Pass::Tlas},                        {"gbuffer", Pass::Gbuffer},
      {"gbuffer_unjittered", Pass::GbufferUnjittered}, {"shadow_maps", Pass::ShadowMaps},
      {"shadows", Pass::Shadows},                  {"adaptive", Pass::Adaptive},
      {"denoise", Pass::Denoise},                  {"hybrid", Pass::Hybrid},
      {"composite", Pass::Composite}};
  return k;
}
std::string_view toString(Pass p) { return nameIn(passTable(), p); }

std::optional<Pass> findPass(std::string_view name) {
  for (const auto& e : passTable())
    if (e.name == name) return e.value;
  return std::nullopt;
}

const std::vector<std::string_view>& passNames() {
  static const std::vector<std::string_view> k = [] {
    std::vector<std::string_view> names;
    for (const auto& e : passTable()) names.push_back(e.name);
    return names;
  }();
  return k;
}

std::string_view untimedReason(Pass p) {
  switch (p) {
    case Pass::VertexTransform: return "skinning and vertex animation run on the CPU (Scene::at): no pass is timed as vertex_transform yet";
    case Pass::Adaptive: return "both adaptive phases are timed as the shadows pass";
    case Pass::Composite: return "the composite is a debug image made on the CPU, not a timed pass";
    default: return {};
  }
}

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Inconclusive: return "inconclusive";
    case Verdict::Skipped: return "skipped";
  }
  return "?";
}

const char* toString(ControlVerdict v) {
  switch (v) {
    case ControlVerdict::FailsAsExpected: return "fails as expected";
    case ControlVerdict::Passed: return "passed";
    case ControlVerdict::Inconclusive: return "inconclusive";
    case ControlVerdict::Error: return "error";
  }
  return "?";
}

std::optional<ControlVerdict> parseControlVerdict(std::string_view s) {
  for (ControlVerdict v : {ControlVerdict::FailsAsExpected, ControlVerdict::Passed, ControlVerdict::Inconclusive, ControlVerdict::Error})
    if (s == toString(v)) return v;
  return std::nullopt;
}

std::optional<Status> parseStatus(std::string_view s) {
  for (Status v : {Status::Pass, Status::Fail, Status::Inconclusive, Status::Error})
    if (s == toString(v)) return v;
  return std::nullopt;
}

const char* toString(Status s) {
  switch (s) {
    case Status::Pass: return "pass";
    case Status::Fail: return "fail";
    case Status::Inconclusive: return "inconclusive";
    case Status::Error: return "error";
  }
  return "?";
}

}  // namespace sb
