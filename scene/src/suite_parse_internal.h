#pragma once
// Pieces of the suite parser shared between its files.
#include "json_reader.h"
#include "shadowbench/vocabulary/metric_catalogue.h"
#include "shadowbench/scene/scenario.h"

#include <filesystem>
#include <optional>
#include <string>

namespace sb::detail {

struct ParseContext {
  Reader& r;
  std::filesystem::path directory;  // the suite file's folder
  std::filesystem::path root;       // assets may not leave it
};

std::vector<LightTrack> parseLights(ParseContext& c, const Node& n);
std::vector<GeometrySpec> parseGeometry(ParseContext& c, const Node& n);
// `kind`: the suiteKeys() kind of the object, "transform" or a keyframe that adds its time.
Transform parseTransform(ParseContext& c, const Node& n, std::string_view kind = "transform");
// Resolves an asset path written in the suite; reports a missing file or one outside the root.
std::filesystem::path resolveAsset(ParseContext& c, const Node& n, const std::string& written);

extern const EnumName<MaterialKind> kMaterialKinds[3];

// Settings in use (settings_in_use.cpp): refuses renderer values nothing would read; `top` is the
// path of the layer being parsed (a scenario's own, or a control's patch).
void refuseUnusedRendererSettings(Reader& r, const Node& renderer, const RendererSettings& rs, const std::string& top);
// debug.cone_scale and debug.range_scale where no light of the scenario has a cone or a range, and
// debug.blas_refit where no geometry deforms, a delay on the non-jittered G-buffer pass without jitter.
void refuseDebugSettingsWithoutEffect(Reader& r, const Node& renderer, const RendererSettings& rs, JitterSequence jitter,
                                      const std::vector<LightTrack>& lights, const std::vector<GeometrySpec>& geometry);
// Why no pass of this scenario writes buffer `b`; nothing when one does. `scenario` is its node.
std::optional<std::string> unwrittenBuffer(const Node& scenario, const Scenario& sc, BufferName b);
// What keeps every run of the scenario from measuring metric `m` on `b`, `region` and `light`, and
// the gate field to report it at; nothing when a run measures it.
struct Unmeasured {
  std::string_view field;
  std::string why;
};
// Why no frame of the scenario times `pass` (a known pass name), or nothing when the renderer times it.
std::optional<std::string> untimedPass(const Node& scenario, const Scenario& sc, std::string_view pass);
// `banded`: the scenario whose hybrid band the blend regions and blend_seam are measured in (a
// control's healthy one); null: `sc` itself.
std::optional<Unmeasured> unmeasured(const Node& scenario, const Scenario& sc, const MetricInfo& m, BufferName b, Region region,
                                     int light, const Scenario* banded = nullptr);

}  // namespace sb::detail
