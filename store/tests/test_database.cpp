// The SQL layer behaves the same on both backends: each test runs once per backend.
#include "database.h"
#include "test_backends.h"

#include <atomic>
#include <bit>
#include <cfloat>
#include <cstdint>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace sb::store {
namespace {

std::unique_ptr<Database> open(test::Backend b, const std::string& uri) {
  return b == test::Backend::Sqlite ? openSqlite(uri) : openPostgres(uri);
}

class DatabaseTest : public ::testing::TestWithParam<test::Backend> {
 protected:
  void SetUp() override {
    uri = test::freshUri(GetParam());
    db = open(GetParam(), uri);
  }

  std::string blobType() const { return db->dialect() == Dialect::Sqlite ? "BLOB" : "BYTEA"; }
  std::string idType() const { return db->dialect() == Dialect::Sqlite ? "INTEGER PRIMARY KEY" : "BIGSERIAL PRIMARY KEY"; }
  int64_t count(Database& on, const std::string& table) { return on.query("SELECT COUNT(*) FROM " + table).at(0).integer(0); }

  std::string uri;
  std::unique_ptr<Database> db;
};

TEST_P(DatabaseTest, DialectIsTheBackend) {
  EXPECT_EQ(db->dialect(), GetParam() == test::Backend::Sqlite ? Dialect::Sqlite : Dialect::Postgres);
}

TEST_P(DatabaseTest, NullsRoundTrip) {
  db->script("CREATE TABLE t (i BIGINT, d DOUBLE PRECISION, s TEXT, b " + blobType() + ")");
  db->exec("INSERT INTO t (i, d, s, b) VALUES ($1, $2, $3, $4)", {Value{}, Value{}, Value{}, Value{}});
  std::vector<Row> rows = db->query("SELECT i, d, s, b FROM t");
  ASSERT_EQ(rows.size(), 1u);
  for (size_t c = 0; c < 4; ++c) EXPECT_TRUE(rows[0].isNull(c)) << "column " << c;
  EXPECT_EQ(rows[0].optionalReal(1), std::nullopt);
  EXPECT_EQ(rows[0].text(2), "");
  EXPECT_EQ(db->query("SELECT COUNT(*) FROM t WHERE s IS NULL AND b IS NULL").at(0).integer(0), 1);
}

TEST_P(DatabaseTest, IntegersRoundTripToTheirExtremes) {
  db->script("CREATE TABLE t (n BIGINT, i BIGINT)");
  const int64_t values[] = {std::numeric_limits<int64_t>::min(), -1, 0, 1, 1LL << 53 | 1, std::numeric_limits<int64_t>::max()};
  for (int64_t i = 0; i < 6; ++i) db->exec("INSERT INTO t (n, i) VALUES ($1, $2)", {i, values[i]});
  std::vector<Row> rows = db->query("SELECT i FROM t ORDER BY n");
  ASSERT_EQ(rows.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    ASSERT_TRUE(std::holds_alternative<int64_t>(rows[k].values[0])) << k;
    EXPECT_EQ(rows[k].integer(0), values[k]);
    // Bound as a value, an extreme finds its row exactly.
    EXPECT_EQ(db->query("SELECT n FROM t WHERE i = $1", {values[k]}).at(0).integer(0), static_cast<int64_t>(k));
  }
}

TEST_P(DatabaseTest, DoublesRoundTripBitExactly) {
  db->script("CREATE TABLE t (n BIGINT, d DOUBLE PRECISION)");
  const double values[] = {0.1, 0.1 + 0.2, 1.0 / 3.0, 1e-300, DBL_MIN, DBL_TRUE_MIN, DBL_MAX, -DBL_MAX, 3.141592653589793, -2.5, 0.0, 1e15 + 0.3};
  const int64_t n = sizeof values / sizeof values[0];
  for (int64_t i = 0; i < n; ++i) db->exec("INSERT INTO t (n, d) VALUES ($1, $2)", {i, values[i]});
  std::vector<Row> rows = db->query("SELECT d FROM t ORDER BY n");
  ASSERT_EQ(rows.size(), static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    ASSERT_TRUE(std::holds_alternative<double>(rows[i].values[0])) << i;
    EXPECT_EQ(std::bit_cast<uint64_t>(rows[i].real(0)), std::bit_cast<uint64_t>(values[i])) << values[i];
    EXPECT_EQ(db->query("SELECT n FROM t WHERE d = $1", {values[i]}).size(), 1u) << values[i];
  }
}

TEST_P(DatabaseTest, TextRoundTripsVerbatim) {
  db->script("CREATE TABLE t (n BIGINT, s TEXT)");
  const std::string values[] = {"", "it's \"quoted\" `back` \\slashed\\", "ünïcödé ✓ 日本語 🎉", "line one\nline two\r\n\ttabbed", " padded  "};
  for (int64_t i = 0; i < 5; ++i) db->exec("INSERT INTO t (n, s) VALUES ($1, $2)", {i, values[i]});
  std::vector<Row> rows = db->query("SELECT s FROM t ORDER BY n");
  ASSERT_EQ(rows.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(std::holds_alternative<std::string>(rows[i].values[0])) << i;  // "" is text, not NULL
    EXPECT_EQ(rows[i].text(0), values[i]);
    EXPECT_EQ(db->query("SELECT n FROM t WHERE s = $1", {values[i]}).size(), 1u) << values[i];
  }
}

TEST_P(DatabaseTest, BlobsRoundTripWithZeroBytes) {
  db->script("CREATE TABLE t (n BIGINT, b " + blobType() + ")");
  Blob everyByte;
  for (int i = 0; i < 256; ++i) everyByte.bytes.push_back(static_cast<uint8_t>(i));
  const Blob values[] = {Blob{{0, 1, 0, 0, 255, 0}}, everyByte, Blob{{0}}};
  for (int64_t i = 0; i < 3; ++i) db->exec("INSERT INTO t (n, b) VALUES ($1, $2)", {i, values[i]});
  std::vector<Row> rows = db->query("SELECT b FROM t ORDER BY n");
  ASSERT_EQ(rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(rows[i].blob(0), values[i]) << i;
  EXPECT_EQ(db->query("SELECT n FROM t WHERE b = $1", {everyByte}).at(0).integer(0), 1);
}

// An empty file is an artefact of zero bytes, not a missing one.
TEST_P(DatabaseTest, EmptyBlobIsNotNull) {
  db->script("CREATE TABLE t (b " + blobType() + ")");
  db->exec("INSERT INTO t (b) VALUES ($1)", {Blob{}});
  std::vector<Row> rows = db->query("SELECT b FROM t");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_FALSE(rows[0].isNull(0));
  EXPECT_TRUE(rows[0].blob(0).bytes.empty());
}

TEST_P(DatabaseTest, ParametersAreNeverSpliced) {
  db->script("CREATE TABLE t (n BIGINT, s TEXT)");
  const std::string evil = "'); DROP TABLE t; --";
  db->exec("INSERT INTO t (n, s) VALUES ($1, $2)", {int64_t{1}, evil});
  db->exec("INSERT INTO t (n, s) VALUES ($1, $2)", {int64_t{2}, std::string("$1 and $2")});
  // A placeholder inside a literal is the literal's text, not a parameter.
  db->exec("INSERT INTO t (n, s) VALUES ($1, 'costs $2')", {int64_t{3}});
  std::vector<Row> rows = db->query("SELECT s FROM t ORDER BY n");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].text(0), evil);
  EXPECT_EQ(rows[1].text(0), "$1 and $2");
  EXPECT_EQ(rows[2].text(0), "costs $2");
  EXPECT_EQ(db->query("SELECT n FROM t WHERE s = $1", {evil}).at(0).integer(0), 1);
}

TEST_P(DatabaseTest, InsertReturningGivesTheNewId) {
  db->script("CREATE TABLE r (id " + idType() + ", name TEXT NOT NULL)");
  int64_t first = db->query("INSERT INTO r (name) VALUES ($1) RETURNING id", {std::string("a")}).at(0).integer(0);
  int64_t second = db->query("INSERT INTO r (name) VALUES ($1) RETURNING id", {std::string("b")}).at(0).integer(0);
  EXPECT_GT(second, first);
  EXPECT_EQ(db->query("SELECT name FROM r WHERE id = $1", {second}).at(0).text(0), "b");
}

TEST_P(DatabaseTest, TransactionNotDoneLeavesNothing) {
  db->script("CREATE TABLE t (n BIGINT)");
  {
    Transaction tx(*db);
    db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{1}});
    db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{2}});
    EXPECT_EQ(count(*db, "t"), 2);
  }
  EXPECT_EQ(count(*db, "t"), 0);
  // The connection is out of the transaction: the next one starts cleanly.
  Transaction again(*db);
  db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{3}});
  again.done();
  EXPECT_EQ(count(*db, "t"), 1);
}

TEST_P(DatabaseTest, TransactionDoneKeepsItsRows) {
  db->script("CREATE TABLE t (n BIGINT)");
  {
    Transaction tx(*db);
    db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{1}});
    db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{2}});
    tx.done();
  }
  EXPECT_EQ(count(*db, "t"), 2);
  EXPECT_EQ(count(*open(GetParam(), uri), "t"), 2);
}

TEST_P(DatabaseTest, FailingStatementNamesIt) {
  try {
    db->query("SELECT missing_column FROM no_such_table_here WHERE n = $1", {int64_t{1}});
    FAIL() << "no DatabaseError";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_table_here"), std::string::npos) << e.what();
  }
  try {
    db->script("CREATE TABLE ok (n BIGINT); CREATE TABLE broken_script_table (n NOSUCHTYPE(");
    FAIL() << "no DatabaseError";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("broken_script_table"), std::string::npos) << e.what();
  }
  // A failure leaves the connection usable.
  EXPECT_EQ(db->query("SELECT 1 + 1").at(0).integer(0), 2);
}

TEST_P(DatabaseTest, UniqueViolationThrows) {
  db->script("CREATE TABLE t (k TEXT PRIMARY KEY, v BIGINT)");
  db->exec("INSERT INTO t (k, v) VALUES ($1, $2)", {std::string("key"), int64_t{1}});
  EXPECT_THROW(db->exec("INSERT INTO t (k, v) VALUES ($1, $2)", {std::string("key"), int64_t{2}}), DatabaseError);
  EXPECT_EQ(db->query("SELECT v FROM t WHERE k = $1", {std::string("key")}).at(0).integer(0), 1);
  // An exception inside a Transaction rolls the whole of it back.
  try {
    Transaction tx(*db);
    db->exec("INSERT INTO t (k, v) VALUES ($1, $2)", {std::string("other"), int64_t{3}});
    db->exec("INSERT INTO t (k, v) VALUES ($1, $2)", {std::string("key"), int64_t{4}});
    tx.done();
    FAIL() << "no DatabaseError";
  } catch (const DatabaseError&) {
  }
  EXPECT_EQ(count(*db, "t"), 1);
}

TEST_P(DatabaseTest, ConnectionsSeeEachOthersCommittedRows) {
  db->script("CREATE TABLE t (n BIGINT)");
  std::unique_ptr<Database> other = open(GetParam(), uri);
  db->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{1}});
  EXPECT_EQ(count(*other, "t"), 1);
  {
    Transaction tx(*other);
    other->exec("INSERT INTO t (n) VALUES ($1)", {int64_t{2}});
    EXPECT_EQ(count(*db, "t"), 1);  // not yet committed
    tx.done();
  }
  EXPECT_EQ(count(*db, "t"), 2);
}

TEST_P(DatabaseTest, WhereNamesTheDatabaseWithoutItsPassword) {
  if (GetParam() == test::Backend::Sqlite) {
    EXPECT_EQ(db->where(), uri);
    return;
  }
  // The test server trusts every connection, so a password is accepted and ignored.
  std::string withPassword = uri;
  withPassword.insert(withPassword.find('@'), ":s3cret-word");
  std::unique_ptr<Database> secret = open(GetParam(), withPassword);
  EXPECT_EQ(secret->where(), uri);
}

TEST_P(DatabaseTest, UnreachableDatabaseThrowsNamingIt) {
  // Nothing listens on port 1; a password may come in the user information or as a parameter.
  const std::vector<std::string> bad = GetParam() == test::Backend::Sqlite
                                           ? std::vector<std::string>{"/nonexistent-folder/store.sqlite"}
                                           : std::vector<std::string>{"postgresql://someone:s3cret-word@127.0.0.1:1/nothing",
                                                                      "postgresql://someone@127.0.0.1:1/nothing?password=s3cret-word"};
  for (const std::string& where : bad) {
    try {
      open(GetParam(), where);
      ADD_FAILURE() << "no DatabaseError for " << where;
    } catch (const DatabaseError& e) {
      std::string what = e.what();
      EXPECT_NE(what.find(GetParam() == test::Backend::Sqlite ? "/nonexistent-folder/store.sqlite" : "127.0.0.1:1/nothing"), std::string::npos)
          << what;
      EXPECT_EQ(what.find("s3cret"), std::string::npos) << what;
    }
  }
}

SB_STORE_BACKENDS(DatabaseTest);

}  // namespace
}  // namespace sb::store

namespace sb::store {
namespace {

// The shards of a nightly open a new SQLite store at the same moment. Switching the file to WAL needs
// its write lock; a connection that lost that race holding a read lock got "database is locked" at
// once, since SQLite skips the busy handler where waiting could deadlock (e2e.store_sqlite under ASan
// hit it). The open retries within the busy timeout instead.
TEST(SqliteOpen, ConnectionsOpeningANewFileAtOnceAllSucceed) {
  constexpr int kThreads = 4;
  for (int round = 0; round < 25; ++round) {
    const std::string path = test::freshUri(test::Backend::Sqlite);
    std::atomic<int> ready{0};
    std::mutex mutex;
    std::vector<std::string> errors;
    std::vector<std::string> modes;
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&] {
        ++ready;
        while (ready.load() < kThreads) std::this_thread::yield();
        try {
          std::unique_ptr<Database> db = openSqlite(path);
          const std::string mode = db->query("PRAGMA journal_mode").at(0).text(0);
          std::lock_guard lock(mutex);
          modes.push_back(mode);
        } catch (const std::exception& e) {
          std::lock_guard lock(mutex);
          errors.push_back(e.what());
        }
      });
    }
    for (std::thread& t : threads) t.join();
    ASSERT_TRUE(errors.empty()) << "round " << round << ": " << errors.front();
    for (const std::string& m : modes) EXPECT_EQ(m, "wal");
  }
}

}  // namespace
}  // namespace sb::store
