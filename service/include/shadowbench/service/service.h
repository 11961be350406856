#pragma once
// `shadowbench serve` (docs/service.md): an HTTP server over a results store. A JSON API to read
// runs, series and the history analysis's findings (docs/api.yaml), and ingest: CI runners post
// each finished run folder with a bearer token. One store connection, used by one request at a
// time.
#include "shadowbench/store/store.h"

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

namespace sb::service {

struct ServiceOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;                      // 0: a free port, which bind() returns
  std::string token;                    // what ingest needs; empty: ingest is refused
  size_t maxUploadBytes = size_t{256} << 20;  // a larger request gets 413
};

// A setting the service refuses (a non-loopback bind without a token), or a port it cannot bind.
struct ServiceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Service {
 public:
  // Throws ServiceError when `bind` is not a loopback address and no token is set: the API would
  // then take uploads from anyone who can reach it.
  Service(store::Store& store, ServiceOptions options);
  ~Service();
  int bind();   // the port bound to; throws ServiceError
  void serve();  // until stop(), from another thread
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> mImpl;
};

bool isLoopback(const std::string& host);
// Compares in time that depends on the lengths only, not on where the two first differ.
bool sameToken(const std::string& given, const std::string& expected);

}  // namespace sb::service
