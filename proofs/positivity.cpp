#include "proofs/positivity.hpp"

#include "proofs/expansion.hpp"

namespace stabgeom::proofs {
namespace {

using formula::Node;
using expansion::Expander;
using expansion::Poly;
using expansion::Quot;

using expansion::NoCertificate;

// What the terms of a polynomial show on the box: >= 0, or > 0.
struct Signs {
  bool nonnegative = true, positive = false;
};

class Certifier {
 public:
  Certifier(const Statement& s, const std::vector<Parameter>& parameters)
      : statement_(s), parameters_(parameters), expander_(*s.scope, *s.instance, expansion::box_environment(parameters), false, "the positivity certificate") {}

  PositivityCertificate certify() {
    expansion::for_each_comparison(*statement_.conclusion, *statement_.scope, expander_,
                                   [this](const Node& low, const Node& high, bool strict, const Node& chain) { gap(low, high, strict, chain); });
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
};

}  // namespace

std::optional<PositivityCertificate> positivity_certificate(const FileClaim::Part& part, std::string* why) {
  const Statement& s = part.statement;
  if (!s.scope || !s.instance || !s.conclusion) {
    if (why) *why = "the part is not stated in the claim language";
    return std::nullopt;
  }
  return expansion::attempt([&] { return Certifier(s, part.claim.parameters).certify(); }, why);
}

}  // namespace stabgeom::proofs
