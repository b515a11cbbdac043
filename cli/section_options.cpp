#include "cli/section_options.hpp"

#include <sstream>

#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "geom/gamma.hpp"
#include "run/options.hpp"

namespace stabgeom::cli {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

int parse_index(const std::string& token, const std::string& place) {
  std::string t = token;
  if (!t.empty() && (t[0] == 'a' || t[0] == 'A')) t = t.substr(1);
  if (t.empty() || t.size() > 4 || t.find_first_not_of("0123456789") != std::string::npos)
    fail("bad-plane", place, token, "not a coefficient index", "ai or i, e.g. a0 or 0");
  return std::stoi(t);
}

}  // namespace

namespace {
geom::Section section_of(const SectionOptions& o, const std::string& command);
}

geom::Section section_from(const SectionOptions& o, const std::string& command) {
  const geom::Gamma gamma = geom::parse_gamma(o.gamma, "--gamma");
  geom::Section s = section_of(o, command);
  geom::check_gamma_size(gamma, s.degree(), "--gamma");
  s.gamma = gamma;
  return s;
}

namespace {

geom::Section section_of(const SectionOptions& o, const std::string& command) {
  if (o.plane.empty() == o.section.empty())
    fail("bad-usage", command, "", "give exactly one of --plane and --section", "--plane ai,aj --coeffs ... or --section \"p0;p1;p2\"");
  if (!o.plane.empty()) {
    const auto ij = split(o.plane, ',');
    if (ij.size() != 2) fail("bad-plane", "--plane", o.plane, "a plane names two coefficients", "ai,aj such as a0,a1");
    const int i = parse_index(ij[0], "--plane"), j = parse_index(ij[1], "--plane");
    if (o.coeffs.empty()) fail("bad-usage", "--plane", o.plane, "--plane needs --coeffs", "--coeffs c0,...,cn");
    const auto tokens = split(o.coeffs, ',');
    if (static_cast<int>(tokens.size()) - 1 > kMaxInputDegree)
      fail("degree-too-large", "--coeffs", std::to_string(tokens.size() - 1), "the degree is beyond the limit",
           "degree <= " + std::to_string(kMaxInputDegree));
    std::vector<Q> c;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
      const bool coordinate = static_cast<int>(k) == i || static_cast<int>(k) == j;
      c.push_back(coordinate && tokens[k] == "_" ? Q(0) : parse_rational(tokens[k], "--coeffs c" + std::to_string(k)));
    }
    if (i >= j) fail("bad-plane", "--plane", o.plane, "the first index must be the lower one", "ai,aj with i < j");
    if (sgn(c.back()) == 0 && j != static_cast<int>(c.size()) - 1)
      fail("zero-polynomial", "--coeffs", o.coeffs, "the leading coefficient is zero", "a non-zero cn, or the plane's aj = an");
    return geom::Section::coefficient_plane(c, i, j);
  }
  const auto parts = split(o.section, ';');
  if (parts.size() != 3)
    fail("bad-section", "--section", o.section, "a section has three polynomials", "\"p0;p1;p2\", each c0,c1,...");
  geom::Section s;
  geom::Polynomial* targets[] = {&s.p0, &s.p1, &s.p2};
  for (int k = 0; k < 3; ++k) {
    const auto tokens = split(parts[static_cast<std::size_t>(k)], ',');
    if (static_cast<int>(tokens.size()) - 1 > kMaxInputDegree)
      fail("degree-too-large", "--section p" + std::to_string(k), std::to_string(tokens.size() - 1),
           "the degree is beyond the limit", "degree <= " + std::to_string(kMaxInputDegree));
    *targets[k] = geom::parse_polynomial(tokens, "--section p" + std::to_string(k));
  }
  return s;
}

}  // namespace

geom::ParametricCurve parametric_from(const std::string& spec, const std::string& range) {
  const auto parts = split(spec, ';');
  if (parts.size() != 2 && parts.size() != 3)
    fail("bad-curve", "--parametric", spec, "a curve has two or three polynomials", "\"X;Y\" or \"X;Y;D\", each c0,c1,...");
  static const char* const names[] = {"X", "Y", "D"};
  geom::Polynomial polys[3] = {{}, {}, geom::Polynomial({Q(1)})};
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto tokens = split(parts[k], ',');
    const std::string place = std::string("--parametric ") + names[k];
    if (static_cast<int>(tokens.size()) - 1 > kMaxInputDegree)
      fail("degree-too-large", place, std::to_string(tokens.size() - 1), "the degree is beyond the limit",
           "degree <= " + std::to_string(kMaxInputDegree));
    polys[k] = geom::parse_polynomial(tokens, place);
  }
  if (polys[2].is_zero())
    fail("zero-denominator", "--parametric D", parts.size() == 3 ? parts[2] : "", "the denominator is the zero polynomial",
         "a non-zero D");
  // A constant point: X D' - X' D and Y D' - Y' D both vanish identically.
  const auto speed = [&](const geom::Polynomial& f) { return f.derivative() * polys[2] - f * polys[2].derivative(); };
  if (speed(polys[0]).is_zero() && speed(polys[1]).is_zero())
    fail("degenerate-curve", "--parametric", spec, "the curve is a single point", "X / D or Y / D not constant");
  if (range.empty()) fail("bad-usage", "--parametric", spec, "--parametric needs --range", "--range lo,hi (hi may be inf)");
  const auto ends = split(range, ',');
  if (ends.size() != 2) fail("bad-range", "--range", range, "a range has two ends", "lo,hi such as -1,1 or 0,inf");
  geom::ParametricCurve c{polys[0], polys[1], polys[2], parse_rational(ends[0], "--range lo"), std::nullopt};
  if (ends[1] != "inf") {
    c.t_hi = parse_rational(ends[1], "--range hi");
    if (!(c.t_lo < *c.t_hi)) fail("bad-range", "--range", range, "the range is empty or inverted", "lo < hi");
  }
  return c;
}

void add_section_options(CLI::App& sub, SectionOptions& o) {
  sub.add_option("--plane", o.plane, "Two coefficients as coordinates, e.g. a0,a1");
  sub.add_option("--coeffs", o.coeffs, "c0,...,cn ascending; the entries at the plane's indices may be _");
  sub.add_option("--section", o.section, "\"p0;p1;p2\": P = p0 + k1 p1 + k2 p2, each c0,c1,... ascending");
  sub.add_option("--gamma", o.gamma, "The root region: " + geom::gamma_help())
      ->capture_default_str();
  sub.add_option("--seconds", o.seconds,
                 "A time limit for the exact work (0: none); past it the command ends undecided: exit 3, [time-limit]")
      ->capture_default_str();
}

std::optional<StopDeadline> time_limit(const SectionOptions& o) {
  run::check_seconds(o.seconds);
  if (o.seconds <= 0) return std::nullopt;
  return std::optional<StopDeadline>(std::in_place, std::chrono::steady_clock::now() +
                                                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                            std::chrono::duration<double>(o.seconds)));
}

}  // namespace stabgeom::cli
