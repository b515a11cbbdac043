// One way to report a user-facing error, shared by every layer.
//
// Every error a user can cause (a malformed number, a degenerate polynomial, an absurd
// size) is an `Error`: a stable id that scripts may match, the place where it was read
// ("argument 3", "claims.toml:4:7"), what was read there, the reason, and what was
// expected. Internal invariants are not errors: they use assert.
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

}  // namespace stabgeom
