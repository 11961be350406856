// `shadowbench reference SUITE [--scenario GLOB] [--cache DIR] [--out DIR]`: the Embree reference of
// each scenario, from the cache or rendered into it, and copied to --out when given.
#include "commands.h"
#include "suite_input.h"

#include "shadowbench/reference/reference_cache.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/vocabulary/files.h"

#include <fnmatch.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace sb::cli {

namespace {

namespace fs = std::filesystem;

struct ReferenceOptions {
  std::string suite;
  std::string scenarioGlob = "*";
  std::string cacheDir;
  std::string outDir;
  uint32_t threads = 0;
};

// A one-line progress display on stderr: only on a terminal, and only once a job has run a second,
// so quick jobs and logs stay clean.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label) : mLabel(std::move(label)), mEnabled(::isatty(STDERR_FILENO) != 0) {}
  ~ProgressLine() { finish(); }

  reference::ProgressFn fn() {
    if (!mEnabled) return {};
    return [this](double done) { update(done); };
  }
  void finish() {
    if (mShown) std::fprintf(stderr, "\r\033[K");
    mShown = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  void update(double done) {
    const auto now = Clock::now();
    if (now - mStart < std::chrono::seconds(1) || now - mLast < std::chrono::milliseconds(100)) return;
    mLast = now;
    mShown = true;
    std::fprintf(stderr, "\r\033[Kreference %s: %3.0f%%", mLabel.c_str(), 100.0 * done);
    std::fflush(stderr);
  }

  std::string mLabel;
  bool mEnabled;
  bool mShown = false;
  Clock::time_point mStart = Clock::now();
  Clock::time_point mLast = mStart;
};

// Through writeFileAtomically, like every file a run leaves: a full disk mid-copy leaves the old copy
// or none, never half a frame that a later reader would take for whole, and the error says why
// (std::filesystem::copy_file reports a short copy as "Input/output error").
void copyInto(const fs::path& dir, const fs::path& file) {
  if (file.empty()) return;
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  writeFileAtomically(dir / file.filename(), bytes.str());
}

void printEntry(const Scenario& s, const reference::CacheEntry& entry) {
  std::cout << s.name << ": " << (entry.fromCache ? "from cache" : "rendered") << ", " << entry.frames.size()
            << (entry.frames.size() == 1 ? " frame" : " frames") << ", " << entry.dir.string() << "\n";
  for (const reference::FrameFiles& f : entry.frames) {
    std::cout << "  frame " << f.frame << ":";
    for (size_t l = 0; l < f.meanStdError.size(); ++l) {
      std::cout << " V_stderr." << l << " mean " << f.meanStdError[l] << " max " << f.maxStdError[l];
    }
    std::cout << "\n";
  }
}

int runReference(const ReferenceOptions& o) {
  const std::optional<Suite> read = readSuite(o.suite);
  if (!read) return kExitBadInput;
  const Suite& suite = *read;
  std::vector<const Scenario*> chosen;
  for (const Scenario& s : suite.scenarios) {
    if (::fnmatch(o.scenarioGlob.c_str(), s.name.c_str(), 0) == 0) chosen.push_back(&s);
  }
  if (chosen.empty()) {
    std::cerr << "error: " << o.suite << ": no scenario matches \"" << o.scenarioGlob << "\"\n";
    return kExitBadInput;
  }
  const reference::ReferenceCache cache(o.cacheDir.empty() ? reference::ReferenceCache::defaultDirectory() : fs::path(o.cacheDir));
  int failed = 0;
  for (const Scenario* s : chosen) {
    // One scenario's failure never stops the others.
    try {
      ProgressLine progress(s->name);
      const reference::CacheEntry entry = cache.get(*s, {.threads = o.threads}, progress.fn());
      progress.finish();
      printEntry(*s, entry);
      if (!o.outDir.empty()) {
        const fs::path dir = fs::path(o.outDir) / s->name;
        fs::create_directories(dir);
        for (const reference::FrameFiles& f : entry.frames) {
          copyInto(dir, f.exr);
          copyInto(dir, f.png);
        }
      }
    } catch (const InputError& e) {
      std::cerr << "error: scenario " << s->name << ": " << e.diagnostics().str() << "\n";
      ++failed;
    } catch (const std::exception& e) {
      std::cerr << "error: scenario " << s->name << ": " << e.what() << "\n";
      ++failed;
    }
  }
  return failed > 0 ? kExitScenarioError : kExitOk;
}

}  // namespace

Command addReferenceCommand(CLI::App& app) {
  auto o = std::make_shared<ReferenceOptions>();
  CLI::App* sub = app.add_subcommand("reference", "Render the Embree reference of a suite's scenarios (or take it from the cache)");
  sub->add_option("suite", o->suite, "Suite file (JSON)")->required();
  sub->add_option("--scenario", o->scenarioGlob, "Only scenarios whose name matches this glob");
  sub->add_option("--cache", o->cacheDir, "Cache folder (default $XDG_CACHE_HOME/shadowbench or ~/.cache/shadowbench)");
  sub->add_option("--out", o->outDir, "Copy each scenario's EXR and PNG files to DIR/<scenario>/");
  sub->add_option("--threads", o->threads, "Threads (0: every core)");
  return {sub, [o] { return runReference(*o); }};
}

}  // namespace sb::cli
