// The Z3 back-end (solve.hpp): the claim language's trees encoded as nonlinear real
// arithmetic, decided by nlsat. z3++.h stays in this one translation unit.
#include <z3++.h>

#include <pthread.h>
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "geom/gamma.hpp"
#include "proofs/multivariate.hpp"
#include "proofs/solve.hpp"

namespace stabgeom::proofs::solve {
namespace {

using F = formula::Node;
using K = formula::Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Type;

// Something the encoding does not cover: the part keeps its sampling verdict.
struct Unsupported {
  std::string what;
};
// An input too large to write in time (QEPCAD B): the back-end gave up, not unsupported.
struct TooLarge {
  std::string what;
};

struct Scalar {
  z3::expr v, ok;  // the value, and where it is defined
};
struct Poly {
  std::vector<z3::expr> c;  // ascending; the top ones may vanish at a point
  z3::expr ok;
};
// A formula's three-valued truth (stabgeom::Truth) as two solver terms over the free
// variables: where it is definitely true, where definitely false (neither: undecided). A
// symbolic encoding of Truth, not a value of it.
struct Truth3 {
  z3::expr yes, no;
};

class Encoder {
 public:
  Encoder(z3::context& ctx, const Statement& st, const Claim& claim, Encoding encoding)
      : ctx_(ctx), st_(st), claim_(claim), encoding_(encoding) {}

  // The parameters' variables and their box; `point`, when given, fixes them (ground).
  // Under a declared scaling (not at a point) the normalised form's domain instead: the
  // fixed parameter is 1, every other weighted one ranges over its orbit (scaling.hpp).
  z3::expr box(const Point* point) {
    z3::expr_vector conds(ctx_);
    const Scaling* scaling = point ? nullptr : st_.scaling.get();
    for (std::size_t i = 0; i < claim_.parameters.size(); ++i) {
      const Parameter& p = claim_.parameters[i];
      if (scaling && i == scaling->fixed) {
        vars_.push_back(num(Q(1)));
        continue;
      }
      const bool scaled = scaling && scaling->weights[i] != 0;
      if (point || (p.lo == p.hi && !scaled)) {
        vars_.push_back(num(point ? (*point)[i] : p.lo));
        continue;
      }
      z3::expr x = p.integer ? z3::to_real(ctx_.int_const(p.name.c_str())) : ctx_.real_const(p.name.c_str());
      vars_.push_back(x);
      free_.push_back({i, x});
      if (scaled) {
        const OrbitRange r = orbit_of(p.lo, p.hi);
        if (r.has_lo) conds.push_back(r.lo_open ? x > zero() : x >= zero());
        if (r.has_hi) conds.push_back(r.hi_open ? x < zero() : x <= zero());
        continue;
      }
      conds.push_back(x >= num(p.lo));
      conds.push_back(x <= num(p.hi));
    }
    return conds.empty() ? ctx_.bool_val(true) : z3::mk_and(conds);
  }

  // Some point satisfies every hypothesis and violates the conclusion.
  z3::expr negation() {
    z3::expr_vector all(ctx_);
    for (const F* h : st_.hypotheses) all.push_back(truth(*h).yes);
    all.push_back(truth(*st_.conclusion).no);
    return z3::mk_and(all);
  }

  const std::vector<std::pair<std::size_t, z3::expr>>& free() const { return free_; }
  // The plane coordinates that region predicates introduce: "some stable point" (the
  // negation may pick it: existential) and "every point unstable" (universal).
  const std::vector<z3::expr>& some_points() const { return some_; }
  const std::vector<z3::expr>& every_points() const { return every_; }
  bool has_integers() const {
    for (const auto& [i, x] : free_)
      if (claim_.parameters[i].integer) return true;
    return false;
  }

 private:
  z3::context& ctx_;
  const Statement& st_;
  const Claim& claim_;
  Encoding encoding_;
  std::vector<z3::expr> vars_;
  std::vector<std::pair<std::size_t, z3::expr>> free_;
  std::vector<long> bound_;
  std::map<std::size_t, Poly> polys_;
  int aux_ = 0;
  std::vector<z3::expr> some_, every_;
  int regions_ = 0;

  z3::expr num(const Q& q) { return ctx_.real_val(stabgeom::to_string(q).c_str()); }
  z3::expr zero() { return ctx_.real_val(0); }
  z3::expr t() { return ctx_.bool_val(true); }

  using TopLevel = formula::OutsideSums;  // definitions are resolved outside every sum

  // ---- Integers: fixed per instance ----
  Q fixed(const F& n) {
    switch (n.kind) {
      case K::number: return n.value;
      case K::name:
        if (n.ref == Ref::family) return Q(st_.instance->families[n.slot]);
        if (n.ref == Ref::bound) return Q(bound_[n.slot]);
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return fixed(st_.scope->lets[n.slot].tree);
        }
        break;
      case K::neg: return -fixed(n.args[0]);
      case K::add: return fixed(n.args[0]) + fixed(n.args[1]);
      case K::sub: return fixed(n.args[0]) - fixed(n.args[1]);
      case K::mul: return fixed(n.args[0]) * fixed(n.args[1]);
      case K::div: {
        const Q d = fixed(n.args[1]);
        if (d == 0) throw Unsupported{"a division by zero in an integer"};
        return fixed(n.args[0]) / d;
      }
      case K::call:
        if (n.builtin == formula::BuiltinId::floor) {
          const Q x = fixed(n.args[0]);
          mpz_class f;
          mpz_fdiv_q(f.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
          return Q(f);
        }
        break;
      default: break;
    }
    throw Unsupported{"an integer that is not fixed per instance: " + formula::print(n)};
  }
  long integer(const F& n) {
    const Q q = fixed(n);
    if (q.get_den() != 1 || !q.get_num().fits_slong_p()) throw Unsupported{"an index or exponent that is not an integer"};
    return q.get_num().get_si();
  }

  // ---- Scalars ----
  Scalar scalar(const F& n) {
    if (n.type == Type::integer) {
      try {
        return {num(fixed(n)), t()};
      } catch (const Unsupported&) {  // an integer-valued term such as coeff(...) of integers
      }
    }
    switch (n.kind) {
      case K::number: return {num(n.value), t()};
      case K::name:
        if (n.ref == Ref::parameter) return {vars_[st_.instance->scalars[n.slot]], t()};
        if (n.ref == Ref::family) return {num(Q(st_.instance->families[n.slot])), t()};
        if (n.ref == Ref::bound) return {num(Q(bound_[n.slot])), t()};
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return scalar(st_.scope->lets[n.slot].tree);
        }
        break;
      case K::index: {
        const long k = integer(n.args[0]);
        const std::optional<std::size_t> at = st_.instance->indexed[n.slot].at(k);
        if (!at) throw Unsupported{"an index outside its parameter's indices"};
        return {vars_[*at], t()};
      }
      case K::neg: {
        const Scalar a = scalar(n.args[0]);
        return {-a.v, a.ok};
      }
      case K::add: case K::sub: case K::mul: {
        const Scalar a = scalar(n.args[0]), b = scalar(n.args[1]);
        const z3::expr v = n.kind == K::add ? a.v + b.v : n.kind == K::sub ? a.v - b.v : a.v * b.v;
        return {v, a.ok && b.ok};
      }
      case K::div: {
        const Scalar a = scalar(n.args[0]), b = scalar(n.args[1]);
        return {a.v / b.v, a.ok && b.ok && b.v != 0};
      }
      case K::pow: {
        const Scalar a = scalar(n.args[0]);
        const long k = integer(n.args[1]);
        z3::expr r = ctx_.real_val(1);
        for (long i = 0; i < std::labs(k); ++i) r = r * a.v;
        if (k < 0) return {1 / r, a.ok && a.v != 0};
        return {r, a.ok};
      }
      case K::call: return call_scalar(n);
      default: break;
    }
    throw Unsupported{"the term " + formula::print(n)};
  }

  Scalar call_scalar(const F& n) {
    if (n.ref == Ref::polynomial) {  // P(x)
      const Poly p = definition(n.slot);
      const Scalar x = scalar(n.args[0]);
      return {at(p.c, x.v), p.ok && x.ok};
    }
    // The table says which built-ins have an encoding; the rest make the part unsupported.
    if (!formula::builtin_of(n.builtin).z3) throw Unsupported{n.name + " (no encoding yet)"};
    switch (n.builtin) {
      case B::sum: case B::prod: break;
      case B::coeff: {
        const Poly p = polynomial(n.args[0]);
        const long k = integer(n.args[1]);
        if (k < 0) throw Unsupported{"coeff of a negative power"};
        return {k < static_cast<long>(p.c.size()) ? p.c[static_cast<std::size_t>(k)] : zero(), p.ok};
      }
      case B::degree: {
        const Poly p = polynomial(n.args[0]);
        z3::expr d = ctx_.real_val(-1);
        for (std::size_t k = 0; k < p.c.size(); ++k) d = z3::ite(p.c[k] != 0, ctx_.real_val(static_cast<int>(k)), d);
        return {d, p.ok};
      }
      // No encoding (refused above by the table): the root counts and the region numbers.
      case B::rhp_roots: case B::axis_roots: case B::lhp_roots: case B::region_components:
      case B::curve_self_intersections: case B::curve_cusps: case B::sup_k1: case B::inf_k1: case B::sup_k2:
      case B::inf_k2:
      // Not scalars (unreachable after resolve).
      case B::none: case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable:
      case B::real_simple_roots: case B::interlaced: case B::diff: case B::floor: case B::all: case B::any:
      case B::region_empty: case B::region_convex: case B::region_bounded:
        throw Unsupported{n.name + " (no encoding yet)"};
    }
    {
      const bool sum = n.builtin == B::sum;
      const long lo = integer(n.args[2]), hi = integer(n.args[3]);
      z3::expr v = ctx_.real_val(sum ? 0 : 1), ok = t();
      bound_.push_back(0);
      for (long k = lo; k <= hi; ++k) {
        bound_.back() = k;
        const Scalar x = scalar(n.args[0]);
        v = sum ? v + x.v : v * x.v;
        ok = ok && x.ok;
      }
      bound_.pop_back();
      return {v, ok};
    }
  }

  // ---- Polynomials ----
  Poly constant(const Scalar& s) { return {{s.v}, s.ok}; }

  static Poly add(const Poly& a, const Poly& b, int sign) {
    Poly r{a.c, a.ok && b.ok};
    while (r.c.size() < b.c.size()) r.c.push_back(b.c.front().ctx().real_val(0));
    for (std::size_t k = 0; k < b.c.size(); ++k) r.c[k] = sign > 0 ? r.c[k] + b.c[k] : r.c[k] - b.c[k];
    return r;
  }
  Poly multiply(const Poly& a, const Poly& b) {
    if (a.c.empty() || b.c.empty()) return {{}, a.ok && b.ok};
    std::vector<z3::expr> c(a.c.size() + b.c.size() - 1, zero());
    for (std::size_t i = 0; i < a.c.size(); ++i)
      for (std::size_t j = 0; j < b.c.size(); ++j) c[i + j] = c[i + j] + a.c[i] * b.c[j];
    for (auto& x : c) x = x.simplify();
    return {c, a.ok && b.ok};
  }
  Poly compose(const Poly& p, const Poly& q) {
    Poly r{{}, p.ok && q.ok};
    for (std::size_t k = p.c.size(); k-- > 0;) r = add(multiply(r, q), Poly{{p.c[k]}, t()}, 1);
    r.ok = p.ok && q.ok;
    return r;
  }

  Poly definition(std::size_t slot) {
    if (const auto it = polys_.find(slot); it != polys_.end()) return it->second;
    TopLevel top(bound_);
    Poly p = polynomial(st_.scope->polynomials[slot].tree);
    polys_.emplace(slot, p);
    return p;
  }

  Poly polynomial(const F& n) {
    if (n.type != Type::polynomial) return constant(scalar(n));
    switch (n.kind) {
      case K::name:
        if (n.ref == Ref::s) return {{zero(), ctx_.real_val(1)}, t()};
        if (n.ref == Ref::polynomial) return definition(n.slot);
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return polynomial(st_.scope->lets[n.slot].tree);
        }
        break;
      case K::neg: return add(Poly{{zero()}, t()}, polynomial(n.args[0]), -1);
      case K::add: return add(polynomial(n.args[0]), polynomial(n.args[1]), 1);
      case K::sub: return add(polynomial(n.args[0]), polynomial(n.args[1]), -1);
      case K::mul: return multiply(polynomial(n.args[0]), polynomial(n.args[1]));
      case K::div: {
        const Scalar d = scalar(n.args[1]);
        Poly p = polynomial(n.args[0]);
        for (auto& c : p.c) c = c / d.v;
        p.ok = p.ok && d.ok && d.v != 0;
        return p;
      }
      case K::pow: {
        const long k = integer(n.args[1]);
        if (k < 0) throw Unsupported{"a negative power of a polynomial"};
        const Poly b = polynomial(n.args[0]);
        Poly r{{ctx_.real_val(1)}, b.ok};
        for (long i = 0; i < k; ++i) r = multiply(r, b);
        return r;
      }
      case K::call:
        if (n.ref == Ref::polynomial) return compose(definition(n.slot), polynomial(n.args[0]));
        if (n.builtin == B::diff) {
          const Poly p = polynomial(n.args[0]);
          Poly d{{}, p.ok};
          for (std::size_t k = 1; k < p.c.size(); ++k) d.c.push_back(ctx_.real_val(static_cast<int>(k)) * p.c[k]);
          if (d.c.empty()) d.c.push_back(zero());
          return d;
        }
        if (n.builtin == B::sum || n.builtin == B::prod) {
          const bool sum = n.builtin == B::sum;
          const long lo = integer(n.args[2]), hi = integer(n.args[3]);
          Poly total{{ctx_.real_val(sum ? 0 : 1)}, t()};
          bound_.push_back(0);
          for (long k = lo; k <= hi; ++k) {
            bound_.back() = k;
            const Poly x = polynomial(n.args[0]);
            total = sum ? add(total, x, 1) : multiply(total, x);
          }
          bound_.pop_back();
          return total;
        }
        break;
      default: break;
    }
    throw Unsupported{"the polynomial " + formula::print(n)};
  }

  // ---- Stability ----

  // Leading zeros that are zero as written (numerals) are dropped: most polynomials are
  // monic, and their degree is then fixed.
  static std::vector<z3::expr> trimmed(std::vector<z3::expr> c) {
    while (!c.empty()) {
      const z3::expr top = c.back().simplify();
      if (!(top.is_numeral() && top.get_decimal_string(0) == "0")) break;
      c.pop_back();
    }
    return c;
  }
  static bool nonzero_numeral(const z3::expr& e) {
    const z3::expr x = e.simplify();
    return x.is_numeral() && x.get_decimal_string(0) != "0";
  }

  // The Hurwitz determinant of order k of a0 + ... + ad s^d (ascending a): H_ij = b(2j - i),
  // 1-based, with b(m) = a(d - m); Laplace expansion along rows, memoised by column set.
  z3::expr hurwitz_determinant(const std::vector<z3::expr>& a, int k) {
    const int d = static_cast<int>(a.size()) - 1;
    auto entry = [&](int i, int j) -> std::optional<z3::expr> {  // 0-based
      const int m = 2 * (j + 1) - (i + 1);
      if (m < 0 || m > d) return std::nullopt;
      return a[static_cast<std::size_t>(d - m)];
    };
    std::map<unsigned, z3::expr> memo;
    std::function<z3::expr(int, unsigned)> det = [&](int row, unsigned used) -> z3::expr {
      if (row == k) return ctx_.real_val(1);
      if (const auto it = memo.find(used); it != memo.end()) return it->second;
      z3::expr sum = zero();
      int sign = 1;
      for (int j = 0; j < k; ++j) {
        if (used & (1u << j)) continue;
        if (const auto e = entry(row, j)) {
          const z3::expr term = *e * det(row + 1, used | (1u << j));
          sum = sign > 0 ? sum + term : sum - term;
        }
        sign = -sign;
      }
      const z3::expr r = sum.simplify();
      memo.emplace(used, r);
      return r;
    };
    return det(0, 0);
  }

  // Hurwitz stability of a polynomial of exactly degree d (a.back() != 0 assumed).
  Truth3 hurwitz(const std::vector<z3::expr>& a) {
    const int d = static_cast<int>(a.size()) - 1;
    if (d <= 0) return {t(), ctx_.bool_val(false)};  // a non-zero constant: no roots
    if (encoding_ == Encoding::lienard_chipart) {
      // With sign sigma of the leading coefficient: sigma a_i > 0 for all i and
      // sigma^k Delta_k > 0 for k = d-1, d-3, ... (Lienard-Chipart).
      auto stable_with = [&](int sigma) {
        z3::expr_vector c(ctx_);
        for (const auto& x : a) c.push_back(sigma > 0 ? x > 0 : x < 0);
        for (int k = d - 1; k >= 1; k -= 2) {
          const z3::expr delta = hurwitz_determinant(a, k);
          c.push_back((sigma > 0 || k % 2 == 0) ? delta > 0 : delta < 0);
        }
        return z3::mk_and(c);
      };
      const z3::expr yes = (a.back() > 0 && stable_with(1)) || (a.back() < 0 && stable_with(-1));
      return {yes, !yes};
    }
    // Routh: rows r0 = (a_d, a_{d-2}, ...), r1 = (a_{d-1}, a_{d-3}, ...) of the sign-
    // normalised polynomial; r_i[j] = (r_{i-1}[0] r_{i-2}[j+1] - r_{i-2}[0] r_{i-1}[j+1]) / r_{i-1}[0],
    // each entry an auxiliary variable bound by its defining equation where r_{i-1}[0] > 0.
    // Stable iff the first column r_0[0] ... r_d[0] is positive; unstable iff some entry of
    // it is the first one that is not.
    auto table = [&](int sigma) {
      std::vector<std::vector<z3::expr>> r(static_cast<std::size_t>(d + 1));
      for (int m = 0; m <= d; ++m) {
        const z3::expr x = sigma > 0 ? a[static_cast<std::size_t>(d - m)] : -a[static_cast<std::size_t>(d - m)];
        r[static_cast<std::size_t>(m % 2)].push_back(x);
      }
      z3::expr_vector eqs(ctx_);
      for (int i = 2; i <= d; ++i) {
        const auto& p2 = r[static_cast<std::size_t>(i - 2)];
        const auto& p1 = r[static_cast<std::size_t>(i - 1)];
        auto at = [&](const std::vector<z3::expr>& row, std::size_t j) { return j < row.size() ? row[j] : zero(); };
        const auto width = static_cast<std::size_t>((d + 2 - i) / 2);  // ceil((d + 1 - i) / 2)
        for (std::size_t j = 0; j < width; ++j) {
          const z3::expr v = ctx_.real_const(("routh!" + std::to_string(aux_++)).c_str());
          // v * p1[0] = p1[0] p2[j+1] - p2[0] p1[j+1]
          eqs.push_back(v * p1[0] == p1[0] * at(p2, j + 1) - p2[0] * at(p1, j + 1));
          r[static_cast<std::size_t>(i)].push_back(v);
        }
      }
      std::vector<z3::expr> first;
      for (const auto& row : r) first.push_back(row.empty() ? zero() : row.front());
      z3::expr_vector positive(ctx_);
      for (const auto& x : first) positive.push_back(x > 0);
      // The equations of row i hold only where row i - 1 starts positive: guard them.
      z3::expr_vector guarded(ctx_);
      std::size_t e = 0;
      for (int i = 2; i <= d; ++i) {
        const std::size_t width = r[static_cast<std::size_t>(i)].size();
        for (std::size_t j = 0; j < width; ++j, ++e) guarded.push_back(z3::implies(first[static_cast<std::size_t>(i - 1)] > 0, eqs[static_cast<unsigned>(e)]));
      }
      const z3::expr defs = guarded.empty() ? t() : z3::mk_and(guarded);
      z3::expr_vector bad(ctx_);
      for (std::size_t i = 0; i < first.size(); ++i) {
        z3::expr_vector prefix(ctx_);
        for (std::size_t k = 0; k < i; ++k) prefix.push_back(first[k] > 0);
        prefix.push_back(first[i] <= 0);
        bad.push_back(z3::mk_and(prefix));
      }
      return std::make_pair(defs && z3::mk_and(positive), defs && z3::mk_or(bad));
    };
    const auto [up, up_bad] = table(1);
    const auto [down, down_bad] = table(-1);
    return {(a.back() > 0 && up) || (a.back() < 0 && down), (a.back() > 0 && up_bad) || (a.back() < 0 && down_bad)};
  }

  // Stability of the polynomial as it is at the point: over each possible degree.
  Truth3 stable(const Poly& p, const std::function<std::vector<z3::expr>(const std::vector<z3::expr>&)>& transform,
                const std::function<z3::expr(const std::vector<z3::expr>&)>& degree_kept = nullptr) {
    const std::vector<z3::expr> c = trimmed(p.c);
    z3::expr_vector yes(ctx_), no(ctx_), nonzero(ctx_);
    for (std::size_t d = c.size(); d-- > 0;) {
      z3::expr_vector above(ctx_);
      for (std::size_t k = d + 1; k < c.size(); ++k) above.push_back(c[k] == 0);
      const z3::expr exactly_d = (above.empty() ? t() : z3::mk_and(above)) && c[d] != 0;
      const std::vector<z3::expr> head(c.begin(), c.begin() + static_cast<long>(d) + 1);
      const std::vector<z3::expr> image = transform(head);
      const z3::expr kept = degree_kept ? degree_kept(head) : t();
      const Truth3 h = hurwitz(image);
      yes.push_back(exactly_d && kept && h.yes);
      no.push_back(exactly_d && (!kept || h.no));
      nonzero.push_back(c[d] != 0);
      if (nonzero_numeral(c[d])) break;  // the degree cannot drop below a non-zero numeral
    }
    if (c.empty()) return {ctx_.bool_val(false), ctx_.bool_val(false)};  // the zero polynomial: undecided
    const z3::expr defined = p.ok && z3::mk_or(nonzero);
    return {defined && z3::mk_or(yes), defined && z3::mk_or(no)};
  }

  static std::vector<z3::expr> identity(const std::vector<z3::expr>& a) { return a; }

  Truth3 call_truth(const F& n) {
    if (!formula::builtin_of(n.builtin).z3) throw Unsupported{n.name + " (no encoding yet)"};
    switch (n.builtin) {
      case B::all: case B::any: break;
      case B::stable: return stable(polynomial(n.args[0]), identity);
      case B::shifted_stable: return shifted_stable(n);
      case B::sector_stable: return sector_stable(n);
      case B::schur_stable: return schur_stable(n);
      case B::real_simple_roots: return real_simple_roots(polynomial(n.args[0]));
      case B::interlaced: return interlaced(polynomial(n.args[0]), polynomial(n.args[1]));
      case B::region_empty: return region_empty(n);
      // No encoding (refused above by the table): the region's other predicates.
      case B::region_convex: case B::region_bounded:
      // Not predicates (unreachable after resolve).
      case B::none: case B::rhp_roots: case B::axis_roots: case B::lhp_roots: case B::degree: case B::diff:
      case B::coeff: case B::floor: case B::sum: case B::prod: case B::region_components:
      case B::curve_self_intersections: case B::curve_cusps: case B::sup_k1: case B::inf_k1: case B::sup_k2:
      case B::inf_k2:
        throw Unsupported{n.name + " (no encoding yet)"};
    }
    {
      const bool all = n.builtin == B::all;
      const long lo = integer(n.args[2]), hi = integer(n.args[3]);
      z3::expr_vector yes(ctx_), no(ctx_);
      bound_.push_back(0);
      for (long k = lo; k <= hi; ++k) {
        bound_.back() = k;
        const Truth3 x = truth(n.args[0]);
        yes.push_back(x.yes), no.push_back(x.no);
      }
      bound_.pop_back();
      if (yes.empty()) return {ctx_.bool_val(all), ctx_.bool_val(!all)};
      return all ? Truth3{z3::mk_and(yes), z3::mk_or(no)} : Truth3{z3::mk_or(yes), z3::mk_and(no)};
    }
  }

  Truth3 shifted_stable(const F& n) {
    const Scalar sigma = scalar(n.args[1]);
    Poly p = compose(polynomial(n.args[0]), Poly{{-sigma.v, ctx_.real_val(1)}, t()});
    p.ok = p.ok && sigma.ok;
    // P(s - sigma) keeps P's degree, so its degree cases are P's own.
    return stable(p, identity);
  }

  Truth3 sector_stable(const F& n) {
    const Scalar mu = scalar(n.args[1]);
    Poly p = polynomial(n.args[0]);
    p.ok = p.ok && mu.ok && mu.v > 0;
    // |P(w (mu - j))|^2 = A^2 + B^2 with A + jB = sum a_k (mu - j)^k w^k.
    auto sector = [&](const std::vector<z3::expr>& a) {
      std::vector<z3::expr> re, im;
      z3::expr pr = ctx_.real_val(1), pi = zero();  // (mu - j)^k
      for (const auto& c : a) {
        re.push_back(c * pr), im.push_back(c * pi);
        const z3::expr nr = pr * mu.v + pi, ni = pi * mu.v - pr;  // times (mu - j)
        pr = nr.simplify(), pi = ni.simplify();
      }
      const Poly real{re, t()}, imaginary{im, t()};
      return add(multiply(real, real), multiply(imaginary, imaginary), 1).c;
    };
    return stable(p, sector);
  }

  Truth3 schur_stable(const F& n) {
    auto moebius = [&](const std::vector<z3::expr>& a) {
      const std::size_t d = a.size() - 1;
      Poly r{{zero()}, t()};
      for (std::size_t k = 0; k < a.size(); ++k) {
        Poly term{{a[k]}, t()};
        for (std::size_t i = 0; i < k; ++i) term = multiply(term, Poly{{ctx_.real_val(1), ctx_.real_val(1)}, t()});
        for (std::size_t i = k; i < d; ++i) term = multiply(term, Poly{{ctx_.real_val(-1), ctx_.real_val(1)}, t()});
        r = add(r, term, 1);
      }
      while (r.c.size() < a.size()) r.c.push_back(zero());
      return r.c;
    };
    // The image keeps degree d iff its leading coefficient P(1) = a_0 + ... + a_d is not 0.
    auto kept = [&](const std::vector<z3::expr>& a) {
      z3::expr s = zero();
      for (const auto& c : a) s = s + c;
      return s != 0;
    };
    return stable(polynomial(n.args[0]), moebius, kept);
  }

  // real_simple_roots and interlaced, both ways existential (fresh variables, quantified
  // like a region's "some point"). At degree d, real_simple_roots is true iff the
  // polynomial is a_d (s - r_1) ... (s - r_d) for some r_1 < ... < r_d, and false iff it
  // has a root u + jv with v > 0, or a real root w that its derivative shares.
  z3::expr fresh(const std::string& stem) {
    z3::expr x = ctx_.real_const((stem + "!" + std::to_string(aux_++)).c_str());
    some_.push_back(x);
    return x;
  }
  // c_0 + c_1 x + ... by Horner (P(x) in a formula, and the root predicates' evaluations).
  z3::expr at(const std::vector<z3::expr>& c, const z3::expr& x) {
    z3::expr v = zero();
    for (std::size_t k = c.size(); k-- > 0;) v = v * x + c[k];
    return v;
  }
  // The degree cases of p: for each d it can have at the point, "exactly d" and its head
  // c_0 ... c_d (highest first, stopping at a non-zero numeral).
  std::vector<std::pair<z3::expr, std::vector<z3::expr>>> degree_cases(const std::vector<z3::expr>& c) {
    std::vector<std::pair<z3::expr, std::vector<z3::expr>>> out;
    for (std::size_t d = c.size(); d-- > 0;) {
      z3::expr_vector above(ctx_);
      for (std::size_t k = d + 1; k < c.size(); ++k) above.push_back(c[k] == 0);
      out.push_back({(above.empty() ? t() : z3::mk_and(above)) && c[d] != 0,
                     std::vector<z3::expr>(c.begin(), c.begin() + static_cast<long>(d) + 1)});
      if (nonzero_numeral(c[d])) break;  // the degree cannot drop below a non-zero numeral
    }
    return out;
  }
  // Sorted real root variables r_1 < ... < r_d and "the head is a_d (s - r_1) ... (s - r_d)".
  std::pair<std::vector<z3::expr>, z3::expr> factored(const std::vector<z3::expr>& head) {
    const std::size_t d = head.size() - 1;
    std::vector<z3::expr> r, prod{head[d]};
    z3::expr_vector facts(ctx_);
    for (std::size_t i = 0; i < d; ++i) {
      r.push_back(fresh("root"));
      if (i > 0) facts.push_back(r[i - 1] < r[i]);
      std::vector<z3::expr> next(prod.size() + 1, zero());
      for (std::size_t k = 0; k < prod.size(); ++k) {
        next[k + 1] = next[k + 1] + prod[k];
        next[k] = next[k] - r[i] * prod[k];
      }
      for (auto& x : next) x = x.simplify();
      prod = std::move(next);
    }
    for (std::size_t k = 0; k < d; ++k) facts.push_back(head[k] == prod[k]);
    return {r, facts.empty() ? t() : z3::mk_and(facts)};
  }
  Truth3 real_simple_roots(const Poly& p) {
    const std::vector<z3::expr> c = trimmed(p.c);
    if (c.empty()) return {ctx_.bool_val(false), ctx_.bool_val(false)};  // the zero polynomial: undecided
    z3::expr_vector yes(ctx_), no(ctx_), nonzero(ctx_);
    for (const auto& [exactly_d, head] : degree_cases(c)) {
      const std::size_t d = head.size() - 1;
      nonzero.push_back(head.back() != 0);
      if (d <= 1) {
        yes.push_back(exactly_d);  // a non-zero constant has no roots, a line one real root
        continue;
      }
      yes.push_back(exactly_d && factored(head).second);
      // P(u + jv) = A + jB by powers of u + jv; P(w) and P'(w) by Horner.
      const z3::expr u = fresh("re"), v = fresh("im"), w = fresh("double");
      z3::expr pr = ctx_.real_val(1), pi = zero(), re = zero(), im = zero();
      std::vector<z3::expr> slope;
      for (std::size_t k = 0; k <= d; ++k) {
        re = re + head[k] * pr, im = im + head[k] * pi;
        if (k > 0) slope.push_back(head[k] * ctx_.real_val(static_cast<int>(k)));
        const z3::expr nr = pr * u - pi * v, ni = pr * v + pi * u;
        pr = nr.simplify(), pi = ni.simplify();
      }
      no.push_back(exactly_d && ((v > 0 && re == 0 && im == 0) || (at(head, w) == 0 && at(slope, w) == 0)));
    }
    const z3::expr defined = p.ok && z3::mk_or(nonzero);
    return {defined && z3::mk_or(yes), defined && (no.empty() ? ctx_.bool_val(false) : z3::mk_or(no))};
  }
  // interlaced(P, Q): both real_simple_roots, and with their sorted roots r and t: Q(r_i) != 0,
  // Q(r_i) Q(r_i+1) < 0 and P(t_j) P(t_j+1) < 0 (the exact evaluator's criterion).
  Truth3 interlaced(const Poly& p, const Poly& q) {
    const std::vector<z3::expr> a = trimmed(p.c), b = trimmed(q.c);
    if (a.empty() || b.empty()) return {ctx_.bool_val(false), ctx_.bool_val(false)};
    const Truth3 rp = real_simple_roots(p), rq = real_simple_roots(q);
    z3::expr_vector yes(ctx_), no(ctx_);
    no.push_back(rp.no), no.push_back(rq.no);
    for (const auto& [p_d, p_head] : degree_cases(a))
      for (const auto& [q_d, q_head] : degree_cases(b)) {
        const auto [r, p_facts] = factored(p_head);
        const auto [t_, q_facts] = factored(q_head);
        z3::expr_vector holds(ctx_), fails(ctx_);
        for (std::size_t i = 0; i < r.size(); ++i) {
          const z3::expr here = at(q_head, r[i]);
          holds.push_back(here != 0), fails.push_back(here == 0);
          if (i + 1 < r.size()) {
            const z3::expr product = here * at(q_head, r[i + 1]);
            holds.push_back(product < 0), fails.push_back(product >= 0);
          }
        }
        for (std::size_t j = 0; j + 1 < t_.size(); ++j) {
          const z3::expr product = at(p_head, t_[j]) * at(p_head, t_[j + 1]);
          holds.push_back(product < 0), fails.push_back(product >= 0);
        }
        const z3::expr both = p_d && q_d && p_facts && q_facts;
        yes.push_back(both && (holds.empty() ? t() : z3::mk_and(holds)));
        if (!fails.empty()) no.push_back(both && z3::mk_or(fails));
      }
    // Each case's factorisations are real_simple_roots' "true" already.
    return {p.ok && q.ok && z3::mk_or(yes), p.ok && q.ok && z3::mk_or(no)};
  }

  // ---- Region predicates ----

  // The polynomial of a region predicate's plane (or section) at the coordinates (k1, k2).
  // Only where its degree cannot change with them, so that "stable at (k1, k2)" means what
  // the exact region means: a leading coefficient that is a non-zero number, above the
  // plane's axes (above p1 and p2 for a section).
  Poly plane_at(const F& call, const z3::expr& k1, const z3::expr& k2) {
    if (!st_.plane) throw Unsupported{"a region predicate without a plane"};
    const std::string fixed_degree = "a region predicate whose polynomial can change degree in the plane (its leading "
                                     "coefficient must be a non-zero number above the plane's coordinates)";
    if (formula::polynomial_arguments(call) == 0) {
      if (!st_.plane->section) throw Unsupported{"a region predicate without a section"};
      const auto& sec = *st_.plane->section;
      Poly p0 = polynomial(sec[0]), p1 = polynomial(sec[1]), p2 = polynomial(sec[2]);
      p0.c = trimmed(p0.c), p1.c = trimmed(p1.c), p2.c = trimmed(p2.c);
      if (p0.c.empty() || !nonzero_numeral(p0.c.back()) || p1.c.size() >= p0.c.size() || p2.c.size() >= p0.c.size())
        throw Unsupported{fixed_degree};
      if (p1.c.empty()) p1.c.push_back(zero());
      if (p2.c.empty()) p2.c.push_back(zero());
      return add(p0, add(multiply(Poly{{k1}, t()}, p1), multiply(Poly{{k2}, t()}, p2), 1), 1);
    }
    if (!st_.plane->axes) throw Unsupported{"a region predicate without a [plane]"};
    Poly p = polynomial(call.args[0]);
    p.c = trimmed(p.c);
    const auto [i, j] = *st_.plane->axes;
    if (p.c.empty() || !nonzero_numeral(p.c.back()) || static_cast<std::size_t>(j) + 1 >= p.c.size())
      throw Unsupported{fixed_degree};
    p.c[static_cast<std::size_t>(i)] = k1;
    p.c[static_cast<std::size_t>(j)] = k2;
    return p;
  }

  // region_empty (Hurwitz): empty is "every point of the plane unstable", with universal
  // coordinates; non-empty is "some point stable", with existential ones. A formula uses
  // each only where its polarity puts it (Truth3 is monotone in both), so the negation can
  // be put in prenex form: Z3 takes the existential ones, QEPCAD B both.
  Truth3 region_empty(const F& call) {
    if (const F* g = formula::gamma_argument(call); g && geom::root_region_named(g->name) != geom::root_regions().front())
      throw Unsupported{"region_empty along " + g->name + "(...) (only the Hurwitz region has an encoding)"};
    const std::string id = std::to_string(regions_++);
    const z3::expr s1 = ctx_.real_const(("k1_some" + id).c_str()), s2 = ctx_.real_const(("k2_some" + id).c_str());
    const z3::expr e1 = ctx_.real_const(("k1_every" + id).c_str()), e2 = ctx_.real_const(("k2_every" + id).c_str());
    const Truth3 some = stable(plane_at(call, s1, s2), identity);
    const Truth3 every = stable(plane_at(call, e1, e2), identity);
    some_.push_back(s1), some_.push_back(s2);
    every_.push_back(e1), every_.push_back(e2);
    return {every.no, some.yes};
  }

  Truth3 truth(const F& n) {
    switch (n.kind) {
      case K::boolean: return {ctx_.bool_val(n.truth), ctx_.bool_val(!n.truth)};
      case K::name:
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return truth(st_.scope->lets[n.slot].tree);
        }
        break;
      case K::logic_not: {
        const Truth3 a = truth(n.args[0]);
        return {a.no, a.yes};
      }
      case K::logic_and: case K::logic_or: {
        z3::expr_vector yes(ctx_), no(ctx_);
        for (const F& a : n.args) {
          const Truth3 x = truth(a);
          yes.push_back(x.yes), no.push_back(x.no);
        }
        return n.kind == K::logic_and ? Truth3{z3::mk_and(yes), z3::mk_or(no)} : Truth3{z3::mk_or(yes), z3::mk_and(no)};
      }
      case K::implies: {
        const Truth3 a = truth(n.args[0]), b = truth(n.args[1]);
        return {a.no || b.yes, a.yes && b.no};
      }
      case K::iff: {
        const Truth3 a = truth(n.args[0]), b = truth(n.args[1]);
        return {(a.yes && b.yes) || (a.no && b.no), (a.yes && b.no) || (a.no && b.yes)};
      }
      case K::chain: {
        z3::expr_vector yes(ctx_), no(ctx_);
        for (std::size_t i = 0; i < n.rels.size(); ++i) {
          const F &l = n.args[i], &r = n.args[i + 1];
          z3::expr ok = t(), holds = t();
          if (l.type == Type::polynomial || r.type == Type::polynomial) {
            const Poly d = add(polynomial(l), polynomial(r), -1);
            z3::expr_vector zeros(ctx_);
            for (const auto& c : d.c) zeros.push_back(c == 0);
            const z3::expr equal = zeros.empty() ? t() : z3::mk_and(zeros);
            ok = d.ok, holds = n.rels[i] == formula::Rel::eq ? equal : !equal;
          } else {
            const Scalar a = scalar(l), b = scalar(r);
            ok = a.ok && b.ok;
            switch (n.rels[i]) {
              case formula::Rel::lt: holds = a.v < b.v; break;
              case formula::Rel::le: holds = a.v <= b.v; break;
              case formula::Rel::gt: holds = a.v > b.v; break;
              case formula::Rel::ge: holds = a.v >= b.v; break;
              case formula::Rel::eq: holds = a.v == b.v; break;
              case formula::Rel::ne: holds = a.v != b.v; break;
            }
          }
          yes.push_back(ok && holds), no.push_back(ok && !holds);
        }
        return {z3::mk_and(yes), z3::mk_or(no)};
      }
      case K::call: return call_truth(n);
      default: break;
    }
    throw Unsupported{"the formula " + formula::print(n)};
  }
};

// The model's value of x as an exact rational (algebraic values: 40 decimals).
std::optional<Q> rational_of(const z3::expr& v) {
  try {
    if (v.is_numeral() && !v.is_algebraic()) {
      std::string s = Z3_get_numeral_string(v.ctx(), v);
      return parse_rational(s, "z3 model");
    }
    std::string s = v.get_decimal_string(40);
    if (!s.empty() && s.back() == '?') s.pop_back();
    return parse_rational(s, "z3 model");
  } catch (const Error&) {  // not a number parse_rational reads
    return std::nullopt;
  } catch (const z3::exception&) {
    return std::nullopt;
  }
}

// The ids of the variables (uninterpreted constants) that the formula mentions.
std::set<unsigned> variables_of(const z3::expr& e) {
  std::set<unsigned> seen, found;
  std::vector<z3::expr> stack{e};
  while (!stack.empty()) {
    const z3::expr x = stack.back();
    stack.pop_back();
    if (!seen.insert(x.id()).second) continue;
    if (x.is_const() && !x.is_numeral() && !x.is_true() && !x.is_false()) found.insert(x.id());
    if (x.is_app())
      for (unsigned i = 0; i < x.num_args(); ++i) stack.push_back(x.arg(i));
  }
  return found;
}

// The variables among `vars` that the formula mentions.
std::vector<z3::expr> mentioned(const z3::expr& e, const std::vector<z3::expr>& vars) {
  const std::set<unsigned> found = variables_of(e);
  std::vector<z3::expr> out;
  for (const z3::expr& v : vars)
    if (found.count(v.id())) out.push_back(v);
  return out;
}

// Z3's nlsat decides existential formulas only.
void require_existential(const z3::expr& negation, const std::vector<z3::expr>& every) {
  if (!mentioned(negation, every).empty())
    throw Unsupported{"a region predicate whose negation needs every point of the plane unstable (a universal "
                      "quantifier: QEPCAD B decides it, nlsat does not)"};
}

// ---- The same negation as a QEPCAD B input ----
// QEPCAD takes a prenex formula over polynomials with integer coefficients. The encoder's
// Z3 tree is walked once (memoised: Hurwitz determinants are shared), every arithmetic
// term becomes a quotient of expanded polynomials over Q, and every atom N/D rel 0 becomes
// N*D rel 0 (or N rel 0 for = and /=) with the denominators cleared by a positive factor.
// Where D vanishes the encoder's definedness guards are false anyway, as in Z3's semantics.
class QepcadWriter {
 public:
  using Monomial = multivariate::Monomial;
  using Polynomial = multivariate::Polynomial;
  struct Quotient {
    Polynomial num, den;
  };

  // The solver's variable names, and the names QEPCAD B is shown (letters and digits).
  // Expanding is exponential in the degree: past `deadline`, or past kMaxTerms terms in one
  // polynomial, the input is not written (QEPCAD B would not decide it either).
  QepcadWriter(const std::vector<std::string>& solver_names, std::vector<std::string> names,
               std::chrono::steady_clock::time_point deadline)
      : names_(std::move(names)), deadline_(deadline) {
    for (std::size_t i = 0; i < solver_names.size(); ++i) index_[solver_names[i]] = i;
  }
  static constexpr std::size_t kMaxTerms = 20000;

  std::string formula(const z3::expr& e) {
    if (const auto it = formulas_.find(e.id()); it != formulas_.end()) return it->second;
    std::string r;
    const auto k = e.decl().decl_kind();
    auto join = [&](const char* op) {
      std::string s;
      for (unsigned i = 0; i < e.num_args(); ++i) s += (i ? std::string(" ") + op + " " : "") + formula(e.arg(i));
      return e.num_args() == 0 ? std::string(op[0] == '/' ? "0 = 0" : "1 = 0") : "[" + s + "]";
    };
    switch (k) {
      case Z3_OP_TRUE: r = "0 = 0"; break;
      case Z3_OP_FALSE: r = "1 = 0"; break;
      case Z3_OP_AND: r = join("/\\"); break;
      case Z3_OP_OR: r = join("\\/"); break;
      case Z3_OP_NOT: r = "[~ " + formula(e.arg(0)) + "]"; break;  // QEPCAD B: a negation is bracketed itself
      case Z3_OP_IMPLIES: r = "[" + formula(e.arg(0)) + " ==> " + formula(e.arg(1)) + "]"; break;
      case Z3_OP_ITE:
        if (!e.is_bool()) throw Unsupported{"a conditional term (QEPCAD B has none)"};
        r = "[[" + formula(e.arg(0)) + " /\\ " + formula(e.arg(1)) + "] \\/ [[~ " + formula(e.arg(0)) + "] /\\ " +
            formula(e.arg(2)) + "]]";
        break;
      case Z3_OP_EQ:
        if (e.arg(0).is_bool()) r = "[" + formula(e.arg(0)) + " <==> " + formula(e.arg(1)) + "]";
        else r = atom(e.arg(0), e.arg(1), "=");
        break;
      case Z3_OP_DISTINCT:
        if (e.num_args() != 2 || e.arg(0).is_bool()) throw Unsupported{"a distinct of " + std::to_string(e.num_args())};
        r = atom(e.arg(0), e.arg(1), "/=");
        break;
      case Z3_OP_LE: r = atom(e.arg(0), e.arg(1), "<="); break;
      case Z3_OP_GE: r = atom(e.arg(0), e.arg(1), ">="); break;
      case Z3_OP_LT: r = atom(e.arg(0), e.arg(1), "<"); break;
      case Z3_OP_GT: r = atom(e.arg(0), e.arg(1), ">"); break;
      default: throw Unsupported{"the connective " + e.decl().name().str() + " (no QEPCAD B form)"};
    }
    formulas_.emplace(e.id(), r);
    return r;
  }

  std::string polynomial_text(const Polynomial& p) const {
    if (p.empty()) return "0";
    std::string s;
    for (auto it = p.rbegin(); it != p.rend(); ++it) {  // the highest monomials first
      const Q& c = it->second;
      std::string mono;
      for (std::size_t i = 0; i < it->first.size(); ++i)
        if (it->first[i]) mono += " " + names_[i] + (it->first[i] > 1 ? "^" + std::to_string(it->first[i]) : "");
      const Q a = abs(c);
      std::string coef = (a == 1 && !mono.empty()) ? "" : stabgeom::to_string(a);
      const std::string term = coef.empty() ? mono.substr(1) : coef + mono;
      s += s.empty() ? (c < 0 ? "- " : "") + term : (c < 0 ? " - " : " + ") + term;
    }
    return s;
  }

 private:
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::map<unsigned, std::string> formulas_;
  std::map<unsigned, Quotient> terms_;
  std::chrono::steady_clock::time_point deadline_;

  Polynomial one() const { return {{Monomial(names_.size(), 0), Q(1)}}; }
  static bool is_one(const Polynomial& p) { return multivariate::is_one(p); }
  static Polynomial plus(const Polynomial& a, const Polynomial& b, int sign) { return multivariate::plus(a, b, sign); }
  static Polynomial times(const Polynomial& a, const Polynomial& b) { return multivariate::times(a, b); }
  Quotient add(const Quotient& a, const Quotient& b, int sign) const {
    if (a.den == b.den) return {plus(a.num, b.num, sign), a.den};
    return {plus(times(a.num, b.den), times(b.num, a.den), sign), times(a.den, b.den)};
  }

  Quotient term(const z3::expr& e) {
    if (const auto it = terms_.find(e.id()); it != terms_.end()) return it->second;
    if (std::chrono::steady_clock::now() > deadline_) throw TooLarge{"timeout (while expanding its polynomials)"};
    Quotient r{{}, one()};
    const auto k = e.decl().decl_kind();
    switch (k) {
      case Z3_OP_ANUM: {
        const Q q = parse_rational(Z3_get_numeral_string(e.ctx(), e), "z3 numeral");
        if (q != 0) r.num = {{Monomial(names_.size(), 0), q}};
        break;
      }
      case Z3_OP_UNINTERPRETED: {
        if (e.num_args() != 0) throw Unsupported{"a function symbol"};
        const auto it = index_.find(e.decl().name().str());
        if (it == index_.end()) throw Unsupported{"an unknown variable " + e.decl().name().str()};
        Monomial m(names_.size(), 0);
        m[it->second] = 1;
        r.num = {{m, Q(1)}};
        break;
      }
      case Z3_OP_TO_REAL: r = term(e.arg(0)); break;
      case Z3_OP_UMINUS: r = term(e.arg(0)), r.num = plus({}, r.num, -1); break;
      case Z3_OP_ADD: case Z3_OP_SUB:
        r = term(e.arg(0));
        for (unsigned i = 1; i < e.num_args(); ++i) r = add(r, term(e.arg(i)), k == Z3_OP_ADD ? 1 : -1);
        break;
      case Z3_OP_MUL:
        r = term(e.arg(0));
        for (unsigned i = 1; i < e.num_args(); ++i) {
          const Quotient b = term(e.arg(i));
          r.num = times(r.num, b.num);
          if (!is_one(b.den)) r.den = times(r.den, b.den);
        }
        break;
      case Z3_OP_DIV: {
        const Quotient a = term(e.arg(0)), b = term(e.arg(1));
        r.num = times(a.num, b.den), r.den = times(a.den, b.num);
        break;
      }
      case Z3_OP_POWER: {
        const Quotient b = term(e.arg(0));
        const z3::expr x = e.arg(1);
        unsigned n = 0;
        if (!x.is_numeral() || !Z3_get_numeral_uint(x.ctx(), x, &n) || n > 64) throw Unsupported{"a power that is not small"};
        for (unsigned i = 0; i < n; ++i) r.num = times(r.num, b.num), r.den = times(r.den, b.den);
        break;
      }
      default: throw Unsupported{"the operation " + e.decl().name().str() + " (no QEPCAD B form)"};
    }
    if (r.num.size() > kMaxTerms || r.den.size() > kMaxTerms)
      throw TooLarge{"a polynomial of more than " + std::to_string(kMaxTerms) + " terms"};
    terms_.emplace(e.id(), r);
    return r;
  }

  // a rel b as one polynomial atom with integer coefficients.
  std::string atom(const z3::expr& a, const z3::expr& b, const char* rel) {
    const Quotient d = add(term(a), term(b), -1);
    const bool equation = rel[0] == '=' || rel[0] == '/';
    Polynomial p = (equation || is_one(d.den)) ? d.num : times(d.num, d.den);
    mpz_class lcm = 1;
    for (const auto& [m, c] : p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
    for (auto& [m, c] : p) c *= lcm;
    return polynomial_text(p) + " " + rel + " 0";
  }
};


// z3's printed answer on one line, without its last newline (for a note).
std::string one_line(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text.empty() ? "nothing" : text;
}

// Interrupts z3 once the thread that created it has spent `seconds` of CPU time (so that a
// loaded machine, where the solver gets less of a core, gives it the same work; a wall-clock
// deadline of four times that, and at least 30 s more, catches a thread that waits), and
// again every 20 ms until the solver returns. Z3 4.8.12's own `timeout` parameter is not
// used: its timer can fire while a tactic is still being set up, before the procedure that
// runs next is listening, and that procedure then runs on unbounded (a CI run hung on it
// under load). Z3_interrupt is the API's way in from another thread; repeating it reaches
// whatever procedure is running by then.
class Watchdog {
 public:
  Watchdog(z3::context& ctx, double seconds) : ctx_(ctx), clock_(own_clock()), thread_([this, seconds] { run(seconds); }) {}
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  ~Watchdog() { stop(); }

  // Whether the deadline passed before stop().
  bool fired() const { return fired_; }

  // After this, no interrupt reaches the context.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  static clockid_t own_clock() {
    clockid_t c;
    return pthread_getcpuclockid(pthread_self(), &c) == 0 ? c : CLOCK_MONOTONIC;
  }
  double cpu() const {
    timespec t{};
    clock_gettime(clock_, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }

  void run(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    const double budget = cpu() + seconds;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                std::chrono::duration<double>(std::max(4 * seconds, seconds + 30)));
    for (;;) {
      if (wake_.wait_for(lock, std::chrono::milliseconds(10), [this] { return done_; })) return;
      if (cpu() >= budget || std::chrono::steady_clock::now() >= deadline || stop_requested()) break;
    }
    fired_ = true;
    while (!done_) {
      ctx_.interrupt();
      wake_.wait_for(lock, std::chrono::milliseconds(20), [this] { return done_; });
    }
  }

  z3::context& ctx_;
  const clockid_t clock_;  // the CPU clock of the thread that runs the solver
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool fired_ = false;  // written under mutex_, read after the join
  std::thread thread_;  // last: it starts once the members above exist
};

}  // namespace


std::string z3_version() {
  unsigned major = 0, minor = 0, build = 0, revision = 0;
  Z3_get_version(&major, &minor, &build, &revision);
  return "z3 " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build);
}

namespace {

// Whether the formula's only variables are the parameters and the planes' points.
bool only_variables(const z3::expr& e, const Encoder& enc) {
  std::set<unsigned> known;
  for (const auto& [i, x] : enc.free()) known.insert(x.id());
  for (const z3::expr& v : enc.some_points()) known.insert(v.id());
  for (const z3::expr& v : enc.every_points()) known.insert(v.id());
  const std::set<unsigned> used = variables_of(e);
  return std::includes(known.begin(), known.end(), used.begin(), used.end());
}

// The solver holding the box and the negation of one part, and its SMT-LIB text: what
// `z3 FILE` reruns. Throws Unsupported where the part has no encoding.
std::string smt2_of(const char* tactic, z3::solver& s) {
  std::string text = s.to_smt2();
  // A reader's plain `z3 FILE` should run the procedure that decided it, not z3's default
  // strategy (which can take minutes where nlsat takes milliseconds).
  if (tactic)
    if (const auto at = text.rfind("(check-sat)"); at != std::string::npos)
      text.replace(at, 11, std::string("(check-sat-using ") + tactic + ")");
  return text;
}

// The box and the negation; a universal plane's coordinates are bound where they occur
// (Encoder::region_empty puts each only where its polarity is universal), so the
// quantified formula is the negation itself, as in QEPCAD B's prenex input.
// `tactic` receives the procedure that decides it: nlsat where it is existential, NL-QSAT
// where a region predicate puts a universal quantifier into it (every point of a plane
// unstable), and none (z3's default strategy) where a parameter is an integer.
z3::solver negation_solver(z3::context& ctx, Encoder& enc, const char*& tactic) {
  const z3::expr box = enc.box(nullptr);
  z3::expr negation = enc.negation();
  const std::vector<z3::expr> every = mentioned(negation, enc.every_points());
  tactic = enc.has_integers() ? nullptr : every.empty() ? "qfnra-nlsat" : "nlqsat";
  if (!every.empty()) {
    if (!tactic) throw Unsupported{"a region predicate over integer parameters (a universal quantifier: NL-QSAT decides real ones only)"};
    // Every other variable is quantified outside the universal plane: the parameters and the
    // existential points may be, but an auxiliary variable defined from a universal point
    // (the Routh table's entries) would then be one value for every point, and "every
    // point unstable" would read as false for all but contrived tables.
    if (!only_variables(negation, enc)) throw Unsupported{"a region predicate whose stability encoding has auxiliary variables (the routh "
                                                         "table's entries would be quantified outside the plane's universal point)"};
    z3::expr_vector bound(ctx);
    for (const z3::expr& v : every) bound.push_back(v);
    negation = z3::forall(bound, negation);
  }
  z3::solver s = tactic ? z3::tactic(ctx, tactic).mk_solver() : z3::solver(ctx);
  s.add(box);
  s.add(negation);
  return s;
}

}  // namespace

std::string smt2_input(const FileClaim::Part& part, Encoding encoding, std::string& why) {
  z3::context ctx;
  try {
    Encoder enc(ctx, part.statement, part.claim, encoding);
    const char* tactic = nullptr;
    z3::solver s = negation_solver(ctx, enc, tactic);
    return smt2_of(tactic, s);
  } catch (const Unsupported& u) {
    why = u.what;
  } catch (const z3::exception& e) {
    why = std::string("z3: ") + e.msg();
  }
  return {};
}

std::string without_options(const std::string& smt2) {
  std::size_t at = 0;
  while (smt2.compare(at, 12, "(set-option ") == 0) {
    const auto end = smt2.find('\n', at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return smt2.substr(at);
}

Attempt prove_part(const FileClaim::Part& part, Encoding encoding, double timeout, long rlimit) {
  Attempt a;
  a.encoding = encoding;
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  z3::context ctx;
  try {
    Encoder enc(ctx, part.statement, part.claim, encoding);
    const char* tactic = nullptr;
    z3::solver s = negation_solver(ctx, enc, tactic);
    a.smt2 = (rlimit > 0 ? "(set-option :rlimit " + std::to_string(rlimit) + ")\n" : std::string()) + smt2_of(tactic, s);
    // What decides is the written file, run as the z3 binary runs it (its commands, in a
    // context of its own), not the encoder's terms: nlsat's course depends on how its input
    // came to be. A proof of the terms in 0.2 s once had a file that z3 could not rerun in
    // 120 s; a solver given the parsed file (Z3_solver_from_string) proved in 0.3 s what
    // the binary does not decide in 20 s.
    z3::context run;
    Watchdog watchdog(run, std::max(0.0, timeout - seconds()));
    // With a resource limit, the work it cost is read back after the answer.
    const std::string evaluated = rlimit > 0 ? a.smt2 + "(get-info :rlimit)\n" : a.smt2;
    const std::string output = Z3_eval_smtlib2_string(run, evaluated.c_str());
    watchdog.stop();
    a.seconds = seconds();
    const auto line_end = output.find('\n');
    const std::string said = line_end == std::string::npos ? output : output.substr(0, line_end + 1);
    if (rlimit > 0)
      if (const auto at = output.find("(:rlimit "); at != std::string::npos) a.effort = std::atol(output.c_str() + at + 9);
    a.cut = watchdog.fired();
    if (said == "unsat\n") {
      a.answer = Answer::unsat;
      return a;
    }
    if (said != "sat\n") {
      a.answer = Answer::unknown;
      // Under an effort, the limit that ended it is not said (the verdict names both, since
      // which came first can depend on the machine's load); without one, a timeout is.
      a.note = a.cut ? (rlimit > 0 ? "" : "timeout")
               : rlimit > 0 && a.effort >= rlimit ? ""
                                                  : "z3 answered " + one_line(said);
      return a;
    }
    // A counterexample exists. The model comes from the encoder's terms (the file's run
    // gives only text); whichever run found it, it is trusted only after the exact check.
    if (rlimit > 0) {  // the model's search under the same bound as the file's run
      z3::params limit(ctx);
      limit.set("rlimit", static_cast<unsigned>(std::min<long>(rlimit, 4000000000L)));
      s.set(limit);
    }
    Watchdog model_watchdog(ctx, std::max(0.0, timeout - seconds()));
    const z3::check_result r = s.check();
    model_watchdog.stop();
    a.seconds = seconds();
    if (r != z3::sat) {
      a.answer = Answer::unknown;
      a.note = "the file is satisfiable, but no model came " +
               std::string(model_watchdog.fired() ? "in time" : "(" + s.reason_unknown() + ")");
      return a;
    }
    // A model: rationalised, then trusted only if the exact evaluator finds it violated.
    const z3::model m = s.get_model();
    Point point;
    for (const Parameter& par : part.claim.parameters) point.values.push_back(par.lo);
    const Scaling* scaling = part.statement.scaling.get();
    if (scaling) point.values[scaling->fixed] = 1;
    std::string shown;
    bool outside = false;  // a model of the normalised form off the box: no point of the claim
    for (const auto& [i, x] : enc.free()) {
      const auto q = rational_of(m.eval(x, true));
      const Parameter& par = part.claim.parameters[i];
      if (!q) {
        a.answer = Answer::bad_model;
        a.note = "the model's value of " + par.name + " could not be read exactly";
        return a;
      }
      point.values[i] = scaling ? *q : std::clamp(*q, par.lo, par.hi);
      shown += (shown.empty() ? "" : ",") + par.name + "=" + stabgeom::to_string(point.values[i]);
    }
    if (scaling)
      for (std::size_t i = 0; i < point.values.size(); ++i)
        outside = outside || point.values[i] < part.claim.parameters[i].lo || point.values[i] > part.claim.parameters[i].hi;
    if (outside) {
      // The normalised form is false somewhere off the box; the box itself is not decided.
      a.answer = Answer::unknown;
      a.note = "the scale-normalised form has a counterexample off the box (" + shown + ", " +
               part.claim.parameters[scaling->fixed].name + "=1), which decides nothing in the box";
      return a;
    }
    bool violated = false;
    try {
      violated = part.claim.evaluate(point).violated();
    } catch (const Error&) {
    }
    if (violated) {
      a.answer = Answer::sat;
      a.model = point;
    } else {
      a.answer = Answer::bad_model;
      a.note = "the model " + shown + " is not violated by the exact evaluation (rounded to rationals)";
    }
    return a;
  } catch (const Unsupported& u) {
    a.answer = Answer::unsupported;
    a.note = u.what;
  } catch (const z3::exception& e) {
    a.answer = Answer::unknown;
    a.note = std::string("z3: ") + e.msg();
  }
  a.seconds = seconds();
  return a;
}

std::string qepcad_input(const FileClaim::Part& part, std::string& why, double seconds, bool* too_large) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                              std::chrono::duration<double>(seconds));
  z3::context ctx;
  try {
    Encoder enc(ctx, part.statement, part.claim, Encoding::lienard_chipart);
    const z3::expr box = enc.box(nullptr);
    if (enc.has_integers()) throw Unsupported{"integer parameters (QEPCAD B decides real ones only)"};
    if (enc.free().empty()) throw Unsupported{"no free parameter to quantify"};
    const z3::expr negation = enc.negation();
    // The parameters and the existential plane coordinates first, then the universal ones:
    // each occurs where its polarity puts it (Encoder::region_empty), so this prenex form
    // is the negation itself.
    std::vector<std::string> solver_names, names, quantifier_of;
    auto add = [&](const std::string& n, std::string shown, const char* quantifier) {
      while (std::find(names.begin(), names.end(), shown) != names.end()) shown += "x";
      solver_names.push_back(n), names.push_back(shown), quantifier_of.push_back(quantifier);
    };
    for (const auto& [i, x] : enc.free()) {
      const std::string& n = part.claim.parameters[i].name;
      bool plain = std::isalpha(static_cast<unsigned char>(n[0])) && n != "E" && n != "A";
      for (char c : n) plain = plain && std::isalnum(static_cast<unsigned char>(c));
      add(n, plain ? n : "x" + std::to_string(i), "E");
    }
    const z3::expr whole = box && negation;
    auto shown = [](const z3::expr& v) {  // k1_some0 -> ks10
      std::string n = v.decl().name().str(), s;
      for (char c : n)
        if (std::isalnum(static_cast<unsigned char>(c))) s += c;
      return s;
    };
    for (const z3::expr& v : mentioned(whole, enc.some_points())) add(v.decl().name().str(), shown(v), "E");
    for (const z3::expr& v : mentioned(whole, enc.every_points())) add(v.decl().name().str(), shown(v), "A");
    QepcadWriter w(solver_names, names, deadline);
    const std::string body = w.formula(whole.simplify());
    std::string title = part.claim.id + (part.label.empty() ? "" : " (" + part.label + ")");
    for (char& c : title)
      if (c == '[' || c == ']' || c == '\n') c = ' ';
    std::string vars, quantifiers;
    for (std::size_t k = 0; k < names.size(); ++k)
      vars += (vars.empty() ? "" : ",") + names[k], quantifiers += "(" + quantifier_of[k] + " " + names[k] + ")";
    return "[ " + title + ": the lienard-chipart encoding of the negation; FALSE is a proof ]\n(" + vars + ")\n0\n" +
           quantifiers + (body[0] == '[' ? body : "[" + body + "]") + ".\nfinish\n";
  } catch (const Unsupported& u) {
    why = u.what;
  } catch (const TooLarge& t) {
    why = t.what;
    if (too_large) *too_large = true;
  } catch (const z3::exception& e) {
    why = std::string("z3: ") + e.msg();
  }
  return {};
}

bool ground_violation(const FileClaim::Part& part, const Point& p, Encoding encoding) {
  z3::context ctx;
  try {
    Encoder enc(ctx, part.statement, part.claim, encoding);
    (void)enc.box(&p);
    const z3::expr negation = enc.negation();
    require_existential(negation, enc.every_points());
    z3::solver s = z3::tactic(ctx, "qfnra-nlsat").mk_solver();
    s.add(negation);
    return s.check() == z3::sat;
  } catch (const Unsupported&) {
    return false;
  }
}

}  // namespace stabgeom::proofs::solve
