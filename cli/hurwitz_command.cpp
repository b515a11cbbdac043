// stabgeom hurwitz [--json] [--gamma hurwitz|shift:SIGMA|sector:MU|disc:C,R] c0 c1 ... cn
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "geom/gamma.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::cli {
namespace {

struct HurwitzOptions {
  std::vector<std::string> coefficients;
  bool json = false;
  std::string gamma = "hurwitz";
};

int run_hurwitz(const HurwitzOptions& o, std::ostream& out) {
  if (o.coefficients.empty())
    fail("no-coefficients", "hurwitz", "", "no coefficients were given",
         "coefficients c0 c1 ... cn, ascending");
  const auto p = geom::parse_polynomial(o.coefficients, "hurwitz coefficient");
  if (p.is_zero())
    fail("zero-polynomial", "hurwitz", "", "all coefficients are zero",
         "a polynomial with a non-zero coefficient");
  if (p.degree() > kMaxInputDegree)
    fail("degree-too-large", "hurwitz", std::to_string(p.degree()),
         "the degree is beyond the limit", "degree <= " + std::to_string(kMaxInputDegree));

  const geom::Gamma gamma = geom::parse_gamma(o.gamma, "--gamma");
  geom::check_gamma_size(gamma, p.degree(), "--gamma");
  const auto result = geom::count_roots_certified(p);
  const auto& c = result.counts;
  const int given_degree = static_cast<int>(o.coefficients.size()) - 1;
  if (o.json) {
    nlohmann::ordered_json j;
    j["stable"] = c.is_hurwitz();
    j["rhp"] = c.rhp;
    j["axis"] = c.axis;
    j["lhp"] = c.lhp;
    j["degree"] = p.degree();
    j["given_degree"] = given_degree;
    j["polynomial"] = geom::to_string(p);
    j["method"] = result.exact_fallback ? "exact" : "interval";
    if (!gamma.is_hurwitz()) {
      // The counts stay those about the imaginary axis; `stable` is about Γ's region.
      j["hurwitz"] = c.is_hurwitz();
      j["stable"] = geom::is_gamma_stable(p, gamma);
      j["gamma"] = gamma.spec();
      j["gamma_region"] = gamma.region_text();
    }
    out << j.dump(2) << '\n';
    return 0;
  }
  out << "P(s) = " << geom::to_string(p) << '\n';
  if (given_degree != p.degree())
    out << "note: leading zero coefficients dropped; the degree is " << p.degree() << ", not "
        << given_degree << '\n';
  out << "degree " << p.degree() << ": " << c.rhp << " root(s) in the open right half-plane, "
      << c.axis << " on the imaginary axis, " << c.lhp << " in the open left half-plane\n";
  out << (c.is_hurwitz() ? "stable (Hurwitz)" : "not stable") << "  [decided by "
      << (result.exact_fallback ? "the exact test" : "the interval filter") << "]\n";
  if (!gamma.is_hurwitz())
    out << (geom::is_gamma_stable(p, gamma) ? "" : "not ") << "stable in " << gamma.region_text() << " (" << gamma.spec()
        << "; exact)\n";
  return 0;
}

}  // namespace

void add_hurwitz_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<HurwitzOptions>();
  CLI::App* sub = app.add_subcommand(
      "hurwitz", "Count the roots of c0 + c1 s + ... + cn s^n left of, on and right of the "
                 "imaginary axis, exactly");
  sub->add_flag("--json", opts->json, "Print JSON: stable, rhp, axis, lhp, degree, ...");
  sub->add_option("--gamma", opts->gamma, "Also decide whether every root lies in Γ's region: " + geom::gamma_help())
      ->capture_default_str();
  sub->add_option("coefficients", opts->coefficients,
                  "Coefficients c0 ... cn, ascending, exact rationals (3/2, -7, 0.125, 1e-3)");
  sub->callback([opts, &action] { action = [opts](std::ostream& out) { return run_hurwitz(*opts, out); }; });
}

}  // namespace stabgeom::cli
