// The reference cache: a hit on the same input, a miss on any changed input (scenario fields and
// asset bytes), damaged entries (corrupted, truncated, missing files, bad manifest) rendered again.
#include "shadowbench/reference/reference_cache.h"

#include "content_hash.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include "shadowbench/image/channel_image.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <unistd.h>

namespace sb::reference {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSuite = R"({
  "scenarios": [{
    "name": "cached",
    "description": "a small scene with a texture file, for the cache",
    "resolution": [16, 8],
    "frames": 2,
    "camera": {"eye": [0, 6, 6], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "angular_diameter_deg": 5}],
    "geometry": [{"procedural": "fence_and_foliage", "params": {"cards": 2},
                  "material": {"kind": "alpha_tested", "texture": "tex.png"}}],
    "reference": {"samples_per_pixel": 8}
  }]
})";

class Cache : public ::testing::Test {
 protected:
  void SetUp() override {
    mRoot = fs::temp_directory_path() /
            ("sb-reference-cache-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(mRoot);
    fs::create_directories(mRoot / "suites");
    writeTexture(0.8f);
    std::ofstream(mRoot / "suites" / "cached.json") << kSuite;
  }
  void TearDown() override { fs::remove_all(mRoot); }

  void writeTexture(float value) { writePngGrey(mRoot / "suites" / "tex.png", 4, 4, std::vector<float>(16, value)); }
  Scenario scenario() const { return loadSuite(mRoot / "suites" / "cached.json").scenarios.at(0); }
  ReferenceCache cache() const { return ReferenceCache(mRoot / "cache"); }

  fs::path mRoot;
};

TEST_F(Cache, TheSameInputIsAHit) {
  const Scenario s = scenario();
  const CacheEntry first = cache().get(s);
  EXPECT_FALSE(first.fromCache);
  ASSERT_EQ(first.frames.size(), 2u);
  EXPECT_TRUE(fs::exists(first.frames[1].exr));
  EXPECT_TRUE(fs::exists(first.frames[1].png));
  const CacheEntry second = cache().get(s);
  EXPECT_TRUE(second.fromCache);
  EXPECT_EQ(second.key, first.key);
  EXPECT_EQ(readExr(second.frames[0].exr).channels, readExr(first.frames[0].exr).channels);
  // Nothing but the entry is left behind: no temporary folders.
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(mRoot / "cache" / "reference")) ++entries;
  EXPECT_EQ(entries, 1u);
}

// The code hash is in the key (so an edit to the reference's code misses) and in the manifest (so an
// entry says which code made it).
TEST_F(Cache, EntriesRecordTheCodeThatMadeThem) {
  const CacheEntry entry = cache().get(scenario());
  const auto manifest = nlohmann::json::parse(readFileBytes(entry.frames[0].exr.parent_path() / "manifest.json"));
  EXPECT_EQ(manifest.at("reference_code"), std::string(referenceCodeHash()));
  EXPECT_EQ(referenceCodeHash().size(), 32u);
}

TEST_F(Cache, AnyChangedInputIsAMiss) {
  const Scenario base = scenario();
  const std::string key = referenceKey(base);
  EXPECT_EQ(referenceKey(scenario()), key);  // stable
  std::vector<std::pair<std::string, Scenario>> changed;
  auto change = [&](const std::string& what, auto&& edit) {
    Scenario s = base;
    edit(s);
    changed.emplace_back(what, s);
  };
  change("resolution", [](Scenario& s) { s.width = 17; });
  change("camera", [](Scenario& s) { s.camera.keys[0].pose.eye.x += 0.01f; });
  change("camera far", [](Scenario& s) { s.camera.farZ = 500.0f; });
  change("light", [](Scenario& s) { s.lights[0].base.angularDiameterDeg = 6.0f; });
  change("geometry param", [](Scenario& s) { s.geometry[0].params["cards"] = 3; });
  change("geometry transform", [](Scenario& s) { s.geometry[0].transform.translation.y = 0.5f; });
  change("samples", [](Scenario& s) { s.reference.samplesPerPixel = 16; });
  change("hitT samples", [](Scenario& s) { s.reference.hitTSamples = 2; });
  change("reference frames", [](Scenario& s) { s.reference.frames = {1}; });
  change("frame rate (frame times)", [](Scenario& s) { s.frameRate = 24.0; });
  change("frame count", [](Scenario& s) { s.frames = 3; });
  for (const auto& [what, s] : changed) EXPECT_NE(referenceKey(s), key) << what;
  // Settings that do not change the reference share it.
  Scenario renderer = base;
  renderer.renderer.normalOffset = 0.5f;
  renderer.description = "another description";
  EXPECT_EQ(referenceKey(renderer), key);

  // The bytes of an asset file.
  const CacheEntry before = cache().get(base);
  writeTexture(0.2f);
  const Scenario edited = scenario();
  EXPECT_NE(referenceKey(edited), key);
  const CacheEntry after = cache().get(edited);
  EXPECT_FALSE(after.fromCache);
  EXPECT_NE(after.key, before.key);
}

// Damages one file of a stored entry, then expects the next get to render again and store a good entry.
void expectRerenderedAfter(const Scenario& s, const ReferenceCache& cache,
                           const std::function<void(const CacheEntry&)>& damage) {
  const CacheEntry stored = cache.get(s);
  damage(stored);
  EXPECT_FALSE(cache.find(s).has_value());
  EXPECT_FALSE(fs::exists(stored.dir)) << "a damaged entry is removed";
  const CacheEntry again = cache.get(s);
  EXPECT_FALSE(again.fromCache);
  EXPECT_TRUE(cache.get(s).fromCache);
}

TEST_F(Cache, ACorruptedFileIsRenderedAgain) {
  expectRerenderedAfter(scenario(), cache(), [](const CacheEntry& e) {
    std::fstream f(e.frames[0].exr, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(e.frames[0].exr) / 2));
    f.put('\x5a');
  });
}

TEST_F(Cache, ATruncatedFileIsRenderedAgain) {
  expectRerenderedAfter(scenario(), cache(),
                        [](const CacheEntry& e) { fs::resize_file(e.frames[1].exr, fs::file_size(e.frames[1].exr) / 2); });
}

TEST_F(Cache, AMissingFileIsRenderedAgain) {
  expectRerenderedAfter(scenario(), cache(), [](const CacheEntry& e) { fs::remove(e.frames[0].png); });
}

TEST_F(Cache, ABrokenManifestIsRenderedAgain) {
  expectRerenderedAfter(scenario(), cache(), [](const CacheEntry& e) {
    fs::resize_file(e.dir / "manifest.json", 10);
  });
}

TEST(CacheDirectory, FollowsXdgCacheHomeThenHome) {
  const char* oldXdg = std::getenv("XDG_CACHE_HOME");
  const std::string savedXdg = oldXdg ? oldXdg : "";
  ::setenv("XDG_CACHE_HOME", "/some/cache", 1);
  EXPECT_EQ(ReferenceCache::defaultDirectory(), fs::path("/some/cache/shadowbench"));
  ::setenv("XDG_CACHE_HOME", "relative/is/ignored", 1);
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(ReferenceCache::defaultDirectory(), fs::path(home) / ".cache" / "shadowbench");
  }
  if (oldXdg) {
    ::setenv("XDG_CACHE_HOME", savedXdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_CACHE_HOME");
  }
}

}  // namespace
}  // namespace sb::reference

namespace sb::reference {
namespace {

// Asset hashes are remembered per file while its size and modification time stay: a rewrite of the
// same size is still seen once its time moves, and what is remembered is the file's real hash.
TEST(HashFile, ARewrittenFileIsHashedAgain) {
  const fs::path dir = fs::temp_directory_path() / ("sb-hashfile-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "asset.bin";
  std::ofstream(file, std::ios::binary) << std::string(100, 'x');
  const std::string first = hashFile(file);
  EXPECT_EQ(first, hashBytes(std::string(100, 'x')));
  EXPECT_EQ(hashFile(file), first);
  const auto before = fs::last_write_time(file);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << std::string(100, 'y');
  fs::last_write_time(file, before + std::chrono::seconds(2));
  EXPECT_EQ(hashFile(file), hashBytes(std::string(100, 'y')));
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "";
  EXPECT_EQ(readFileBytes(file), "");
  EXPECT_EQ(hashFile(file), hashBytes("")) << "another size";
  EXPECT_THROW(hashFile(dir / "missing"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sb::reference
