#include "test_backends.h"

#include <pqxx/pqxx>

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace sb::store::test {

namespace {

constexpr const char* kUriFileVariable = "SHADOWBENCH_TEST_POSTGRES_URI_FILE";

// Removed when the test process ends, after every test has closed its databases.
struct TemporaryFolders {
  std::vector<std::string> paths;
  ~TemporaryFolders() {
    std::error_code ignored;
    for (const std::string& p : paths) std::filesystem::remove_all(p, ignored);
  }
};

std::string freshSqlitePath() {
  static TemporaryFolders folders;
  std::string dir = ::testing::TempDir() + "shadowbench-store-XXXXXX";
  if (!mkdtemp(dir.data())) throw std::runtime_error("mkdtemp " + dir + ": " + std::strerror(errno));
  folders.paths.push_back(dir);
  return dir + "/store.sqlite";
}

// The fixture's server, as ci/postgres wrote it.
std::string serverUri() {
  const char* file = std::getenv(kUriFileVariable);
  if (!file || !*file)
    throw std::runtime_error(std::string(kUriFileVariable) +
                             " is not set: PostgreSQL tests run under the `postgres` CTest fixture (ctest -L postgres), or "
                             "after `ci/postgres start DIR` with the variable naming DIR/uri");
  std::ifstream in(file);
  std::string uri;
  if (!in || !std::getline(in, uri) || uri.empty())
    throw std::runtime_error(std::string(kUriFileVariable) + "=" + file +
                             ": no URI in it (did the `postgres` fixture's store.postgres_start, ci/postgres start, run?)");
  return uri;
}

// The same server, another database: the URI's path is the database's name.
std::string withDatabase(const std::string& uri, const std::string& name) {
  size_t scheme = uri.find("://");
  size_t authority = scheme == std::string::npos ? 0 : scheme + 3;
  size_t query = uri.find('?', authority);
  size_t path = uri.find('/', authority);
  if (path > query) path = query;
  std::string rest = query == std::string::npos ? "" : uri.substr(query);
  return uri.substr(0, path) + "/" + name + rest;
}

// Unique across the test processes ctest runs at once, and across earlier runs on a server that
// outlived them.
std::string uniqueName() {
  static std::atomic<int> counter{0};
  std::random_device random;
  return "sb_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" + std::to_string(random() % 1000000);
}

std::string freshPostgresUri() {
  const std::string server = serverUri();
  const std::string name = uniqueName();
  try {
    pqxx::connection conn(server);
    pqxx::nontransaction tx(conn);  // CREATE DATABASE refuses to run inside a transaction
    tx.exec("CREATE DATABASE " + tx.quote_name(name));
    tx.commit();
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot create a test database on " + server + ": " + e.what());
  }
  return withDatabase(server, name);
}

}  // namespace

std::string backendName(Backend b) { return b == Backend::Sqlite ? "sqlite" : "postgres"; }

std::string freshUri(Backend b) { return b == Backend::Sqlite ? freshSqlitePath() : freshPostgresUri(); }

}  // namespace sb::store::test
