#include "service_fixture.h"

#include "sample_results.h"


namespace sb::service::test {

void ServiceTest::SetUp() {
  store = store::Store::open(store::test::freshUri(GetParam()));
  options.port = 0;
  options.token = kToken;
  options.maxUploadBytes = 1 << 20;
  service = std::make_unique<Service>(*store, options);
  port = service->bind();
  thread = std::thread([this] { service->serve(); });
}

void ServiceTest::TearDown() {
  service->stop();
  thread.join();
}

std::string ServiceTest::report(const std::string& runId, int night, double shadowsMs, int scenarios) {
  RunInfo run = sampleRun();
  run.id = runId;
  run.group = runId;
  run.start = run.end = utcIso(1793491200 + static_cast<std::time_t>(night) * 3600);  // 2026-11-01, an hour a night
  run.exitCode = 0;
  std::vector<ScenarioResult> results = sampleResults();
  results.resize(std::min<size_t>(results.size(), static_cast<size_t>(scenarios)));
  for (ScenarioResult& r : results) {
    r.passes["shadows"].samplesMs = {shadowsMs, shadowsMs, shadowsMs * 1.05, shadowsMs * 1.1};
    r.passes["shadows"].medianMs = shadowsMs * 1.05;
  }
  return reportJson(run, results).dump();
}

httplib::Client ServiceTest::client() const {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(30, 0);
  return c;
}

httplib::Result ServiceTest::upload(const std::string& report, const httplib::MultipartFormDataItems& artefacts, const std::string& token) {
  httplib::MultipartFormDataItems items{{"report", report, "report.json", "application/json"}};
  items.insert(items.end(), artefacts.begin(), artefacts.end());
  httplib::Headers headers;
  if (!token.empty()) headers.emplace("Authorization", "Bearer " + token);
  return client().Post("/api/runs", headers, items);
}

}  // namespace sb::service::test
