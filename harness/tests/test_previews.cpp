// The previews a run writes for report.html: which images, and that the heat maps use absolute
// magma scales (a known error or flicker gives a known colour, whatever else is in the image).
#include "../src/previews.h"

#include "shadowbench/image/magma.h"

#include "file_size_limit.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <random>

namespace sb {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> readRgb8(const fs::path& f, int& w, int& h) {
  auto in = OIIO::ImageInput::open(f.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  w = spec.width, h = spec.height;
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data());
  return px;
}

Scenario oneLight(const std::string& name, uint32_t w, uint32_t h) {
  Scenario s;
  s.name = name;
  s.width = w;
  s.height = h;
  s.lights.resize(1);
  return s;
}

TEST(Previews, FrameStripIsEvenlySpacedWithEnds) {
  EXPECT_EQ(frameStripIndices(8), (std::vector<uint32_t>{0, 2, 5, 7}));
  EXPECT_EQ(frameStripIndices(16), (std::vector<uint32_t>{0, 5, 10, 15}));
  EXPECT_EQ(frameStripIndices(2), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(frameStripIndices(1), (std::vector<uint32_t>{0}));
  EXPECT_TRUE(frameStripIndices(0).empty());
}

TEST(Previews, WritesImagesHeatMapsAndFrameStrip) {
  const uint32_t w = 64, h = 8;  // wide enough that FLIP's filters leave the far end untouched
  Scenario s = oneLight("still", w, h);
  Suite suite;
  suite.name = "unit";
  Measurements m;
  // Pixel 0 flickers between 0 and 1 (std 0.5, the top of the scale); the rest are steady at 0.5.
  for (uint32_t k = 0; k < 4; ++k) {
    RenderedFrame f;
    f.buffers = ChannelImage(w, h);
    std::vector<float>& v = f.buffers.add("V.0", 0.5f);
    v[0] = static_cast<float>(k % 2);
    m.frames.push_back(f);
  }
  ReferenceFrame ref;
  ref.buffers = ChannelImage(w, h);
  ref.buffers.add("V.0", 0.5f);
  m.references[1] = ref;  // frame 1: pixel 0 is 1, the reference 0.5
  RunOptions o;
  o.outDir = fs::temp_directory_path() / ("sb-previews-" + std::to_string(::getpid()));
  ScenarioResult r;
  r.images["frame_9"] = "stale from an earlier attempt";
  writeImages(o, suite, s, m, r);
  std::vector<std::string> roles;
  for (const auto& [role, path] : r.images) {
    roles.push_back(role);
    EXPECT_TRUE(fs::exists(o.outDir / path)) << path;
  }
  EXPECT_EQ(roles, (std::vector<std::string>{"difference", "flip", "frame_0", "frame_1", "frame_2", "frame_3", "reference", "renderer", "temporal_std"}));
  EXPECT_EQ(r.images["flip"], "unit/still/flip.png");
  EXPECT_EQ(r.imageScales["flip"], 1.0);
  EXPECT_EQ(r.imageScales["temporal_std"], 0.5);

  int iw = 0, ih = 0;
  std::vector<uint8_t> tstd = readRgb8(o.outDir / r.images["temporal_std"], iw, ih);
  ASSERT_EQ(iw, static_cast<int>(w));
  ASSERT_EQ(tstd.size(), static_cast<size_t>(w * h * 3));
  EXPECT_EQ((std::array<uint8_t, 3>{tstd[0], tstd[1], tstd[2]}), magma(1.0f));  // std 0.5 of 0.5
  EXPECT_EQ((std::array<uint8_t, 3>{tstd[3], tstd[4], tstd[5]}), magma(0.0f));  // steady
  std::vector<uint8_t> flip = readRgb8(o.outDir / r.images["flip"], iw, ih);
  ASSERT_EQ(flip.size(), static_cast<size_t>(w * h * 3));
  // Far from the differing pixel the images agree: FLIP 0, magma's first colour. At it, FLIP > 0.
  size_t far = 3 * (w * h - 1);
  EXPECT_EQ((std::array<uint8_t, 3>{flip[far], flip[far + 1], flip[far + 2]}), magma(0.0f));
  EXPECT_NE((std::array<uint8_t, 3>{flip[0], flip[1], flip[2]}), magma(0.0f));
  fs::remove_all(o.outDir);
}

TEST(Previews, AScenarioGatedOnTheDenoisedBufferShowsIt) {
  const uint32_t w = 16, h = 8;
  Scenario s = oneLight("denoised", w, h);
  Suite suite;
  suite.name = "unit";
  Measurements m;
  RenderedFrame f;
  f.buffers = ChannelImage(w, h);
  f.buffers.add("V.0", 0.0f);
  f.buffers.add("denoised.0", 1.0f);
  m.frames = {f, f};
  ReferenceFrame ref;
  ref.buffers = ChannelImage(w, h);
  ref.buffers.add("V.0", 1.0f);
  m.references[0] = ref;
  RunOptions o;
  o.outDir = fs::temp_directory_path() / ("sb-previews-denoised-" + std::to_string(::getpid()));
  // Gated on visibility: the raw V (all 0) is shown, and differs from the reference everywhere.
  ScenarioResult r;
  GateSpec g;
  s.gates = {g};
  writeImages(o, suite, s, m, r);
  int iw = 0, ih = 0;
  EXPECT_EQ(readRgb8(o.outDir / r.images["difference"], iw, ih).at(0), 255);
  // Gated on denoised: the denoised V (all 1) is shown, and agrees with the reference.
  s.gates[0].buffer = BufferName::Denoised;
  writeImages(o, suite, s, m, r);
  EXPECT_EQ(readRgb8(o.outDir / r.images["difference"], iw, ih).at(0), 0);
  EXPECT_EQ(readRgb8(o.outDir / r.images["frame_1"], iw, ih).at(0), 255);
  fs::remove_all(o.outDir);
}

// A full disk while the previews are written: the error names the file and says why (the runner
// records it as the scenario's error), no image is listed that is not whole on disk, and no
// temporary is left in the run folder.
TEST(Previews, AFullDiskIsAnErrorAndListsOnlyWholeImages) {
  const uint32_t w = 64, h = 64;
  Scenario s = oneLight("full", w, h);
  Suite suite;
  suite.name = "unit";
  // Noise, so no PNG compresses below the cap.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Measurements m;
  for (uint32_t k = 0; k < 2; ++k) {
    RenderedFrame f;
    f.buffers = ChannelImage(w, h);
    for (float& v : f.buffers.add("V.0")) v = u(rng);
    m.frames.push_back(f);
  }
  ReferenceFrame ref;
  ref.buffers = ChannelImage(w, h);
  for (float& v : ref.buffers.add("V.0")) v = u(rng);
  m.references[0] = ref;
  RunOptions o;
  o.outDir = fs::temp_directory_path() / ("sb-previews-full-" + std::to_string(::getpid()));
  fs::remove_all(o.outDir);
  ScenarioResult r;
  try {
    const test::FileSizeLimit full(2048);
    writeImages(o, suite, s, m, r);
    FAIL() << "previews larger than the file size limit were written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unit/full/"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  for (const auto& [role, path] : r.images) {
    int iw = 0, ih = 0;
    EXPECT_EQ(readRgb8(o.outDir / path, iw, ih).size(), static_cast<size_t>(w) * h) << role << ": listed, not whole on disk";
  }
  for (const auto& e : fs::recursive_directory_iterator(o.outDir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  fs::remove_all(o.outDir);
}

TEST(Previews, NothingWithoutAReference) {
  Scenario s;
  s.lights.resize(1);
  RunOptions o;
  o.outDir = fs::temp_directory_path() / ("sb-previews-none-" + std::to_string(::getpid()));
  ScenarioResult r;
  writeImages(o, Suite{}, s, Measurements{}, r);
  EXPECT_TRUE(r.images.empty());
  EXPECT_FALSE(fs::exists(o.outDir));
}

}  // namespace
}  // namespace sb
