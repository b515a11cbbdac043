#include "proofs/positivity.hpp"

#include "proofs/expansion.hpp"

namespace stabgeom::proofs {
namespace {

using formula::Node;
using K = Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Rel;
using formula::Type;
using TopLevel = formula::OutsideSums;
using expansion::Expander;
using expansion::Poly;
using expansion::Quot;

constexpr long kMaxConjuncts = 256;

struct NoCertificate {
  std::string why;
};

// What the terms of a polynomial show on the box: >= 0, or > 0.
struct Signs {
  bool nonnegative = true, positive = false;
};

class Certifier {
 public:
  Certifier(const Statement& s, const std::vector<Parameter>& parameters)
      : statement_(s), parameters_(parameters), expander_(*s.scope, *s.instance, env(parameters), false, "the positivity certificate") {}

  PositivityCertificate certify() {
    conclusion(*statement_.conclusion);
    if (out_.gaps == 0) throw NoCertificate{"the conclusion has no comparison to certify"};
    out_.text = "R - L of " + (out_.gaps == 1 ? std::string("its comparison") : "each of its " + std::to_string(out_.gaps) + " comparisons") +
                " L < R (or L <= R), expanded exactly over Q in the parameters, is a quotient N/D of polynomials (at most " +
                std::to_string(out_.terms) +
                " terms) none of whose terms is negative on the box (after one change of sign of both), with a term positive "
                "there in D and, for a strict comparison, in N, so the conclusion holds at every point of the box, whatever the "
                "hypotheses";
    return out_;
  }

 private:
  const Statement& statement_;
  const std::vector<Parameter>& parameters_;
  Expander expander_;
  PositivityCertificate out_;

  // Each parameter a variable, or its value where its range is one point.
  static std::vector<Quot> env(const std::vector<Parameter>& parameters) {
    const std::size_t vars = parameters.size();
    std::vector<Quot> out;
    for (std::size_t i = 0; i < vars; ++i)
      out.push_back(parameters[i].lo == parameters[i].hi ? expansion::number(parameters[i].lo, vars) : expansion::variable(i, vars));
    return out;
  }

  // The signs that the terms of `sign` * p show on the box.
  Signs signs(const Poly& p, int sign) const {
    Signs s;
    for (const auto& [m, c] : p) {
      if ((sign > 0 ? c : -c) <= 0) return {false, false};
      bool all_positive = true;
      for (std::size_t i = 0; i < m.size(); ++i) {
        if (m[i] == 0) continue;
        if (m[i] % 2 != 0 && parameters_[i].lo < 0) return {false, false};
        if (parameters_[i].lo <= 0) all_positive = false;
      }
      s.positive = s.positive || all_positive;
    }
    return s;
  }

  void gap(const Node& low, const Node& high, bool strict, const Node& where) {
    const Quot g = expander_.add(expander_.scalar(high), expander_.scalar(low), -1, where);
    for (const int sign : {1, -1}) {
      const Signs n = signs(g.num, sign), d = signs(g.den, sign);
      if (d.positive && (strict ? n.positive : n.nonnegative)) {
        ++out_.gaps;
        out_.terms = std::max(out_.terms, g.num.size());
        return;
      }
    }
    throw NoCertificate{"the gap of " + formula::print(where) + ", expanded, has a term that may be negative or zero on the box"};
  }

  void conclusion(const Node& n) {
    switch (n.kind) {
      case K::boolean:
        if (n.truth) return;
        break;
      case K::logic_and:
        for (const Node& a : n.args) conclusion(a);
        return;
      case K::name:
        if (n.ref == Ref::let) {
          TopLevel top(expander_.bound());
          return conclusion(statement_.scope->lets[n.slot].tree);
        }
        break;
      case K::call:
        if (n.builtin == B::all) {
          const long lo = expander_.whole(n.args[2]), hi = expander_.whole(n.args[3]);
          if (hi - lo >= kMaxConjuncts) throw NoCertificate{"more than 256 conjuncts in " + formula::print(n)};
          expander_.bound().push_back(0);
          for (long k = lo; k <= hi; ++k) {
            expander_.bound().back() = k;
            conclusion(n.args[0]);
          }
          expander_.bound().pop_back();
          return;
        }
        break;
      case K::chain:
        for (std::size_t i = 0; i + 1 < n.args.size(); ++i) {
          const Node &l = n.args[i], &r = n.args[i + 1];
          if (l.type == Type::polynomial || r.type == Type::polynomial)
            throw NoCertificate{"a comparison of polynomials: " + formula::print(n)};
          switch (n.rels[i]) {
            case Rel::lt: gap(l, r, true, n); break;
            case Rel::le: gap(l, r, false, n); break;
            case Rel::gt: gap(r, l, true, n); break;
            case Rel::ge: gap(r, l, false, n); break;
            case Rel::eq: case Rel::ne: throw NoCertificate{"an equation or inequation: " + formula::print(n)};
          }
        }
        return;
      default: break;
    }
    throw NoCertificate{"not a conjunction of comparisons of scalars: " + formula::print(n)};
  }
};

}  // namespace

std::optional<PositivityCertificate> positivity_certificate(const FileClaim::Part& part, std::string* why) {
  const Statement& s = part.statement;
  if (!s.scope || !s.instance || !s.conclusion) {
    if (why) *why = "the part is not stated in the claim language";
    return std::nullopt;
  }
  try {
    return Certifier(s, part.claim.parameters).certify();
  } catch (const NoCertificate& e) {
    if (why) *why = e.why;
  } catch (const expansion::Unexpandable& e) {
    if (why) *why = "\"" + e.term + "\" does not expand: " + e.reason;
  }
  return std::nullopt;
}

}  // namespace stabgeom::proofs
