// One way to report a user-facing error, shared by every layer.
//
// Every error a user can cause (a malformed number, a degenerate polynomial, an absurd
// size) is an `Error`: a stable id that scripts may match, the place where it was read
// ("argument 3", "claims.toml:4:7"), what was read there, the reason, and what was
// expected. Internal invariants are not errors: a broken one is an InternalError (a bug;
// exit 70), raised by STABGEOM_CHECK (always on, for cheap invariants) or
// STABGEOM_DEBUG_CHECK (off under NDEBUG, for expensive ones). Nothing below main catches
// an InternalError: code that catches std::exception to skip a bad point rethrows it.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace stabgeom {

class Error : public std::runtime_error {
 public:
  Error(std::string id, std::string place, std::string read, std::string reason,
        std::string expected);

  const std::string& id() const noexcept { return id_; }
  const std::string& place() const noexcept { return place_; }
  const std::string& read() const noexcept { return read_; }
  const std::string& reason() const noexcept { return reason_; }
  const std::string& expected() const noexcept { return expected_; }

 private:
  std::string id_, place_, read_, reason_, expected_;
};

// Throws an Error. The message reads
//   <place>: <reason> (read "<read>"; expected <expected>) [<id>]
// with the parenthesis left out where read and expected are empty.
[[noreturn]] void fail(std::string_view id, std::string_view place, std::string_view read,
                       std::string_view reason, std::string_view expected);

// A broken invariant of stabgeom itself: never the user's fault, never caught below main.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Throws InternalError "FILE:LINE: what (CONDITION failed)".
[[noreturn]] void internal_error(const char* file, int line, const char* condition, std::string_view what);

}  // namespace stabgeom

#define STABGEOM_CHECK(condition, what)                                                      \
  do {                                                                                       \
    if (!(condition)) ::stabgeom::internal_error(__FILE__, __LINE__, #condition, (what));    \
  } while (0)

#ifdef NDEBUG
#define STABGEOM_DEBUG_CHECK(condition, what) \
  do {                                        \
  } while (0)
#else
#define STABGEOM_DEBUG_CHECK(condition, what) STABGEOM_CHECK(condition, what)
#endif
