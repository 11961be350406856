// `shadowbench upload RUN_DIR --to URL`: a finished run folder to a service (docs/service.md): its
// report.json and every other file in it, one multipart request with the bearer token.
#include "commands.h"

#include <httplib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace sb::cli {

namespace {

namespace fs = std::filesystem;

struct UploadOptions {
  std::string runDir;
  std::string url;
};

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int upload(const UploadOptions& o) {
  const fs::path dir(o.runDir);
  if (!fs::is_regular_file(dir / "report.json")) {
    std::cerr << "error: " << (dir / "report.json").string() << ": no such file: not a run folder\n";
    return kExitBadInput;
  }
  const char* token = std::getenv("SHADOWBENCH_TOKEN");
  if (!token || !*token) {
    std::cerr << "error: upload: SHADOWBENCH_TOKEN is not set: the service takes uploads with its bearer token\n";
    return kExitBadInput;
  }
  httplib::MultipartFormDataItems items{{"report", bytesOf(dir / "report.json"), "report.json", "application/json"}};
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string rel = fs::relative(e.path(), dir).generic_string();
    // Temporary files of a writer still at work, and the report itself, are not artefacts.
    if (rel == "report.json" || rel.find(".tmp") != std::string::npos) continue;
    items.push_back({"artefact", bytesOf(e.path()), rel, "application/octet-stream"});
  }
  httplib::Client client(o.url);
  client.set_read_timeout(300, 0);
  client.set_write_timeout(300, 0);
  httplib::Headers headers{{"Authorization", std::string("Bearer ") + token}};
  httplib::Result r = client.Post("/api/runs", headers, items);
  if (!r) {
    std::cerr << "error: upload: " << o.url << ": " << httplib::to_string(r.error()) << "\n";
    return kExitStoreError;
  }
  if (r->status != 201) {
    std::cerr << "error: upload: " << o.url << " answered " << r->status << ": " << r->body << "\n";
    return r->status == 409 ? kExitOk : r->status >= 500 ? kExitStoreError : kExitBadInput;
  }
  std::cout << "uploaded " << o.runDir << " (" << items.size() << " files) to " << o.url << ": " << r->body << "\n";
  return kExitOk;
}

}  // namespace

Command addUploadCommand(CLI::App& app) {
  auto o = std::make_shared<UploadOptions>();
  CLI::App* sub = app.add_subcommand("upload", "Send a finished run folder to a shadowbench service (SHADOWBENCH_TOKEN)");
  sub->add_option("run_dir", o->runDir, "The run folder (report.json and the files beside it)")->required();
  sub->add_option("--to", o->url, "The service, e.g. http://ci-results:8080")->required();
  return {sub, [o] { return upload(*o); }};
}

}  // namespace sb::cli
