#pragma once
// The backends every store test runs against: a SQLite file in a fresh temporary folder, and a fresh
// database on the throwaway PostgreSQL server the `postgres` CTest fixture starts (ci/postgres). Tests
// are value-parameterised on Backend; the parameter's name ("sqlite", "postgres") ends the test's
// name, which is how store/tests/CMakeLists.txt lists each half with its own labels.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace sb::store::test {

enum class Backend { Sqlite, Postgres };

std::string backendName(Backend b);

// A URI naming a new, empty database: a path to a file not yet created, or postgresql://... of a
// database just created on the fixture's server. Throws when the server's URI file
// (SHADOWBENCH_TEST_POSTGRES_URI_FILE) is missing or unreadable: a PostgreSQL test never skips.
std::string freshUri(Backend b);

inline void PrintTo(Backend b, std::ostream* os) { *os << backendName(b); }

inline std::string paramName(const ::testing::TestParamInfo<Backend>& info) { return backendName(info.param); }

}  // namespace sb::store::test

#define SB_STORE_BACKENDS(Suite)                                                                                 \
  INSTANTIATE_TEST_SUITE_P(All, Suite,                                                                           \
                           ::testing::Values(::sb::store::test::Backend::Sqlite, ::sb::store::test::Backend::Postgres), \
                           ::sb::store::test::paramName)
