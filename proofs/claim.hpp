// The claim model: one published statement, turned into checks that decide it exactly at
// rational parameters.
//
// A claim holds data and one property. The property is `evaluate`: at a point of the
// parameter space it decides, in exact arithmetic, whether the hypothesis holds and
// whether the conclusion holds, and names the witnesses. A point where the hypothesis
// holds and the conclusion fails is a counterexample. `margin` is the floating guide
// for searches: larger is closer to a violation (positive: violated, as far as floating
// point can tell); it never decides anything.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/rational.hpp"
#include "geom/section.hpp"
#include "geom/uncertain.hpp"

namespace stabgeom::proofs {

struct FileClaim;  // claim_file.hpp

// A parameter with an exact closed range [lo, hi]; lo == hi fixes it. Positive ranges
// are sampled log-uniformly unless `linear`.
struct Parameter {
  std::string name;
  Q lo, hi;
  bool linear = false;
  bool integer = false;  // only integers in [lo, hi] (a degree, a count)
  // The claim's boundary cases for this parameter (the equality of a non-strict
  // inequality, the threshold of an "iff"): samplers draw them too, in a quarter of the
  // draws, not only interior points that almost never meet them.
  std::vector<Q> special = {};
};

// The value at u in [0, 1] of the parameter's range, as samplers and searches map it:
// log-uniform for positive ranges unless linear, floor-uniform over the integers.
double parameter_at(const Parameter& p, double u);
// Its inverse: the u in [0, 1] at which parameter_at gives `value` (clamped).
double parameter_u(const Parameter& p, double value);

// Whether every parameter is fixed (lo == hi), or there are none: a space of one point.
bool is_one_point(const std::vector<Parameter>& parameters);

// Exact values of all parameters, in the claim's order.
struct Point {
  std::vector<Q> values;
  const Q& operator[](std::size_t i) const { return values[i]; }
};

// Three-valued: decided true, decided false, or not decided by the exact checks (and why).
using stabgeom::Truth;
using stabgeom::truth;
// "true", "false", "unknown"; the inverse is nullopt for a name that is none.
std::string_view to_string(Truth t);
std::optional<Truth> truth_named(std::string_view name);
using stabgeom::to_string;  // Q's, not hidden by the overload above

// Something a reviewer can re-check on its own: what it is, its exact value, and the
// command that re-checks it (empty when the evaluation itself is the re-check).
struct Witness {
  std::string what;
  std::string value;
  std::string recheck;
};

// A printed formula beside the value computed exactly from the claim's own definitions.
struct FormulaCheck {
  std::string name;
  std::string printed;
  std::string computed;
  bool equal = false;
};

// A point to mark on a plot, in the plotted section's coordinates.
struct PlotMark {
  std::string what;
  geom::PointQ at;
};

// A curve to draw on a plot besides the section's own D-curve (the boundary of a sector-
// stability region, say): floating points, for the eye only; it decides nothing.
struct PlotCurve {
  std::string what;
  std::vector<std::pair<double, double>> points;
};

struct Evaluation {
  Truth hypothesis = Truth::yes;
  Truth conclusion = Truth::unknown;
  std::string detail;  // what was computed, in words (and why a Truth is unknown)
  std::vector<Witness> witnesses;
  std::vector<FormulaCheck> formulas;
  // What a report draws for this point: the plane or section the claim is about (its
  // D-curve and stability region), with the instance's own points marked. Absent when the
  // claim has no such plane (the complex free coefficient, say).
  std::optional<geom::Section> plot;
  std::vector<PlotMark> marks;
  std::vector<PlotCurve> curves;
  bool violated() const { return hypothesis == Truth::yes && conclusion == Truth::no; }
};

// A boundary manifold of the claim that no single parameter value describes (the equality
// case of a "<=" between parameters, the threshold of an "iff"): `project` maps a point to
// a point exactly on it, usually by solving for one parameter, or to nullopt when that
// falls outside the space. Points on such a manifold have measure zero, so samplers and
// searches would never meet them on their own.
struct Boundary {
  std::string name;
  std::function<std::optional<Point>(const Point&)> project;
};

// A generator of points that uniform draws almost never meet (where a hypothesis holds):
// from a point drawn uniformly and a random word, a point of the space, or nullopt.
struct Sampler {
  std::string name;
  std::function<std::optional<Point>(const Point&, std::uint64_t)> draw;
};

// A data claim of the catalogue that states a claim at fixed degrees (its *.fixed-degree
// form, in the claim language, so that the decision procedures can take it): what it proves
// at a degree counts as the claim's proof at that degree (proofs/forms.hpp).
struct Form {
  std::string id;
  // The degrees at which it states the claim; empty: every degree it has that the claim's
  // own degree parameter covers.
  std::vector<long> degrees = {};
  // Set for an every-n claim (its finite lemmas, joined by an argument in words for every
  // degree from this one on): when all its parts are proved, each of the claim's degrees
  // that has no proof of its own is argued through it.
  std::optional<long> every_n_from = std::nullopt;
};

struct Claim {
  std::string id;         // as in claims/CATALOGUE.md
  std::string source;     // text file, section, equation
  std::string statement;  // as printed, in English
  std::string reading;    // how the statement is read and checked: garbled text, choices
  std::string formula;    // a claim in the claim language: its canonical text (formula.hpp)
  std::vector<Parameter> parameters;
  std::string normalisation;  // how the scale invariance was used to fix parameters
  std::function<Evaluation(const Point&)> evaluate;
  std::function<double(const std::vector<double>&)> margin;  // optional
  // Drawn in a quarter of the random points (an eighth where there are samplers), and tried
  // on every search candidate.
  std::vector<Boundary> boundaries;
  // Three quarters of the random points come from one of these, when there are any
  // (samplers.hpp).
  std::vector<Sampler> samplers;
  // Set when the claim is proved for the whole parameter space, symbolically or by an
  // exact decision procedure: the argument, in words (sampling then only cross-checks).
  std::optional<std::string> proof;
  // Whether a program checked that proof: it is what `evaluate` computes exactly (a finite
  // computation at fixed data) or a symbolic identity a computer algebra system verified.
  // Otherwise the proof is an argument in words, and the verdict's strength is "argued".
  bool proof_computed = false;
  // For refuted claims with an evident correction: the id of the corrected claim, and
  // where exactly the printed statement fails, from the claim's own analysis (reported
  // beside the verdict; the verdict itself comes only from exact evaluation).
  std::optional<std::string> corrected_by;
  std::optional<std::string> fails_where;
  // Its fixed-degree forms (Form), by id. The catalogue adds X.fixed-degree to X's.
  std::vector<Form> forms;
  // The claim file it came from (claim_file.hpp); empty for built-in claims. Commands that
  // re-check it name the file instead of the id.
  std::string file;
  // What defines it beyond the fields above, for digests that must change with it (a
  // checkpoint's): a claim-language claim's whole file text ([polynomials], [let], ...).
  std::string definition;
  // For a claim stated in the claim language (a claim file, or a built-in data file,
  // proofs/catalogue/*.toml): its instances and parts, which are judged one by one; this
  // claim is then its first instance.
  std::shared_ptr<const FileClaim> parts;
};

// All built-in claims, sorted by id. Claims register themselves (catalogue/*.cpp).
const std::vector<Claim>& catalogue();
// The claim with this id, or null.
const Claim* find_claim(std::string_view id);

// Registration, for catalogue files: `const bool registered = register_claim(make());`.
bool register_claim(Claim claim);
// A loader that registers claims when the catalogue is first used rather than at
// start-up (the data files, whose parsing costs every command about 10 ms):
// `const bool registered = register_loader(load);`. Loaders run once, in order.
bool register_loader(void (*load)());

// Parses "name=value,name=value" into a point of c's space. Every parameter that is not
// fixed must be given; values are exact rationals inside the ranges. Throws Error
// (bad-params) naming the parameter otherwise.
Point parse_point(const Claim& c, std::string_view text, std::string_view place);
// "name=value,..." for every parameter, readable back by parse_point.
std::string format_point(const Claim& c, const Point& p);

}  // namespace stabgeom::proofs
