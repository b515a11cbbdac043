#include "geom/gamma.hpp"

#include <vector>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom {
namespace {

[[noreturn]] void bad(std::string_view place, std::string_view read, const std::string& reason) {
  fail("bad-gamma", place, read, reason, "hurwitz, shift:SIGMA, sector:MU (MU > 0) or disc:C,R (R > 0), exact rationals");
}

}  // namespace

Gamma Gamma::sector(const Q& mu, std::string_view place, std::string_view read) {
  const Gamma g{Kind::sector, mu, 0};
  if (sgn(mu) <= 0) bad(place, read.empty() ? std::string_view(g.spec()) : read, "the sector's slope MU must be positive");
  return g;
}

Gamma Gamma::disc(const Q& c, const Q& r, std::string_view place, std::string_view read) {
  const Gamma g{Kind::disc, c, r};
  if (sgn(r) <= 0) bad(place, read.empty() ? std::string_view(g.spec()) : read, "the disc's radius R must be positive");
  return g;
}

std::string Gamma::spec() const {
  switch (kind) {
    case Kind::hurwitz: return "hurwitz";
    case Kind::shift: return "shift:" + stabgeom::to_string(a);
    case Kind::sector: return "sector:" + stabgeom::to_string(a);
    case Kind::disc: return "disc:" + stabgeom::to_string(a) + "," + stabgeom::to_string(b);
  }
  return "hurwitz";
}

std::string Gamma::region_text() const {
  switch (kind) {
    case Kind::hurwitz: return "Re s < 0";
    case Kind::shift: return "Re s < " + stabgeom::to_string(Q(-a));
    case Kind::sector: return "Re s < 0 and |Im s| < " + stabgeom::to_string(a) + " |Re s|";
    case Kind::disc: {
      const std::string centre = sgn(a) == 0 ? "s" : sgn(a) > 0 ? "s - " + stabgeom::to_string(a) : "s + " + stabgeom::to_string(Q(-a));
      return "|" + centre + "| < " + stabgeom::to_string(b);
    }
  }
  return "Re s < 0";
}

std::string Gamma::parameter_text() const {
  switch (kind) {
    case Kind::hurwitz: return "x = omega^2 > 0";
    case Kind::shift: return "x = omega^2 > 0, s = " + stabgeom::to_string(Q(-a)) + " + j omega";
    case Kind::sector: return "x = t > 0, s = t (-1 + j " + stabgeom::to_string(a) + ")";
    case Kind::disc:
      return "x = v^2 > 0, s = " + stabgeom::to_string(a) + " + " + stabgeom::to_string(b) + " (1 + j v) / (1 - j v)";
  }
  return "x = omega^2 > 0";
}

Gamma parse_gamma(std::string_view text, std::string_view place) {
  const auto colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  auto number = [&](std::string_view t) {
    try {
      return parse_rational(t, place);
    } catch (const Error&) {
      bad(place, text, "\"" + std::string(t) + "\" is not an exact rational");
    }
  };
  if (name == "hurwitz") {
    if (colon != std::string_view::npos) bad(place, text, "hurwitz takes no parameter");
    return Gamma::hurwitz();
  }
  if (colon == std::string_view::npos || rest.empty())
    bad(place, text, name == "shift" || name == "sector" || name == "disc" ? std::string(name) + " needs its parameters after a colon"
                                                                           : "an unknown root region");
  if (name == "shift") return Gamma::shift(number(rest));
  if (name == "sector") return Gamma::sector(number(rest), place, text);
  if (name == "disc") {
    const auto comma = rest.find(',');
    if (comma == std::string_view::npos) bad(place, text, "disc needs a centre and a radius, C,R");
    return Gamma::disc(number(rest.substr(0, comma)), number(rest.substr(comma + 1)), place, text);
  }
  bad(place, text, "an unknown root region");
}

namespace {

// The images of 1, s, ..., s^n: (s - SIGMA)^k, or L^k M^(n - k) with L = (C + R) + (R - C) z
// and M = 1 - z. Point tests call hurwitz_image thousands of times with one Γ and one n,
// so the last basis is kept (per thread).
const std::vector<Polynomial>& image_basis(const Gamma& gamma, int n) {
  struct Basis {
    Gamma gamma;
    int n = -1;
    std::vector<Polynomial> of;
  };
  thread_local Basis last;
  if (last.n == n && last.gamma == gamma) return last.of;
  last = Basis{gamma, n, {}};
  if (gamma.kind == Gamma::Kind::shift) {
    const Polynomial step({Q(-gamma.a), Q(1)});
    Polynomial power({Q(1)});
    for (int k = 0; k <= n; ++k) {
      last.of.push_back(power);
      power = power * step;
    }
    return last.of;
  }
  const Polynomial l({gamma.a + gamma.b, gamma.b - gamma.a}), m({Q(1), Q(-1)});
  std::vector<Polynomial> m_pow{Polynomial({Q(1)})};
  for (int k = 1; k <= n; ++k) m_pow.push_back(m_pow.back() * m);
  Polynomial l_pow({Q(1)});
  for (int k = 0; k <= n; ++k) {
    last.of.push_back(l_pow * m_pow[static_cast<std::size_t>(n - k)]);
    l_pow = l_pow * l;
  }
  return last.of;
}

}  // namespace

Polynomial hurwitz_image(const Polynomial& p, const Gamma& gamma, int n) {
  STABGEOM_CHECK(gamma.kind == Gamma::Kind::shift || gamma.kind == Gamma::Kind::disc, "only shift and disc have a Hurwitz image");
  STABGEOM_CHECK(n >= p.degree(), "the degree covers the polynomial");
  // For the shift the basis does not depend on n: use the polynomial's own degree.
  const std::vector<Polynomial>& basis = image_basis(gamma, gamma.kind == Gamma::Kind::shift ? p.degree() : n);
  std::vector<Q> out(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= p.degree(); ++k) {
    if (sgn(p[k]) == 0) continue;
    const Polynomial& b = basis[static_cast<std::size_t>(k)];
    for (int i = 0; i <= b.degree(); ++i) out[static_cast<std::size_t>(i)] += p[k] * b[i];
  }
  return Polynomial(std::move(out));
}

bool is_gamma_stable(const Polynomial& p, const Gamma& gamma) {
  switch (gamma.kind) {
    case Gamma::Kind::hurwitz: return is_hurwitz(p);
    case Gamma::Kind::sector: return is_sector_stable(p, gamma.a);
    case Gamma::Kind::shift: return is_hurwitz(hurwitz_image(p, gamma, p.degree()));
    case Gamma::Kind::disc: {
      // A root of P at C - R would be a root of the image at infinity: the degree drops.
      const Polynomial h = hurwitz_image(p, gamma, p.degree());
      return h.degree() == p.degree() && is_hurwitz(h);
    }
  }
  return false;
}

}  // namespace stabgeom::geom
