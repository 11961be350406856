#include "run_identity.h"

#include <OpenImageIO/hash.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace sb::cli {

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string firstEnv(std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (std::string v = env(n); !v.empty()) return v;
  return "";
}

// A CI checkout is often a detached HEAD, where git says "HEAD": the CI's own variables come first.
// GitHub (a pull request's head, else the ref), GitLab, Buildkite, Jenkins (multibranch, then git plugin).
std::string branchFromEnvironment() {
  std::string b = firstEnv({"GITHUB_HEAD_REF", "GITHUB_REF_NAME", "CI_COMMIT_REF_NAME", "BUILDKITE_BRANCH", "BRANCH_NAME", "GIT_BRANCH"});
  if (b.rfind("origin/", 0) == 0) b = b.substr(7);
  if (!b.empty()) return b;
  b = commandOutput("git rev-parse --abbrev-ref HEAD 2>/dev/null");
  return b == "HEAD" ? "" : b;
}

std::string groupFromEnvironment() {
  if (std::string g = env("SHADOWBENCH_RUN_GROUP"); !g.empty()) return g;
  if (std::string id = env("GITHUB_RUN_ID"); !id.empty()) return "github-" + id + "-" + firstEnv({"GITHUB_RUN_ATTEMPT"});
  if (std::string id = env("CI_PIPELINE_ID"); !id.empty()) return "gitlab-" + id;
  if (std::string id = env("BUILDKITE_BUILD_ID"); !id.empty()) return "buildkite-" + id;
  if (std::string id = env("BUILD_TAG"); !id.empty()) return id;  // Jenkins: job name and build number
  return "";
}

std::string suiteHash(const std::vector<std::string>& files) {
  OIIO::SHA1 sha;
  for (const std::string& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    sha.append(bytes.data(), bytes.size());
  }
  return sha.digest();
}

}  // namespace

std::string commandOutput(const char* cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd, "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "" : line.substr(start);
  }
  return "unknown";
}

std::string hostName() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return host;
}

RunInfo runIdentity(const std::vector<std::string>& suiteFiles, const IdentityOptions& o) {
  RunInfo r;
  r.start = utcNow();
  r.id = r.start + "-" + hostName() + "-" + std::to_string(::getpid());
  r.group = !o.group.empty() ? o.group : groupFromEnvironment();
  r.group = r.groupOrId();
  r.suites = suiteFiles;
  r.suiteHash = suiteHash(suiteFiles);
  r.commit = firstEnv({"GITHUB_SHA", "CI_COMMIT_SHA", "BUILDKITE_COMMIT", "GIT_COMMIT"});
  if (r.commit.empty()) r.commit = commandOutput("git rev-parse HEAD 2>/dev/null");
  r.branch = !o.branch.empty() ? o.branch : branchFromEnvironment();
  r.host = hostName();
  r.cpuModel = cpuModel();
  r.shard = o.shard;
  return r;
}

}  // namespace sb::cli
