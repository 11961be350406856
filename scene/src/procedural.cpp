// The registry of procedural generators: names, parameter tables, and the dispatch to the builders in
// procedural/. The exact geometry of each generator is documented in procedural/generators.h.
#include "shadowbench/scene/procedural.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "procedural/generators.h"

namespace sb {
namespace {

using BuildFn = ScenePart (*)(const ProceduralParams&, Scene&);

struct Generator {
  GeneratorInfo info;
  BuildFn build;
};

constexpr double kMaxSeed = 2147483647.0;

ParamSpec real(std::string name, double def, double lo, double hi, std::string description) {
  return {std::move(name), def, lo, hi, false, std::move(description)};
}

ParamSpec whole(std::string name, double def, double lo, double hi, std::string description) {
  return {std::move(name), def, lo, hi, true, std::move(description)};
}

ParamSpec groundSize(double def = 20.0) {
  return real("ground_size", def, 1.0, 1000.0, "side of the square ground centred on the origin, m");
}

const std::vector<Generator>& registry() {
  static const std::vector<Generator> generators{
      {{"ground_with_pillars",
        "a square ground and box pillars standing on it, on a ring or a grid",
        {groundSize(),
         whole("pillars", 8, 0, 256, "number of pillars"),
         real("pillar_height", 3.0, 0.01, 100.0, "pillar height, m"),
         real("pillar_width", 0.5, 0.01, 20.0, "side of the pillars' square cross-section, m"),
         real("spacing", 3.0, 0.1, 100.0, "distance between neighbouring pillar centres, m"),
         whole("layout", 0, 0, 1, "0: a ring around the origin, 1: a grid centred on it")}},
       procedural::buildGroundWithPillars},
      {{"fence_and_foliage",
        "an opaque fence with an alpha-tested lattice panel, and alpha-tested foliage cards scattered in front of "
        "it (+z)",
        {whole("cards", 16, 0, 1024, "number of foliage cards"),
         real("card_size", 1.0, 0.05, 10.0, "side of each square card, m"),
         real("alpha_cutoff", 0.5, 0.0, 1.0, "alpha test threshold of the lattice and the leaves"),
         real("fence_length", 10.0, 0.5, 500.0, "length of the fence along x, m"),
         whole("seed", 1, 0, kMaxSeed, "seed of the cards' scattering")}},
       procedural::buildFenceAndFoliage},
      {{"translucent_panes",
        "a ground under a staircase of stacked horizontal translucent panes: pane i covers x from x_start + i step "
        "to x_start + layers step, so the ground sees regions under exactly 0 .. layers panes",
        {whole("layers", 3, 0, 4, "number of panes"),
         real("pane_low", 1.0, 0.01, 100.0, "height of the lowest (widest) pane, m"),
         real("pane_high", 2.0, 0.01, 100.0, "height of the highest (narrowest) pane, m"),
         real("alpha_cutoff", 0.5, 0.0, 1.0, "a pane counts as a layer where its alpha is at least this"),
         real("pane_alpha", 1.0, 0.0, 1.0, "alpha of the panes (stored in 8 bits)"),
         whole("hole", 0, 0, 1, "1: an alpha-0 square in the middle of every pane, open to the light"),
         real("x_start", -4.0, -1000.0, 1000.0, "x where the lowest pane starts, m"),
         real("step", 2.0, 0.01, 1000.0, "width of each step of the staircase, m"),
         real("pane_half_depth", 2.0, 0.01, 1000.0, "the panes cover z in [-this, this], m"),
         groundSize()}},
       procedural::buildTranslucentPanes},
      {{"grazing_ground",
        "a wide subdivided ground with a row of thin posts casting long shadows at grazing light",
        {real("size", 200.0, 1.0, 10000.0, "side of the square ground, m"),
         whole("cells", 64, 1, 1024, "the ground is split into cells x cells quads"),
         whole("posts", 5, 0, 64, "number of posts, in a row along x"),
         real("post_height", 2.0, 0.01, 100.0, "post height, m"),
         real("post_width", 0.1, 0.005, 10.0, "side of the posts' square cross-section, m"),
         real("post_spacing", 5.0, 0.01, 1000.0, "distance between neighbouring posts, m")}},
       procedural::buildGrazingGround},
      {{"far_from_origin",
        "stacked and adjacent cubes on a ground, all at (offset, 0, offset) in the vertex data: self-shadowing "
        "precision at large coordinates",
        {real("offset", 1e4, -1e6, 1e6, "added to x and z of every vertex, m"),
         whole("boxes", 4, 1, 64, "number of cubes, in stacked pairs side by side along x"),
         real("box_size", 1.0, 0.01, 100.0, "side of each cube, m"),
         groundSize()}},
       procedural::buildFarFromOrigin},
      {{"overlapping_occluders",
        "a ground and thin horizontal slabs at different heights whose extents, and so penumbrae, overlap",
        {whole("count", 4, 1, 32, "number of slabs"),
         real("spacing", 0.5, 0.0, 10.0, "x distance between neighbouring slab centres, m"),
         real("height_min", 1.0, 0.01, 100.0, "height of the first slab's underside, m"),
         real("height_max", 3.0, 0.01, 100.0, "height of the last slab's underside, m"),
         real("blocker_size", 2.0, 0.05, 50.0, "side of each square slab, m"),
         groundSize()}},
       procedural::buildOverlappingOccluders},
      {{"straight_edge_blocker",
        "a ground and one horizontal blocker quad covering x in [-blocker_extent, edge_x]: a half-plane "
        "occluder for closed-form penumbra tests",
        {groundSize(),
         real("height", 1.0, 0.001, 100.0, "height of the blocker, m"),
         real("edge_x", 0.0, -1000.0, 1000.0, "x of the blocker's straight edge, m"),
         real("blocker_half_depth", 5.0, 0.01, 1000.0, "the blocker covers z in [-this, this], m"),
         real("blocker_extent", 10.0, 0.0, 1000.0, "the blocker reaches back to x = -this, m")}},
       procedural::buildStraightEdgeBlocker},
  };
  return generators;
}

const Generator* findEntry(std::string_view name) {
  const auto& all = registry();
  auto it = std::find_if(all.begin(), all.end(), [&](const Generator& g) { return g.info.name == name; });
  return it == all.end() ? nullptr : &*it;
}

// The parser has checked all of this against the same table; a failure here is a caller's bug, so
// it says which parameter rather than pointing into a file.
void checkParams(const GeneratorInfo& info, const ProceduralParams& params) {
  for (const ParamSpec& spec : info.params) {
    auto it = params.find(spec.name);
    if (it == params.end()) {
      throw std::invalid_argument(info.name + ": missing parameter \"" + spec.name + "\"");
    }
    double v = it->second;
    if (!(v >= spec.min && v <= spec.max) || (spec.integer && v != std::floor(v))) {
      throw std::invalid_argument(info.name + ": parameter \"" + spec.name + "\" = " + std::to_string(v) +
                                  " is outside its range or not an integer");
    }
  }
  for (const auto& entry : params) {
    const std::string& key = entry.first;  // not a structured binding: clang 14 cannot capture one
    auto known = std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& p) { return p.name == key; });
    if (!known) throw std::invalid_argument(info.name + ": unknown parameter \"" + key + "\"");
  }
}

}  // namespace

const std::vector<GeneratorInfo>& proceduralGenerators() {
  static const std::vector<GeneratorInfo> infos = [] {
    std::vector<GeneratorInfo> out;
    for (const Generator& g : registry()) out.push_back(g.info);
    return out;
  }();
  return infos;
}

const GeneratorInfo* findGenerator(std::string_view name) {
  const auto& all = proceduralGenerators();
  auto it = std::find_if(all.begin(), all.end(), [&](const GeneratorInfo& g) { return g.name == name; });
  return it == all.end() ? nullptr : &*it;
}

ProceduralParams defaultParams(const GeneratorInfo& info) {
  ProceduralParams params;
  for (const ParamSpec& spec : info.params) params[spec.name] = spec.defaultValue;
  return params;
}

ScenePart buildProcedural(std::string_view name, const ProceduralParams& params, Scene& scene) {
  const Generator* generator = findEntry(name);
  if (!generator) throw std::invalid_argument("unknown procedural generator \"" + std::string(name) + "\"");
  checkParams(generator->info, params);
  ScenePart part = generator->build(params, scene);
  part.name = generator->info.name;
  return part;
}

}  // namespace sb
