// The standard atmosphere against table values computed independently from GOST
// 4401-81's defining formulas (bc -l at 30 digits, the script in the comment below).
#include <catch2/catch.hpp>

#include <cmath>

#include "aero/atmosphere.hpp"
#include "geom/error.hpp"

namespace aero = stabgeom::aero;
using stabgeom::Q;

namespace {

// bc -l, scale=30, r = 6356766, g = 9.80665, R = 287.05287, T0 = 288.15, p0 = 101325,
// L = 0.0065: Hg = r h / (r + h); T = T0 - L Hg (Hg <= 11000) or T0 - 11000 L;
// p = p0 e((g / (R L)) l(T / T0)) or p11 e(-g (Hg - 11000) / (R T11)); rho = p / (R T);
// a = sqrt(1.4 R T).
struct Row {
  double h, t, p, rho, a;
};
const Row kTable[] = {
    {0, 288.15, 101325.0, 1.225000018124288, 340.2939880260890},
    {5000, 255.6755432218035, 54048.26223756018, 0.7364286133691455, 320.5454068597440},
    {11000, 216.7735127044555, 22699.93683700411, 0.3648014368353827, 295.1535914511521},
    {12000, 216.65, 19399.42590993289, 0.3119380056781245, 295.0694935090715},
    {20000, 216.65, 5529.300573613770, 0.08890979566796657, 295.0694935090715},
};

bool close(double x, double y) { return std::abs(x - y) <= 1e-12 * std::abs(y); }

}  // namespace

TEST_CASE("the standard atmosphere reproduces the values of its defining formulas", "[aero][atmosphere]") {
  for (const auto& r : kTable) {
    INFO(r.h);
    const auto s = aero::standard_atmosphere(r.h);
    CHECK(close(s.temperature, r.t));
    CHECK(close(s.pressure, r.p));
    CHECK(close(s.density, r.rho));
    CHECK(close(s.speed_of_sound, r.a));
  }
}

TEST_CASE("the rational atmosphere agrees with the floating one to its 20 digits", "[aero][atmosphere]") {
  for (const auto& r : kTable) {
    INFO(r.h);
    const auto q = aero::standard_atmosphere_q(Q(static_cast<long>(r.h)));
    const auto d = aero::standard_atmosphere(r.h);
    CHECK(close(stabgeom::to_double(q.density), d.density));
    CHECK(close(stabgeom::to_double(q.speed_of_sound), d.speed_of_sound));
    // 20 significant digits: a denominator of at most 10^20 times the scale of the value.
    CHECK(q.density.get_den() <= mpz_class("1000000000000000000000"));
  }
  // Sea level: rho0 = p0 / (R T0) = 101325 / (287.05287 * 288.15), to 20 digits.
  CHECK(aero::standard_atmosphere_q(Q(0)).density == Q("12250000181242878329/10000000000000000000"));
}

TEST_CASE("temperature falls in the troposphere and stays at 216.65 K above it", "[aero][atmosphere]") {
  double previous = 1e9;
  for (int h = 0; h <= 11000; h += 500) {
    const double t = aero::standard_atmosphere(h).temperature;
    CHECK(t < previous);
    previous = t;
  }
  // The tropopause is at Hg = 11 km, h = 11019.1 m geometric.
  CHECK(aero::standard_atmosphere(11020).temperature == Approx(216.65).epsilon(1e-12));
  CHECK(aero::standard_atmosphere(15000).temperature == Approx(216.65).epsilon(1e-12));
}

TEST_CASE("altitudes outside the model are rejected with bad-altitude", "[aero][atmosphere]") {
  for (double h : {-2001.0, 20064.0, std::nan("")}) {
    INFO(h);
    try {
      aero::standard_atmosphere(h);
      FAIL("no error");
    } catch (const stabgeom::Error& e) {
      CHECK(e.id() == "bad-altitude");
    }
  }
  CHECK_THROWS_AS(aero::standard_atmosphere_q(Q(30000)), stabgeom::Error);
}
