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
