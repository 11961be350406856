// The reference cache: a hit on the same input, a miss on any changed input (scenario fields and
// asset bytes), damaged entries (corrupted, truncated, missing files, bad manifest) rendered again.
#include "shadowbench/reference/reference_cache.h"

#include "content_hash.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include "shadowbench/image/channel_image.h"
#include "shadowbench/scene/suite_parser.h"

#include "file_size_limit.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>

extern char** environ;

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

// A manifest that parses but is not the truth: a file's hash that its bytes do not have, or another
// entry's manifest copied in. Neither is trusted.
TEST_F(Cache, AManifestThatParsesButLiesIsRenderedAgain) {
  expectRerenderedAfter(scenario(), cache(), [](const CacheEntry& e) {
    auto manifest = nlohmann::json::parse(readFileBytes(e.dir / "manifest.json"));
    manifest["frames"][0]["exr"]["hash"] = std::string(64, '0');
    std::ofstream(e.dir / "manifest.json", std::ios::trunc) << manifest.dump(2);
  });
  Scenario other = scenario();
  other.width = 17;
  const CacheEntry donor = cache().get(other);
  expectRerenderedAfter(scenario(), cache(), [&](const CacheEntry& e) {
    fs::copy_file(donor.dir / "manifest.json", e.dir / "manifest.json", fs::copy_options::overwrite_existing);
  });
}

// The names in a folder, sorted; temporaries and hidden names included.
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A full disk while an entry is written: a clear error, the entries stored before still valid, no
// entry and no temporary left of the failed one, and the next call renders a whole entry.
TEST_F(Cache, AFullDiskStoresNoEntryAndKeepsTheOthers) {
  const Scenario s = scenario();
  Scenario earlier = s;
  earlier.width = 17;
  const CacheEntry kept = cache().get(earlier);
  // The cap lets the small files through (the lock) and not the first EXR.
  const CacheEntry sizing = ReferenceCache(mRoot / "sizing").get(s);
  const uintmax_t cap = fs::file_size(sizing.frames[0].exr) / 2;
  ASSERT_GT(cap, 0u);
  try {
    const test::FileSizeLimit full(cap);
    cache().get(s);
    FAIL() << "an entry larger than the file size limit was stored";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((mRoot / "cache").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(namesIn(mRoot / "cache" / "reference"), std::vector<std::string>{kept.key}) << "a temporary or a half entry was left";
  EXPECT_FALSE(cache().find(s).has_value());
  ASSERT_TRUE(cache().find(earlier).has_value());
  EXPECT_EQ(readFileBytes(cache().find(earlier)->frames[0].exr), readFileBytes(kept.frames[0].exr));
  const CacheEntry whole = cache().get(s);
  EXPECT_FALSE(whole.fromCache);
  EXPECT_EQ(readFileBytes(whole.frames[0].exr), readFileBytes(sizing.frames[0].exr));
  EXPECT_TRUE(cache().get(s).fromCache);
}

// Runs `check` as a user without the right to write the cache (nobody, when the test runs as root,
// who may write anything). As root that is a child process that re-runs the test up to here, so the
// test's own rights are untouched; the child drops only its effective ids, to take them back and
// remove its own copy of the test's folder (`cleanup`). `check` returns what it found wrong, one line
// each; the child prints that where the test's output shows it.
void withoutWriteRights(const std::function<std::string()>& check, const std::function<void()>& cleanup) {
  if (::geteuid() != 0) {
    EXPECT_EQ(check(), "");
    return;
  }
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        if (::setegid(65534) != 0 || ::seteuid(65534) != 0) std::_Exit(3);
        const std::string problems = check();
        if (::seteuid(0) != 0 || ::setegid(0) != 0) std::_Exit(4);
        cleanup();
        std::fprintf(stderr, "%s", problems.c_str());
        std::_Exit(problems.empty() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

void setWritable(const fs::path& dir, bool writable) {
  const auto perms = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_directory()) fs::permissions(e.path(), perms, writable ? fs::perm_options::add : fs::perm_options::remove);
  }
  fs::permissions(dir, perms, writable ? fs::perm_options::add : fs::perm_options::remove);
}

// A cache folder this user cannot write (a shared cache, a read-only mount): its entries are still
// used, and a missing one is an error that names the folder and says why, before anything renders.
TEST_F(Cache, AReadOnlyCacheServesItsEntriesAndSaysWhyItCannotStore) {
  const Scenario s = scenario();
  const CacheEntry stored = cache().get(s);
  Scenario missing = s;
  missing.width = 17;
  setWritable(mRoot / "cache", false);
  withoutWriteRights([&] {
    std::string problems;
    try {
      const std::optional<CacheEntry> found = cache().find(s);
      if (!found || found->key != stored.key) problems += "the stored entry was not found\n";
      if (!cache().get(s).fromCache) problems += "the stored entry was not served from the cache\n";
    } catch (const std::exception& e) {
      problems += std::string("reading the stored entry threw: ") + e.what() + "\n";
    }
    try {
      cache().get(missing);
      problems += "a reference was stored in a read-only cache\n";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      for (const std::string& part : {(mRoot / "cache").string(), std::string("cannot be written"), std::string("Permission denied")}) {
        if (what.find(part) == std::string::npos) problems += "the error does not say \"" + part + "\": " + what + "\n";
      }
    }
    return problems;
  }, [&] {
    setWritable(mRoot / "cache", true);
    fs::remove_all(mRoot);
  });
  setWritable(mRoot / "cache", true);
  EXPECT_EQ(namesIn(mRoot / "cache" / "reference"), std::vector<std::string>{stored.key});
}

// A scenario whose reference takes long enough to render (over a second on one thread) that two
// processes started together are both asking for it before either has stored it, and that a writer
// can be killed in the middle of it.
constexpr const char* kBusySuite = R"({
  "scenarios": [{
    "name": "busy",
    "description": "a reference slow enough for two processes to overlap",
    "resolution": [256, 256],
    "frames": 1,
    "camera": {"eye": [0, 6, 6], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "angular_diameter_deg": 5}],
    "geometry": [{"procedural": "fence_and_foliage", "params": {"cards": 8},
                  "material": {"kind": "alpha_tested", "texture": "tex.png"}}],
    "reference": {"samples_per_pixel": 4096}
  }]
})";

// `cache_worker` (cache_worker.cpp) on root/cache and root/suites/busy.json, its output in `log`.
pid_t spawnWorker(const fs::path& root, const fs::path& go, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const std::string cacheDir = (root / "cache").string(), suite = (root / "suites" / "busy.json").string(), goFile = go.string();
  std::vector<char*> argv{const_cast<char*>(SB_CACHE_WORKER), const_cast<char*>(cacheDir.c_str()), const_cast<char*>(suite.c_str()),
                          const_cast<char*>(goFile.c_str()), nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, SB_CACHE_WORKER, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Two processes asking one cache for the same entry at once, started together. Returns each one's
// output; both must exit 0.
std::vector<std::string> twoWorkersAtOnce(const fs::path& root) {
  const fs::path go = root / "go";
  fs::remove(go);
  std::vector<pid_t> pids;
  for (int i = 0; i < 2; ++i) pids.push_back(spawnWorker(root, go, root / ("worker" + std::to_string(i) + ".log")));
  std::ofstream(go) << "go";
  std::vector<std::string> outputs;
  for (size_t i = 0; i < pids.size(); ++i) {
    int status = 0;
    ::waitpid(pids[i], &status, 0);
    outputs.push_back(readFileBytes(root / ("worker" + std::to_string(i) + ".log")));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "worker " << i << ": " << outputs.back();
  }
  return outputs;
}

// Both get a whole entry of the same key and read it; one rendered it, the other waited on the key's
// lock and took it from the cache instead of rendering it too; nothing else is left in the cache.
void expectRenderedOnceAndSharedBy(const std::vector<std::string>& outputs, const std::string& key) {
  ASSERT_EQ(outputs.size(), 2u);
  std::vector<std::string> sorted = outputs;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"cached " + key + "\n", "rendered " + key + "\n"}));
}

// A writer killed mid-entry (kill -9, a crash, the machine going down) leaves only its temporary
// folder: no entry a reader would use. The next process to work on that key removes the temporary:
// while it holds the key's lock, no live writer of that key can own one.
TEST_F(Cache, AWriterKilledMidEntryLeavesNothingThatIsUsedAndItsTemporaryIsRemoved) {
  std::ofstream(mRoot / "suites" / "busy.json") << kBusySuite;
  const Scenario busy = loadSuite(mRoot / "suites" / "busy.json").scenarios.at(0);
  const std::string key = referenceKey(busy);
  std::ofstream(mRoot / "go") << "go";
  const pid_t writer = spawnWorker(mRoot, mRoot / "go", mRoot / "writer.log");
  // Killed as soon as it has made a folder to write in: the render that follows takes over a second.
  const fs::path parent = mRoot / "cache" / "reference";
  bool writing = false;
  for (int waited = 0; !writing && waited < 60000; ++waited) {
    for (const std::string& name : namesIn(parent)) writing |= name.find(key) != std::string::npos;
    if (!writing) ::usleep(1000);
  }
  ASSERT_TRUE(writing) << "the writer made no folder: " << readFileBytes(mRoot / "writer.log");
  ::kill(writer, SIGKILL);
  int status = 0;
  ::waitpid(writer, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it was killed: make busy.json slower";
  EXPECT_FALSE(fs::exists(parent / key)) << "a killed writer left an entry";
  EXPECT_FALSE(cache().find(busy).has_value());
  const CacheEntry entry = cache().get(busy);
  EXPECT_FALSE(entry.fromCache);
  EXPECT_EQ(namesIn(parent), std::vector<std::string>{key}) << "the killed writer's temporary folder is still there";
}

TEST_F(Cache, TwoProcessesAtOnceRenderAnEntryOnceAndBothReadIt) {
  std::ofstream(mRoot / "suites" / "busy.json") << kBusySuite;
  const Scenario busy = loadSuite(mRoot / "suites" / "busy.json").scenarios.at(0);
  const std::string key = referenceKey(busy);
  expectRenderedOnceAndSharedBy(twoWorkersAtOnce(mRoot), key);
  EXPECT_EQ(namesIn(mRoot / "cache" / "reference"), std::vector<std::string>{key});
  EXPECT_TRUE(cache().get(busy).fromCache);
}

// The same over a damaged entry: whichever process finds it first removes it and renders it again;
// the other never removes the fresh one (a removal by path, unlocked, could take the entry the first
// had just renamed into place).
TEST_F(Cache, TwoProcessesAtOnceOverADamagedEntryRenderItOnce) {
  std::ofstream(mRoot / "suites" / "busy.json") << kBusySuite;
  const Scenario busy = loadSuite(mRoot / "suites" / "busy.json").scenarios.at(0);
  const CacheEntry stored = cache().get(busy);
  fs::resize_file(stored.frames[0].exr, fs::file_size(stored.frames[0].exr) / 2);
  expectRenderedOnceAndSharedBy(twoWorkersAtOnce(mRoot), stored.key);
  EXPECT_EQ(namesIn(mRoot / "cache" / "reference"), std::vector<std::string>{stored.key});
  EXPECT_TRUE(cache().get(busy).fromCache);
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
