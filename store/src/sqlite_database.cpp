// SQLite through its C API. The store's statements use $1, $2, ...; SQLite reads "$1" as a named
// parameter, so each is rewritten to the numbered form ?1, which binds by that number.
#include "database.h"

#include <sqlite3.h>

#include <cctype>
#include <chrono>
#include <thread>
#include <unordered_map>

namespace sb::store {

namespace {

// Shards of one nightly write to the same file: a writer waits this long for another's transaction.
constexpr int kBusyTimeoutMs = 30000;

std::string numbered(const std::string& sql) {
  std::string out;
  out.reserve(sql.size());
  char quote = 0;
  for (size_t i = 0; i < sql.size(); ++i) {
    char c = sql[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '$' && i + 1 < sql.size() && std::isdigit(static_cast<unsigned char>(sql[i + 1]))) {
      c = '?';
    }
    out += c;
  }
  return out;
}

class SqliteDatabase : public Database {
 public:
  explicit SqliteDatabase(std::string path) : mPath(std::move(path)) {
    int rc = sqlite3_open_v2(mPath.c_str(), &mDb, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
    if (rc != SQLITE_OK) {
      std::string why = mDb ? sqlite3_errmsg(mDb) : sqlite3_errstr(rc);
      sqlite3_close(mDb);
      throw DatabaseError(mPath + ": cannot open the SQLite store: " + why);
    }
    sqlite3_extended_result_codes(mDb, 1);
    sqlite3_busy_timeout(mDb, kBusyTimeoutMs);
    try {
      configure();
    } catch (...) {
      sqlite3_close_v2(mDb);  // the destructor of an object whose constructor threw does not run
      throw;
    }
  }
  ~SqliteDatabase() override {
    for (auto& [sql, st] : mStatements) sqlite3_finalize(st);
    sqlite3_close_v2(mDb);
  }

  Dialect dialect() const override { return Dialect::Sqlite; }
  std::string where() const override { return mPath; }

  std::vector<Row> query(const std::string& sql, const std::vector<Value>& params) override {
    sqlite3_stmt* st = prepared(sql);
    // Reset when done, however it ends, so the cached statement is ready for the next call and holds
    // no read lock meanwhile.
    struct Reset {
      sqlite3_stmt* s;
      ~Reset() {
        sqlite3_reset(s);
        sqlite3_clear_bindings(s);
      }
    } reset{st};
    for (size_t i = 0; i < params.size(); ++i) bind(st, static_cast<int>(i + 1), params[i], sql);
    std::vector<Row> rows;
    for (;;) {
      int rc = sqlite3_step(st);
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) fail(sql);
      Row row;
      int n = sqlite3_column_count(st);
      row.values.reserve(static_cast<size_t>(n));
      for (int c = 0; c < n; ++c) row.values.push_back(column(st, c));
      rows.push_back(std::move(row));
    }
    return rows;
  }

  // WAL: readers never block the writer and a killed writer leaves the file consistent; NORMAL
  // synchronisation is durable in WAL mode except for the last transactions before a power loss.
  // Switching a new file to WAL takes its write lock. When the shards of a nightly open a new store at
  // once, a connection that lost that race while holding a read lock gets SQLITE_BUSY at once: SQLite
  // skips the busy handler where waiting could deadlock. It tries again, within the busy timeout.
  void configure() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kBusyTimeoutMs);
    for (;;) {
      const int rc = sqlite3_exec(mDb, "PRAGMA journal_mode = WAL", nullptr, nullptr, nullptr);
      if (rc == SQLITE_OK) break;
      if ((rc & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() > deadline) fail("PRAGMA journal_mode = WAL");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    script("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;");
  }

  void script(const std::string& sql) override {
    char* err = nullptr;
    if (sqlite3_exec(mDb, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string why = err ? err : sqlite3_errmsg(mDb);
      sqlite3_free(err);
      throw DatabaseError(mPath + ": " + why + " in: " + sqlExcerpt(sql));
    }
  }

  void begin() override { script("BEGIN IMMEDIATE"); }
  void commit() override { script("COMMIT"); }
  void rollback() override { script("ROLLBACK"); }

 private:
  // A scenario's hundreds of inserts repeat a handful of statements: each is compiled once per
  // connection. The cache is bounded, as a history builds a statement for its number of runs.
  sqlite3_stmt* prepared(const std::string& sql) {
    if (auto it = mStatements.find(sql); it != mStatements.end()) return it->second;
    sqlite3_stmt* st = nullptr;
    const std::string text = numbered(sql);
    if (sqlite3_prepare_v2(mDb, text.c_str(), static_cast<int>(text.size()), &st, nullptr) != SQLITE_OK) fail(sql);
    if (mStatements.size() >= kMaxCachedStatements) {
      for (auto& [s, old] : mStatements) sqlite3_finalize(old);
      mStatements.clear();
    }
    mStatements.emplace(sql, st);
    return st;
  }

  [[noreturn]] void fail(const std::string& sql) const {
    throw DatabaseError(mPath + ": " + sqlite3_errmsg(mDb) + " in: " + sqlExcerpt(sql));
  }

  void bind(sqlite3_stmt* st, int i, const Value& v, const std::string& sql) const {
    int rc = SQLITE_OK;
    if (std::holds_alternative<std::monostate>(v)) {
      rc = sqlite3_bind_null(st, i);
    } else if (const auto* n = std::get_if<int64_t>(&v)) {
      rc = sqlite3_bind_int64(st, i, *n);
    } else if (const auto* d = std::get_if<double>(&v)) {
      rc = sqlite3_bind_double(st, i, *d);
    } else if (const auto* s = std::get_if<std::string>(&v)) {
      rc = sqlite3_bind_text64(st, i, s->data(), s->size(), SQLITE_TRANSIENT, SQLITE_UTF8);
    } else {
      const Blob& b = std::get<Blob>(v);
      // An empty vector's data() may be null, which SQLite would bind as NULL, not as zero bytes.
      rc = b.bytes.empty() ? sqlite3_bind_zeroblob(st, i, 0) : sqlite3_bind_blob64(st, i, b.bytes.data(), b.bytes.size(), SQLITE_TRANSIENT);
    }
    if (rc != SQLITE_OK) fail(sql);
  }

  static Value column(sqlite3_stmt* st, int c) {
    switch (sqlite3_column_type(st, c)) {
      case SQLITE_INTEGER: return static_cast<int64_t>(sqlite3_column_int64(st, c));
      case SQLITE_FLOAT: return sqlite3_column_double(st, c);
      case SQLITE_TEXT: {
        const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(st, c));
        return std::string(p, static_cast<size_t>(sqlite3_column_bytes(st, c)));
      }
      case SQLITE_BLOB: {
        const auto* p = static_cast<const uint8_t*>(sqlite3_column_blob(st, c));
        Blob b;
        b.bytes.assign(p, p + sqlite3_column_bytes(st, c));
        return b;
      }
      default: return std::monostate{};
    }
  }

  static constexpr size_t kMaxCachedStatements = 64;
  std::string mPath;
  sqlite3* mDb = nullptr;
  std::unordered_map<std::string, sqlite3_stmt*> mStatements;
};

}  // namespace

std::unique_ptr<Database> openSqlite(const std::string& path) { return std::make_unique<SqliteDatabase>(path); }

}  // namespace sb::store
