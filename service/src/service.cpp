#include "shadowbench/service/service.h"

#include "dashboard.h"
#include "ingest.h"

#include "shadowbench/service/api_json.h"
#include "shadowbench/store/series.h"

#include <httplib.h>


#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace sb::service {

namespace {

constexpr const char* kJson = "application/json";

void reply(httplib::Response& res, const Reply& r) {
  res.status = r.status;
  res.set_content(r.body, kJson);
}

std::string param(const httplib::Request& req, const char* name) { return req.has_param(name) ? req.get_param_value(name) : ""; }

// The query parameters /api/series and /api/changes share.
store::FindingFilter filterFrom(const httplib::Request& req) {
  store::FindingFilter f;
  f.suite = param(req, "suite");
  f.scenarioGlob = param(req, "scenario");
  f.seriesGlob = param(req, "metric");
  f.branch = param(req, "branch");
  return f;
}

}  // namespace

bool isLoopback(const std::string& host) { return host == "127.0.0.1" || host == "::1" || host == "localhost" || host.rfind("127.", 0) == 0; }

bool sameToken(const std::string& given, const std::string& expected) {
  unsigned char diff = given.size() == expected.size() ? 0 : 1;
  for (size_t i = 0; i < given.size(); ++i) diff |= static_cast<unsigned char>(given[i] ^ expected[i % std::max<size_t>(1, expected.size())]);
  return diff == 0 && !expected.empty();
}

struct Service::Impl {
  store::Store& store;
  ServiceOptions options;
  httplib::Server server;
  std::mutex storeMutex;  // one store connection: one request at a time uses it
  std::atomic<bool> entered{false}, stopRequested{false}, finished{false};

  Impl(store::Store& s, ServiceOptions o) : store(s), options(std::move(o)) { routes(); }

  template <class F>
  void guarded(httplib::Response& res, F&& f) {
    try {
      std::lock_guard<std::mutex> lock(storeMutex);
      reply(res, f());
    } catch (const store::StoreError& e) {
      reply(res, errorReply(500, e.what()));
    } catch (const std::exception& e) {
      reply(res, errorReply(500, std::string("internal error: ") + e.what()));
    }
  }

  Reply runs(const httplib::Request& req) {
    size_t limit = 100;
    if (req.has_param("limit")) {
      try {
        limit = std::clamp<size_t>(std::stoul(param(req, "limit")), 1, 100000);
      } catch (const std::exception&) {
        return errorReply(400, "limit: expected a positive integer, got \"" + param(req, "limit") + "\"");
      }
    }
    const std::string suite = param(req, "suite"), branch = param(req, "branch"), device = param(req, "device"),
                      cpu = param(req, "cpu_model");
    Json out = Json::array();
    // Filtering after the read: limit counts the runs that match.
    for (const store::StoredRun& r : store.runs(limit * 20 + 100)) {
      if (out.size() >= limit) break;
      if (!suite.empty() && std::none_of(r.info.suites.begin(), r.info.suites.end(), [&](const std::string& s) {
            return s == suite || std::filesystem::path(s).stem() == suite;
          }))
        continue;
      if ((!branch.empty() && r.info.branch != branch) || (!device.empty() && r.info.device.name != device) ||
          (!cpu.empty() && r.info.cpuModel != cpu))
        continue;
      out.push_back(runJson(r));
    }
    return {200, out.dump()};
  }

  Reply run(const std::string& id) {
    std::optional<store::StoredRun> r = store.run(id);
    if (!r) return errorReply(404, "no run " + id);
    Json j = runJson(*r);
    Json statuses = Json::object();
    for (const auto& [name, status] : store.scenarioStatuses(id)) statuses[name] = toString(status);
    j["scenario_statuses"] = statuses;
    j["artefacts"] = store.artefactPaths(id);
    j["run_dir"] = r->runDir;
    return {200, j.dump()};
  }

  Reply series(const httplib::Request& req) {
    const store::FindingFilter f = filterFrom(req);
    const std::string device = param(req, "device");
    size_t runs = 1000;
    if (req.has_param("runs")) runs = std::clamp<size_t>(std::strtoul(param(req, "runs").c_str(), nullptr, 10), 1, 100000);
    std::vector<store::Finding> findings = store.findings(f);
    Json out = Json::array();
    for (const store::KeyedSeries& s : store::listSeries(store, f, runs, device)) {
      std::vector<store::Finding> mine;
      for (const store::Finding& x : findings)
        if (x.series == s.name && x.key == s.key) mine.push_back(x);
      out.push_back(seriesJson(s, mine));
    }
    return {200, out.dump()};
  }

  Reply changes(const httplib::Request& req) {
    store::FindingFilter f = filterFrom(req);
    f.after = param(req, "after");
    f.group = param(req, "group");
    if (!f.after.empty() && !store.run(f.after)) return errorReply(404, "after: no run " + f.after);
    return {200, findingsJson(store.findings(f)).dump()};
  }

  Reply upload(const httplib::Request& req) {
    if (options.token.empty()) return errorReply(403, "this service takes no uploads: start it with SHADOWBENCH_TOKEN set");
    const std::string auth = req.get_header_value("Authorization");
    const std::string bearer = "Bearer ";
    if (auth.rfind(bearer, 0) != 0 || !sameToken(auth.substr(bearer.size()), options.token))
      return errorReply(401, "a bearer token is required (Authorization: Bearer $SHADOWBENCH_TOKEN), and this one is missing or wrong");
    if (!req.is_multipart_form_data()) return errorReply(400, "expected multipart/form-data with a \"report\" part (report.json)");
    if (!req.has_file("report")) return errorReply(400, "missing the \"report\" part (report.json)");
    Upload u;
    u.report = req.get_file_value("report").content;
    for (const auto& [name, part] : req.files) {
      if (name == "report") continue;
      if (name != "artefact") return errorReply(400, "unknown part \"" + name + "\": expected \"report\" and \"artefact\" parts");
      u.artefacts.emplace_back(part.filename, part.content);
    }
    return ingest(store, u);
  }

  void routes() {
    server.set_payload_max_length(options.maxUploadBytes);
    server.Get("/api/runs", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { return runs(req); }); });
    server.Get(R"(/api/runs/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { return run(req.matches[1]); });
    });
    server.Get(R"(/api/runs/([^/]+)/files/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(storeMutex);
      std::string path = artefactPath(req.matches[2]);
      std::optional<std::string> bytes = path.empty() ? std::nullopt : store.artefact(req.matches[1], path);
      if (!bytes) return reply(res, errorReply(404, "run " + std::string(req.matches[1]) + " holds no file " + std::string(req.matches[2])));
      const std::string ext = std::filesystem::path(path).extension().string();
      for (const auto& [name, value] : artefactHeaders()) res.set_header(name, value);
      res.set_content(*bytes, ext == ".html" ? "text/html" : ext == ".json" ? kJson : ext == ".png" ? "image/png" : ext == ".xml" ? "application/xml"
                                                                                                                                : "application/octet-stream");
    });
    server.Get("/api/series", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { return series(req); }); });
    server.Get("/api/changes", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { return changes(req); }); });
    server.Post("/api/runs", [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { return upload(req); }); });
    for (const DashboardFile& f : dashboardFiles())
      server.Get(f.path, [&f](const httplib::Request&, httplib::Response& res) {
        for (const auto& [name, value] : dashboardHeaders()) res.set_header(name, value);
        res.set_content(f.body.data(), f.body.size(), f.contentType);
      });
  }
};

Service::Service(store::Store& store, ServiceOptions options) {
  if (!isLoopback(options.bind) && options.token.empty())
    throw ServiceError("--bind " + options.bind + ": binding beyond loopback needs a token (SHADOWBENCH_TOKEN), or anyone who can reach it could upload");
  mImpl = std::make_unique<Impl>(store, std::move(options));
}

Service::~Service() = default;

int Service::bind() {
  const ServiceOptions& o = mImpl->options;
  int port = o.port == 0 ? mImpl->server.bind_to_any_port(o.bind) : (mImpl->server.bind_to_port(o.bind, o.port) ? o.port : -1);
  if (port < 0) throw ServiceError("cannot listen on " + o.bind + ":" + std::to_string(o.port) + " (in use, or not an address of this host)");
  return port;
}

// httplib's stop() does nothing before its accept loop runs, and serve() (on its own thread) may
// still be on its way there. So: serve() says it has begun before it looks at the stop request,
// and a stop that finds it begun waits for it to end, stopping the loop once it runs.
void Service::serve() {
  mImpl->entered = true;
  if (!mImpl->stopRequested) mImpl->server.listen_after_bind();
  mImpl->finished = true;
}

void Service::stop() {
  mImpl->stopRequested = true;
  if (!mImpl->entered) return;  // serve() has not begun: it will see the request and not listen
  while (!mImpl->finished) {
    if (mImpl->server.is_running()) mImpl->server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace sb::service
