// PostgreSQL through libpqxx 6.4. Parameters travel as text with no declared type, so the server
// reads each as whatever its place in the statement needs: "42" serves an INTEGER and a BIGINT column
// alike, where binary parameters would have to match the column's width. Results come back as text
// too and are decoded by the column's type.
#include "database.h"

#include <pqxx/pqxx>

#include <charconv>
#include <string_view>
#include <system_error>

namespace sb::store {

namespace {

// Type OIDs, from catalog/pg_type_d.h, which only the server's development package installs.
enum Oid : pqxx::oid {
  kBytea = 17,
  kInt8 = 20,
  kInt2 = 21,
  kInt4 = 23,
  kFloat4 = 700,
  kFloat8 = 701,
  kNumeric = 1700,
};

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// The URI as messages may show it. libpq ends the user information at the first '@' before a '/',
// and its password follows the user's ':'; a password can also come as a URI query parameter or, in
// the key=value form libpq also takes, as a (perhaps quoted) value.
std::string withoutPassword(const std::string& uri) {
  std::string out = uri;
  if (size_t scheme = out.find("://"); scheme != std::string::npos) {
    size_t start = scheme + 3;
    size_t at = out.find_first_of("@/", start);
    if (at != std::string::npos && out[at] == '@') {
      size_t colon = out.find(':', start);
      if (colon < at) out.erase(colon, at - colon);
    }
  }
  static constexpr std::string_view kKey = "password=";
  for (size_t p = out.find(kKey); p != std::string::npos; p = out.find(kKey, p + 1)) {
    if (p > 0 && out[p - 1] != '?' && out[p - 1] != '&' && out[p - 1] != ' ') continue;  // sslpassword=
    size_t value = p + kKey.size();
    size_t end = value < out.size() && out[value] == '\''
                     ? out.find('\'', value + 1)
                     : out.find_first_of("& ", value) - 1;
    end = end >= out.size() ? out.size() : end + 1;
    out.replace(value, end - value, "...");
  }
  return out;
}

template <typename T>
T parsed(const char* s, size_t n, size_t column) {
  T v{};
  auto [end, ec] = std::from_chars(s, s + n, v);
  if (ec != std::errc{} || end != s + n)
    throw DatabaseError("column " + std::to_string(column) + ": cannot read '" + std::string(s, n) + "' as a number");
  return v;
}

std::string hex(const Blob& b) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s = "\\x";
  s.reserve(2 + 2 * b.bytes.size());
  for (uint8_t byte : b.bytes) {
    s += kDigits[byte >> 4];
    s += kDigits[byte & 15];
  }
  return s;
}

// The text form the server reads back to the same value: doubles in their shortest exact form
// (float8in parses it exactly), bytes in bytea's hex form. nullopt is NULL.
std::optional<std::string> text(const Value& v, size_t i) {
  if (std::holds_alternative<std::monostate>(v)) return std::nullopt;
  if (const auto* n = std::get_if<int64_t>(&v)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&v)) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, *d).ptr);
  }
  if (const auto* s = std::get_if<std::string>(&v)) {
    // libpq passes text parameters as C strings, and PostgreSQL text cannot hold a zero byte anyway.
    if (s->find('\0') != std::string::npos)
      throw DatabaseError("parameter $" + std::to_string(i + 1) + " is text with a zero byte, which PostgreSQL cannot hold (bind a Blob)");
    return *s;
  }
  return hex(std::get<Blob>(v));
}

Value decoded(const pqxx::field& f, pqxx::oid type, size_t column) {
  if (f.is_null()) return std::monostate{};
  const char* s = f.c_str();
  const size_t n = f.size();
  switch (type) {
    case kInt2:
    case kInt4:
    case kInt8: return parsed<int64_t>(s, n, column);
    // float4's text is the shortest form of the float, so read it as one to keep its value.
    case kFloat4: return static_cast<double>(parsed<float>(s, n, column));
    case kFloat8:
    case kNumeric: return parsed<double>(s, n, column);
    case kBytea: {
      pqxx::binarystring bytes(f);
      return Blob{std::vector<uint8_t>(bytes.begin(), bytes.end())};
    }
    default: return std::string(s, n);
  }
}

class PostgresDatabase : public Database {
 public:
  explicit PostgresDatabase(const std::string& uri) : mWhere(withoutPassword(uri)) {
    try {
      mConn = std::make_unique<pqxx::connection>(uri);
    } catch (const std::exception& e) {
      throw DatabaseError(mWhere + ": cannot connect to the PostgreSQL store: " + trimmed(e.what()));
    }
    // A connection pqxx reopened behind our back would be outside the transaction begin() opened,
    // and the statements after it would commit one by one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
    mConn->inhibit_reactivation(true);
#pragma GCC diagnostic pop
    // extra_float_digits > 0 makes float8 print its shortest exact form (a server may set it lower).
    script("SET client_encoding = 'UTF8'; SET client_min_messages = warning; SET extra_float_digits = 3");
  }

  Dialect dialect() const override { return Dialect::Postgres; }
  std::string where() const override { return mWhere; }

  std::vector<Row> query(const std::string& sql, const std::vector<Value>& params) override {
    try {
      std::vector<std::optional<std::string>> texts;
      texts.reserve(params.size());
      for (size_t i = 0; i < params.size(); ++i) texts.push_back(text(params[i], i));
      std::vector<const char*> args;  // nullptr is NULL to pqxx
      args.reserve(texts.size());
      for (const auto& t : texts) args.push_back(t ? t->c_str() : nullptr);
      return rows(run([&](pqxx::nontransaction& tx) { return tx.exec_params(sql, pqxx::prepare::make_dynamic_params(args)); }));
    } catch (const std::exception& e) {  // pqxx's (libpq's and the server's messages), and ours
      fail(sql, e.what());
    }
  }

  // The simple query protocol runs several statements, as one implicit transaction outside begin().
  void script(const std::string& sql) override {
    try {
      run([&](pqxx::nontransaction& tx) { return tx.exec(sql); });
    } catch (const std::exception& e) {
      fail(sql, e.what());
    }
  }

  void begin() override {
    if (mOpen) throw DatabaseError(mWhere + ": begin: a transaction is already open");
    script("BEGIN ISOLATION LEVEL READ COMMITTED");
    mOpen = true;
    mFailed = false;
  }

  // After a failed statement PostgreSQL answers COMMIT with a silent ROLLBACK: say so instead.
  void commit() override {
    if (!mOpen) throw DatabaseError(mWhere + ": commit: no transaction is open");
    if (mFailed) {
      rollback();
      throw DatabaseError(mWhere + ": commit: a statement in the transaction failed, so it was rolled back");
    }
    mOpen = false;
    script("COMMIT");
  }

  // Transaction's destructor rolls back after a failed commit too, when none is open any more.
  void rollback() override {
    if (!mOpen) return;
    mOpen = false;
    script("ROLLBACK");
  }

 private:
  [[noreturn]] void fail(const std::string& sql, const std::string& why) {
    if (mOpen) mFailed = true;
    throw DatabaseError(mWhere + ": " + trimmed(why) + " in: " + sqlExcerpt(sql));
  }

  template <typename Exec>
  pqxx::result run(Exec&& exec) {
    pqxx::nontransaction tx(*mConn);
    pqxx::result r = exec(tx);
    tx.commit();
    return r;
  }

  static std::vector<Row> rows(const pqxx::result& r) {
    const auto columns = r.columns();
    std::vector<pqxx::oid> types;
    for (pqxx::row::size_type c = 0; c < columns; ++c) types.push_back(r.column_type(c));
    std::vector<Row> out;
    out.reserve(r.size());
    for (const pqxx::row& pr : r) {
      Row row;
      row.values.reserve(columns);
      for (pqxx::row::size_type c = 0; c < columns; ++c) row.values.push_back(decoded(pr[c], types[c], c));
      out.push_back(std::move(row));
    }
    return out;
  }

  std::string mWhere;
  std::unique_ptr<pqxx::connection> mConn;
  bool mOpen = false;    // between begin() and commit() or rollback()
  bool mFailed = false;  // a statement failed since begin(): the server has aborted the transaction
};

}  // namespace

std::unique_ptr<Database> openPostgres(const std::string& uri) { return std::make_unique<PostgresDatabase>(uri); }

}  // namespace sb::store
