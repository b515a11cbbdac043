#include <catch2/catch.hpp>

#include "geom/error.hpp"
#include "geom/rational.hpp"

using stabgeom::Error;
using stabgeom::parse_rational;
using stabgeom::Q;

namespace {
Q parse(const char* s) { return parse_rational(s, "test"); }

std::string error_of(const std::string& text) {
  try {
    parse_rational(text, "argument 3");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("parse_rational reads integers, fractions and decimals exactly", "[geom][rational]") {
  CHECK(parse("-7") == Q(-7));
  CHECK(parse("+12") == Q(12));
  CHECK(parse("3/2") == Q(3, 2));
  CHECK(parse("-10/4") == Q(-5, 2));
  CHECK(parse("0.125") == Q(1, 8));
  CHECK(parse(".5") == Q(1, 2));
  CHECK(parse("5.") == Q(5));
  CHECK(parse("1e-3") == Q(1, 1000));
  CHECK(parse("2.5e+4") == Q(25000));
  CHECK(parse("2.5E4") == Q(25000));
  CHECK(parse("-0") == Q(0));
}

TEST_CASE("parse_rational does not pass through double", "[geom][rational]") {
  // 0.1 is not a double; the exact value is 1/10.
  CHECK(parse("0.1") == Q(1, 10));
  CHECK(parse("0.1") != Q(0.1));
  // Far outside the double range, still exact.
  Q big = parse("1e400");
  Q tiny = parse("1e-400");
  CHECK(big * tiny == 1);
  CHECK(parse("123456789012345678901234567890") ==
        Q(stabgeom::Z("123456789012345678901234567890")));
}

TEST_CASE("to_string and parse_rational round-trip", "[geom][rational]") {
  for (const char* s : {"0", "-7", "3/2", "-22/7", "1/1000000000000000000000"})
    CHECK(stabgeom::to_string(parse(s)) == s);
}

TEST_CASE("parse_rational names the place, what was read and what was expected",
          "[geom][rational][errors]") {
  const std::string form = "expected an exact rational such as -7, 3/2, 0.125, .5, 1e-3 or 2.5e+4";
  CHECK(error_of("1x") == "argument 3: unexpected character 'x' (read \"1x\"; " + form + ") [bad-number]");
  CHECK(error_of("x") == "argument 3: unexpected character 'x' (read \"x\"; " + form + ") [bad-number]");
  // A Unicode minus (pasted from a paper) is named whole, with what to type instead; a
  // stray byte is named as a byte, never echoed alone.
  CHECK(error_of("\u22122") == "argument 3: unexpected character '\u2212' (a dash, not the ASCII minus sign '-') (read \"\u22122\"; " +
                                  form + ") [bad-number]");
  CHECK(error_of("1\xff") == "argument 3: unexpected byte 0xFF (not UTF-8 text) (read \"1\xff\"; " + form + ") [bad-number]");
  CHECK(error_of("3\u00b5") == "argument 3: unexpected character '\u00b5' (read \"3\u00b5\"; " + form + ") [bad-number]");
  CHECK(error_of("") == "argument 3: empty text is not a number (" + form + ") [bad-number]");
  CHECK(error_of("-") == "argument 3: a sign alone is not a number (read \"-\"; " + form + ") [bad-number]");
  CHECK(error_of(".") == "argument 3: no digits (read \".\"; " + form + ") [bad-number]");
  CHECK(error_of("1e") == "argument 3: the exponent has no digits (read \"1e\"; " + form + ") [bad-number]");
  CHECK(error_of("1/") == "argument 3: a fraction needs only digits after '/' (read \"1/\"; " + form + ") [bad-number]");
  CHECK(error_of("1.5/2") == "argument 3: unexpected character '/' (read \"1.5/2\"; " + form + ") [bad-number]");
  CHECK(error_of(" 1") == "argument 3: unexpected character ' ' (read \" 1\"; " + form + ") [bad-number]");
  CHECK(error_of("3/0") ==
        "argument 3: the denominator is zero (read \"3/0\"; expected a non-zero denominator) [zero-denominator]");
  CHECK(error_of("1e100001") ==
        "argument 3: the decimal exponent is out of range (read \"1e100001\"; expected |exponent| <= 100000) [number-too-large]");
  CHECK(error_of("1e99999999") ==
        "argument 3: the exponent is too large (read \"1e99999999\"; expected |exponent| <= 100000) [number-too-large]");
  CHECK(error_of(std::string(10001, '1')).find("[number-too-large]") != std::string::npos);
}

TEST_CASE("to_enclosure encloses the exact value and refuses out-of-range values",
          "[geom][rational]") {
  double lo = 0, hi = 0;
  REQUIRE(stabgeom::to_enclosure(parse("1/3"), lo, hi));
  CHECK(Q(lo) < Q(1, 3));
  CHECK(Q(1, 3) < Q(hi));
  REQUIRE(stabgeom::to_enclosure(parse("-0.75"), lo, hi));  // representable: a point
  CHECK(lo == -0.75);
  CHECK(hi == -0.75);
  CHECK_FALSE(stabgeom::to_enclosure(parse("1e-400"), lo, hi));
  CHECK_FALSE(stabgeom::to_enclosure(parse("1e400"), lo, hi));
}

TEST_CASE("simplest_between finds the least denominator in an interval", "[rational]") {
  using stabgeom::fraction;
  using stabgeom::simplest_between;
  CHECK(simplest_between(fraction(1, 3), fraction(1, 2)) == fraction(1, 2));
  CHECK(simplest_between(fraction(3, 10), fraction(4, 10)) == fraction(1, 3));
  CHECK(simplest_between(fraction(-4, 10), fraction(-3, 10)) == fraction(-1, 3));
  CHECK(simplest_between(fraction(-1, 7), fraction(5, 3)) == 0);
  CHECK(simplest_between(fraction(22, 7), fraction(22, 7)) == fraction(22, 7));
  CHECK(simplest_between(Q(3), fraction(7, 2)) == 3);
  // pi's convergent 355/113 is the simplest in a tight interval around it.
  CHECK(simplest_between(fraction(3141592, 1000000), fraction(3141593, 1000000)) == fraction(355, 113));
  // Brute force on small intervals: no smaller denominator fits.
  for (long a = -30; a <= 30; ++a)
    for (long w = 1; w <= 5; ++w) {
      const Q lo = fraction(a, 17), hi = fraction(a + w, 19);
      if (hi < lo) continue;
      const Q r = simplest_between(lo, hi);
      CHECK(lo <= r);
      CHECK(r <= hi);
      bool smaller = false;
      for (long d = 1; d < r.get_den().get_si(); ++d)
        for (long n = -40 * d; n <= 40 * d; ++n) smaller = smaller || (lo <= fraction(n, d) && fraction(n, d) <= hi);
      CHECK_FALSE(smaller);
    }
}
