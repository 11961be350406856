#pragma once
// A service on a free loopback port over a fresh store of one backend, served from its own thread,
// and the reports a runner would post to it.
#include "shadowbench/reports/report_json.h"
#include "shadowbench/service/service.h"
#include "test_backends.h"

#include <httplib.h>

#include <memory>
#include <thread>

namespace sb::service::test {

constexpr const char* kToken = "s3cret-token";

class ServiceTest : public ::testing::TestWithParam<store::test::Backend> {
 protected:
  void SetUp() override;
  void TearDown() override;
  // A finished run's report.json: `scenarios` scenarios, the shadow pass taking `shadowsMs`.
  static std::string report(const std::string& runId, int night = 1, double shadowsMs = 2.0, int scenarios = 2);
  httplib::Result upload(const std::string& report, const httplib::MultipartFormDataItems& artefacts = {},
                         const std::string& token = kToken);
  httplib::Client client() const;

  std::unique_ptr<store::Store> store;
  std::unique_ptr<Service> service;
  std::thread thread;
  int port = 0;
  ServiceOptions options;
};

}  // namespace sb::service::test
