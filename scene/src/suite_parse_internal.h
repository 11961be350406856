#pragma once
// Pieces of the suite parser shared between its files.
#include "json_reader.h"
#include "shadowbench/scene/scenario.h"

#include <filesystem>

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

}  // namespace sb::detail
