// Claim files in tests: a text with one passage replaced, and the refusal of a text that
// must not load.
#pragma once

#include <catch2/catch.hpp>

#include <string>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"

namespace stabgeom::test {

// `s` with its first `from` replaced by `to` (which must occur).
inline std::string edited(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

// `s` without its [scaling] table: the header and its key lines, up to a blank line or the
// next table (the table must occur). For mutants that change the weights, which the declared
// scaling would refuse at load.
inline std::string without_scaling(std::string s) {
  const auto p = s.find("[scaling]\n");
  REQUIRE(p != std::string::npos);
  std::size_t end = p + std::string("[scaling]\n").size();
  while (end < s.size() && s[end] != '\n' && s[end] != '[') {
    const auto eol = s.find('\n', end);
    end = eol == std::string::npos ? s.size() : eol + 1;
  }
  return s.erase(p, end - p);
}

// The message of the bad-claim-file error that loading `text` (as t.toml) raises; the test
// fails where it loads.
inline std::string refusal_of(const std::string& text) {
  try {
    proofs::load_claim_text(text, "t.toml");
  } catch (const Error& e) {
    CHECK(e.id() == "bad-claim-file");
    return e.what();
  }
  FAIL("the file was accepted");
  return "";
}

}  // namespace stabgeom::test
