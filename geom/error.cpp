#include "geom/error.hpp"

#include "geom/error_ids.hpp"

namespace stabgeom {
namespace {

std::string compose(const std::string& id, const std::string& place, const std::string& read,
                    const std::string& reason, const std::string& expected) {
  std::string m = place.empty() ? reason : place + ": " + reason;
  if (!read.empty() || !expected.empty()) {
    m += " (";
    if (!read.empty()) m += "read \"" + read + "\"";
    if (!read.empty() && !expected.empty()) m += "; ";
    if (!expected.empty()) m += "expected " + expected;
    m += ")";
  }
  return m + " [" + id + "]";
}

}  // namespace

Error::Error(std::string id, std::string place, std::string read, std::string reason,
             std::string expected)
    : std::runtime_error(compose(id, place, read, reason, expected)),
      id_(std::move(id)),
      place_(std::move(place)),
      read_(std::move(read)),
      reason_(std::move(reason)),
      expected_(std::move(expected)) {
  STABGEOM_CHECK(is_error_id(id_), "an error id that is not in geom/error_ids.hpp: " + id_);
}

void fail(std::string_view id, std::string_view place, std::string_view read,
          std::string_view reason, std::string_view expected) {
  throw Error(std::string(id), std::string(place), std::string(read), std::string(reason),
              std::string(expected));
}

void internal_error(const char* file, int line, const char* condition, std::string_view what) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": " + std::string(what) + " (" + condition +
                      " failed)");
}

}  // namespace stabgeom
