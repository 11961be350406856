#pragma once
// The little the store needs from a SQL database, so that its queries and migrations are written once
// for SQLite and PostgreSQL: statements with numbered parameters ($1, $2, ...), rows of typed values,
// and transactions. A backend translates the placeholders to its own form.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace sb::store {

// A failure of the database itself (cannot open, constraint, lost connection), with the backend's
// message and the statement that failed.
struct DatabaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Blob {
  std::vector<uint8_t> bytes;
  bool operator==(const Blob&) const = default;
};

// NULL, an integer, a real, text or bytes: what both backends hold.
using Value = std::variant<std::monostate, int64_t, double, std::string, Blob>;

struct Row {
  std::vector<Value> values;
  bool isNull(size_t i) const { return std::holds_alternative<std::monostate>(values.at(i)); }
  int64_t integer(size_t i) const;             // an integer, or a real that holds one
  double real(size_t i) const;                 // a real or an integer
  std::optional<double> optionalReal(size_t i) const;
  std::string text(size_t i) const;            // text; "" for NULL
  const Blob& blob(size_t i) const;
};

enum class Dialect { Sqlite, Postgres };

// "$first, $first+1, ...": n numbered parameters for an IN list.
std::string placeholders(size_t first, size_t n);

// A statement as an error message quotes it: its first 200 characters.
std::string sqlExcerpt(const std::string& sql);

class Database {
 public:
  virtual ~Database() = default;
  virtual Dialect dialect() const = 0;
  // One statement; for a SELECT (or RETURNING) the rows it gives.
  virtual std::vector<Row> query(const std::string& sql, const std::vector<Value>& params = {}) = 0;
  void exec(const std::string& sql, const std::vector<Value>& params = {}) { query(sql, params); }
  // Several statements without parameters (migrations).
  virtual void script(const std::string& sql) = 0;
  // A write transaction: SQLite takes its write lock at the start (BEGIN IMMEDIATE), so two writers
  // wait for each other at once instead of failing at their first write; PostgreSQL runs it
  // SERIALIZABLE-free, in READ COMMITTED, and relies on the schema's unique keys.
  virtual void begin() = 0;
  virtual void commit() = 0;
  virtual void rollback() = 0;
  // Where the data lives, for messages: the file, or the URI without its password.
  virtual std::string where() const = 0;
};

// Commits when done() is called; rolls back when it goes out of scope first (an exception).
class Transaction {
 public:
  explicit Transaction(Database& db) : mDb(db) { mDb.begin(); }
  ~Transaction() {
    if (!mDone) {
      try {
        mDb.rollback();
      } catch (...) {  // the connection may be gone; the database rolls back an unfinished transaction
      }
    }
  }
  void done() {
    mDb.commit();
    mDone = true;
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

 private:
  Database& mDb;
  bool mDone = false;
};

// A SQLite file, created if absent, in WAL mode with a busy timeout so several shards can write to
// it at once.
std::unique_ptr<Database> openSqlite(const std::string& path);
// A postgresql:// (or postgres://) URI, as libpq takes it.
std::unique_ptr<Database> openPostgres(const std::string& uri);

}  // namespace sb::store
