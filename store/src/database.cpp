#include "database.h"

#include <cmath>

namespace sb::store {

std::string placeholders(size_t first, size_t n) {
  std::string s;
  for (size_t k = 0; k < n; ++k) s += (k ? ", $" : "$") + std::to_string(first + k);
  return s;
}

namespace {

[[noreturn]] void wrongType(size_t i, const char* wanted) {
  throw DatabaseError("column " + std::to_string(i) + ": expected " + wanted);
}

}  // namespace

std::string sqlExcerpt(const std::string& sql) { return sql.size() > 200 ? sql.substr(0, 200) + "..." : sql; }

int64_t Row::integer(size_t i) const {
  const Value& v = values.at(i);
  if (const auto* n = std::get_if<int64_t>(&v)) return *n;
  if (const auto* d = std::get_if<double>(&v); d && std::nearbyint(*d) == *d) return static_cast<int64_t>(*d);
  wrongType(i, "an integer");
}

double Row::real(size_t i) const {
  const Value& v = values.at(i);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* n = std::get_if<int64_t>(&v)) return static_cast<double>(*n);
  wrongType(i, "a number");
}

std::optional<double> Row::optionalReal(size_t i) const {
  if (isNull(i)) return std::nullopt;
  return real(i);
}

std::string Row::text(size_t i) const {
  const Value& v = values.at(i);
  if (std::holds_alternative<std::monostate>(v)) return {};
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  wrongType(i, "text");
}

const Blob& Row::blob(size_t i) const {
  if (const auto* b = std::get_if<Blob>(&values.at(i))) return *b;
  wrongType(i, "bytes");
}

}  // namespace sb::store
