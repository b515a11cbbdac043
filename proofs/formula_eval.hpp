// The claim language's two evaluators over one resolved tree (formula.hpp):
//  - exact: at a rational point, three-valued (a region's extremes are algebraic numbers
//    known through enclosures, so a comparison with one may stay undecided), with the
//    witnesses that re-check each root predicate;
//  - floating: a truth margin for the search (positive: true as far as floating point can
//    tell); it never decides anything.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/formula.hpp"
#include "proofs/predicates.hpp"

namespace stabgeom::proofs::formula {

// Thrown where a value that only an enclosure knows (a region's extreme) is needed exactly
// (inside a polynomial, an index): the formula that needs it is undecided.
struct Undecided {};

// A definition ([let], [polynomials]) is resolved outside every sum, so its own sums count
// their index slots from 0: every evaluator evaluates it with the enclosing sums' indices
// set aside (this holds them, and puts them back).
struct OutsideSums {
  std::vector<long>& bound;
  std::vector<long> saved;
  explicit OutsideSums(std::vector<long>& b) : bound(b), saved(std::move(b)) { bound.clear(); }
  ~OutsideSums() { bound = std::move(saved); }
};

// One instance of a claim: the family parameters' values and where the parameters' values
// stand in a point.
struct Instance {
  std::vector<long> families;         // Scope::families' values
  std::vector<std::size_t> scalars;   // Scope::parameters[i] is point[scalars[i]]
  struct Span {
    std::size_t first = 0;  // a[lo] is point[first]
    long lo = 0, hi = -1;
    // Where a[k] stands in a point; none where k is outside lo ... hi.
    std::optional<std::size_t> at(long k) const {
      if (k < lo || k > hi) return std::nullopt;
      return first + static_cast<std::size_t>(k - lo);
    }
  };
  std::vector<Span> indexed;          // Scope::indexed[i]
  std::string label;                  // "n = 5", or "" for a claim without families
};

// What region predicates look at.
struct Plane {
  std::optional<std::pair<int, int>> axes;  // [plane] axes of a named polynomial
  std::optional<std::array<Node, 3>> section;  // [section] p0, p1, p2 (polynomials in s)
};

// Exact evaluation at one point; caches the definitions' values and the regions it needed.
class Exact {
 public:
  Exact(const Scope& scope, const Plane& plane, const Instance& instance, const std::vector<Q>& point);
  Truth truth(const Node& n);
  long integer_value(const Node& n) { return integer(n); }
  std::vector<Q> polynomial(const Node& n);  // ascending, trimmed
  // A scalar's exact value; nullopt where only an enclosure knows it (a region's extreme).
  std::optional<Q> exact_scalar(const Node& n);
  const std::vector<Witness>& witnesses() const { return witnesses_; }
  // The section of the region predicates that were evaluated (for the plot), if any.
  const std::optional<geom::Section>& plotted() const { return plotted_; }
  // The named polynomials computed so far, by slot.
  const std::map<std::size_t, std::vector<Q>>& computed() const { return polynomials_; }

  struct Enclosure {
    Q lo, hi;
    bool exact() const { return lo == hi; }
  };

 private:
  friend struct ExactOps;
  const Scope& scope_;
  const Plane& plane_;
  const Instance& instance_;
  const std::vector<Q>& point_;
  std::vector<long> bound_;  // the sums' index values
  std::map<std::size_t, std::vector<Q>> polynomials_;
  // By region_key: the polynomial slot (-1: the section) and the root region Γ.
  std::map<std::string, PlaneRegion> regions_;
  std::map<std::string, std::optional<geom::ExactBox>> boxes_;
  std::map<std::string, int> cusps_, crossings_;
  std::vector<Witness> witnesses_;
  std::optional<geom::Section> plotted_;

  Enclosure scalar(const Node& n);
  Enclosure call_scalar(const Node& n);  // a call of a built-in, or P(x)
  std::vector<Q> polynomial_of_slot(std::size_t slot);
  long integer(const Node& n);
  Truth chain(const Node& n);
  Truth call_truth(const Node& n);
  std::optional<Enclosure> region_number(const Node& n);
  PlaneRegion& region(const Node& call);
  geom::Section section_of(const Node& call);
  geom::Gamma gamma_of(const Node& call);  // throws Undecided when a parameter is not exact
  std::string region_key(const Node& call);
  void witness(Witness w);
};

// Floating evaluation: the truth margin of a formula. Precondition: no region predicate
// (uses_region is false).
double floating_truth(const Node& n, const Scope& scope, const Instance& instance, const std::vector<double>& point);

}  // namespace stabgeom::proofs::formula
