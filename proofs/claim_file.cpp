// The TOML side is toml++, the expressions are GiNaC's: nothing here parses text by hand
// except splitting a term at its relation sign. GiNaC is used only while loading (it is
// not thread-safe); each expression is then compiled into a small tree that evaluates
// exactly over Q and in doubles, for the exact checks and the search's margins.
#include "proofs/claim_file.hpp"

#include <ginac/ginac.h>

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

#include "geom/curve.hpp"
#include "geom/error.hpp"
#include "proofs/predicates.hpp"

namespace stabgeom::proofs {
namespace {

constexpr std::size_t kMaxParameters = 32, kMaxDegree = 64, kMaxTerms = 32, kMaxExpression = 2000, kMaxDigits = 300,
                      kMaxFileBytes = 1 << 20;

// ---- Places and errors ----

struct Place {
  std::string path;
  std::size_t line = 0, column = 0;
  std::string str() const { return path + ":" + std::to_string(line) + ":" + std::to_string(column); }
};

Place at(const std::string& path, const toml::node& n) {
  return {path, n.source().begin.line, n.source().begin.column};
}

[[noreturn]] void bad(const Place& p, const std::string& read, const std::string& reason, const std::string& expected) {
  fail("bad-claim-file", p.str(), read, reason, expected);
}

// ---- Compiled expressions ----

struct Expr {
  enum class Op { number, parameter, add, mul, power } op = Op::number;
  Q value;
  std::size_t parameter = 0;
  long exponent = 0;
  std::vector<Expr> args;
};

// Exact values stay below this many bits (an "absurd size" guard: a^256 nested twice).
constexpr std::size_t kMaxBits = 1 << 16;

const Q& bounded(const Q& q) {
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) > kMaxBits || mpz_sizeinbase(q.get_den_mpz_t(), 2) > kMaxBits)
    fail("number-too-large", "claim file", "", "an expression's exact value exceeds 65536 bits at this point", "");
  return q;
}

// The value at a point: exactly over Q (with the size guard), or in doubles for margins.
template <class T>
T eval(const Expr& e, const std::vector<T>& v) {
  auto guard = [](const T& x) -> T {
    if constexpr (std::is_same_v<T, Q>) return bounded(x);
    return x;
  };
  switch (e.op) {
    case Expr::Op::number:
      if constexpr (std::is_same_v<T, Q>) return e.value;
      else return to_double(e.value);
    case Expr::Op::parameter: return v[e.parameter];
    case Expr::Op::add:
    case Expr::Op::mul: {
      const bool add = e.op == Expr::Op::add;
      T s = add ? T(0) : T(1);
      for (const auto& a : e.args) s = add ? T(s + eval(a, v)) : guard(s * eval(a, v));
      return s;
    }
    case Expr::Op::power: {
      T base = eval(e.args[0], v), r = 1;
      if (e.exponent < 0) {
        if (base == 0) fail("division-by-zero", "claim file", "", "a denominator vanishes at this point", "");
        base = 1 / base;
      }
      for (long k = 0; k < std::labs(e.exponent); ++k) r = guard(r * base);
      return r;
    }
  }
  return 0;
}

Q to_q(const GiNaC::numeric& n) {
  std::ostringstream num, den;
  num << n.numer();
  den << n.denom();
  return Q(mpz_class(num.str()), mpz_class(den.str()));
}

struct Symbols {
  std::vector<std::string> names;
  GiNaC::symtab table;
  std::map<std::string, std::size_t> index;
};

bool constant(const Expr& e) {
  if (e.op == Expr::Op::parameter) return false;
  for (const auto& a : e.args)
    if (!constant(a)) return false;
  return true;
}

// GiNaC's tree to ours. The literals of the text reach GiNaC as the symbols num__0,
// num__1, ... (parameter names may not hold "__"), so that GiNaC never computes with them:
// it evaluates numeric powers eagerly, and 888^888888888 never ends (found by the fuzzer).
// Their exact values are `literals`.
Expr compile(const GiNaC::ex& e, const Symbols& s, const std::vector<Q>& literals,
             const std::function<void(const std::string&)>& reject) {
  Expr out;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {  // GiNaC's own small constants: -1, 2, 1/2, ...
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_rational()) reject("a number that is not an exact rational");
    out.value = to_q(n);
    return out;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    if (name.rfind("num__", 0) == 0) {
      out.value = literals.at(std::stoul(name.substr(5)));
      return out;
    }
    out.op = Expr::Op::parameter;
    out.parameter = s.index.at(name);
    return out;
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    out.op = GiNaC::is_a<GiNaC::add>(e) ? Expr::Op::add : Expr::Op::mul;
    for (std::size_t i = 0; i < e.nops(); ++i) out.args.push_back(compile(e.op(i), s, literals, reject));
    return out;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const Expr exponent = compile(e.op(1), s, literals, reject);
    if (!constant(exponent)) reject("a power whose exponent depends on the parameters");
    Q k;
    try {
      k = eval(exponent, std::vector<Q>());
    } catch (const Error&) {
      reject("a power whose exponent cannot be computed (a division by zero, or too large)");
    }
    if (k.get_den() != 1) reject("a power whose exponent is not an integer");
    if (abs(k) > 256) reject("an exponent beyond 256");
    out.op = Expr::Op::power;
    out.exponent = k.get_num().get_si();
    out.args.push_back(compile(e.op(0), s, literals, reject));
    if (out.exponent < 0 && constant(out.args[0])) {
      bool zero = false;
      try {
        zero = sgn(eval(out.args[0], std::vector<Q>())) == 0;
      } catch (const Error&) {
        reject("a constant that cannot be computed (too large)");
      }
      if (zero) reject("a division by zero");
    }
    return out;
  }
  reject("something that is not a rational expression in the parameters (functions and constants are not allowed)");
  return out;
}

// Parses a rational expression; errors point into the TOML string.
Expr expression(const std::string& text, const Symbols& s, const Place& where) {
  auto reject = [&](const std::string& why) {
    bad(where, text, "not a rational expression: " + why,
        "+ - * / ^ (integer powers), parentheses, exact rationals and the parameters " + [&] {
          std::string list;
          for (const auto& n : s.names) list += (list.empty() ? "" : ", ") + n;
          return list.empty() ? std::string("(none declared)") : list;
        }());
  };
  if (text.size() > kMaxExpression) reject("longer than " + std::to_string(kMaxExpression) + " characters");
  if (text.find_first_not_of(" \t") == std::string::npos) reject("empty");
  // "__" is reserved for the literals' symbols below (no parameter name holds it).
  if (text.find("__") != std::string::npos) reject("a name with \"__\", which no parameter has");
  // Number literals are taken out before GiNaC sees them: only digits, at most kMaxDigits
  // of them. GiNaC would read "1.5" or "2E9999999" as floats, and the latter takes it
  // forever (found by the fuzzer: fuzz/crashes/timeout-huge-exponent.toml).
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  std::string rewritten;
  std::vector<Q> literals;
  GiNaC::symtab table = s.table;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!(std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.') || (i > 0 && word(text[i - 1]))) {
      rewritten += text[i];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && word(text[j])) ++j;
    const std::string literal = text.substr(i, j - i);
    if (literal.find_first_not_of("0123456789") != std::string::npos)
      reject("a number that is not an exact rational: \"" + literal + "\" (write 17/100, not 0.17 or 1.7e-1)");
    if (literal.size() > kMaxDigits) reject("a number with more than " + std::to_string(kMaxDigits) + " digits");
    const std::string name = "num__" + std::to_string(literals.size());
    literals.push_back(Q(mpz_class(literal, 10)));
    table[name] = GiNaC::symbol(name);
    rewritten += " " + name + " ";
    i = j - 1;
  }
  GiNaC::ex e;
  try {
    GiNaC::parser reader(table, true, GiNaC::prototype_table());
    e = reader(rewritten);
  } catch (const GiNaC::parse_error& err) {
    // GiNaC's message, first line, without its "parse error at line 0, column 0" prefix.
    std::string why = err.what();
    why = why.substr(0, why.find('\n'));
    if (const auto colon = why.find(": ", why.find("column")); colon != std::string::npos) why = why.substr(colon + 2);
    bad(where, text, "the expression does not parse: " + why, "a rational expression in the parameters, such as a2*a3 - 1/2");
  } catch (const std::exception& err) {
    const std::string why = err.what();
    if (why.find("not found") != std::string::npos) {
      const auto a = why.find('"'), b = why.find('"', a + 1);
      reject("an unknown name" + (a != std::string::npos && b != std::string::npos ? " " + why.substr(a, b - a + 1) : ""));
    }
    if (why.find("division by zero") != std::string::npos) reject("a division by zero");
    reject(why);  // any other complaint of GiNaC's
  }
  return compile(e, s, literals, reject);
}

// ---- Terms ----

enum class Rel { lt, le, gt, ge, eq, ne };

struct Side {
  std::optional<std::string> predicate;  // a numeric predicate, or else the expression
  Expr expr;
};

struct Term {
  std::string text;
  bool negated = false;
  std::optional<std::string> predicate;  // a boolean predicate
  Side lhs, rhs;
  Rel rel = Rel::lt;
  bool needs_region() const {
    return (predicate && *predicate != "stable") || lhs.predicate || rhs.predicate;
  }
};

const std::vector<std::string> kBoolean = {"stable", "region_empty", "region_convex", "region_bounded"};
const std::vector<std::string> kNumeric = {"region_components", "curve_self_intersections", "curve_cusps",
                                           "sup_k1", "inf_k1", "sup_k2", "inf_k2"};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

Term term(const std::string& text, const Symbols& s, const Place& where) {
  Term t;
  t.text = text;
  std::string body = trim(text);
  if (body.rfind("not ", 0) == 0) t.negated = true, body = trim(body.substr(4));
  if (std::find(kBoolean.begin(), kBoolean.end(), body) != kBoolean.end()) {
    t.predicate = body;
    return t;
  }
  if (t.negated) bad(where, text, "'not' applies to a boolean predicate", "not stable, not region_empty, ...");
  // The relation sign: the first of <=, >=, ==, !=, <, > (expressions hold none of them).
  static const std::pair<const char*, Rel> signs[] = {{"<=", Rel::le}, {">=", Rel::ge}, {"==", Rel::eq},
                                                      {"!=", Rel::ne}, {"<", Rel::lt},  {">", Rel::gt}};
  std::size_t pos = std::string::npos, len = 0;
  for (const auto& [sign, rel] : signs) {
    const auto p = body.find(sign);
    if (p != std::string::npos && (pos == std::string::npos || p < pos)) pos = p, len = std::char_traits<char>::length(sign), t.rel = rel;
  }
  if (pos == std::string::npos)
    bad(where, text, "neither a predicate nor a relation",
        "one of stable, region_empty, region_convex, region_bounded (optionally after 'not'), or LHS op RHS with op "
        "one of < <= > >= == != between expressions or region_components, curve_self_intersections, curve_cusps, sup_k1, inf_k1, sup_k2, inf_k2");
  auto side = [&](const std::string& part, std::size_t offset) {
    Side sd;
    const std::string p = trim(part);
    if (std::find(kNumeric.begin(), kNumeric.end(), p) != kNumeric.end()) {
      sd.predicate = p;
      return sd;
    }
    Place q = where;
    q.column += offset + 1;
    sd.expr = expression(part, s, q);
    return sd;
  };
  const std::size_t lead = text.find(body);
  t.lhs = side(body.substr(0, pos), lead);
  t.rhs = side(body.substr(pos + len), lead + pos + len);
  return t;
}

// ---- The claim's model ----

struct Model {
  std::vector<std::string> names;
  std::vector<Expr> coefficients;  // ascending
  std::optional<std::pair<int, int>> plane;
  std::optional<std::array<std::vector<Expr>, 3>> section;
  std::vector<Term> hypotheses, conclusion;
  bool needs_region = false;

  Coefficients polynomial_at(const std::vector<Q>& v) const {
    Coefficients a;
    for (const auto& c : coefficients) a.push_back(eval(c, v));
    return a;
  }
  std::optional<geom::Section> section_at(const std::vector<Q>& v, const Coefficients& a) const {
    if (plane) return geom::Section::coefficient_plane(a, plane->first, plane->second);
    if (section) {
      std::array<geom::Polynomial, 3> p;
      for (int k = 0; k < 3; ++k) {
        std::vector<Q> c;
        for (const auto& e : (*section)[static_cast<std::size_t>(k)]) c.push_back(eval(e, v));
        p[static_cast<std::size_t>(k)] = geom::Polynomial(c);
      }
      geom::Section s;
      s.p0 = p[0], s.p1 = p[1], s.p2 = p[2];
      return s;
    }
    return std::nullopt;
  }
};

struct Facts {  // what the terms of one point need, computed once
  Coefficients a;
  std::optional<geom::Section> section;
  std::optional<PlaneRegion> region;  // topology and convexity
  std::optional<int> self_intersections, cusps;
  std::optional<std::optional<geom::ExactBox>> box;  // computed on demand (an arrangement more)
};

// A value known to lie in [lo, hi]: exact when lo == hi; the extremes of a region are
// algebraic numbers known through enclosures.
struct Interval {
  Q lo, hi;
};

Truth compare(const Interval& l, Rel r, const Interval& x) {
  auto less = [](const Interval& a, const Interval& b) {  // a < b: yes, no, or unknown
    return a.hi < b.lo ? Truth::yes : a.lo >= b.hi ? Truth::no : Truth::unknown;
  };
  auto flip = [](Truth t) { return t == Truth::unknown ? t : t == Truth::yes ? Truth::no : Truth::yes; };
  const bool exact = l.lo == l.hi && x.lo == x.hi;
  Truth eq = exact ? truth(l.lo == x.lo) : (l.hi < x.lo || x.hi < l.lo) ? Truth::no : Truth::unknown;
  switch (r) {
    case Rel::lt: return exact ? truth(l.lo < x.lo) : less(l, x);
    case Rel::le: return exact ? truth(l.lo <= x.lo) : flip(less(x, l));
    case Rel::gt: return exact ? truth(l.lo > x.lo) : less(x, l);
    case Rel::ge: return exact ? truth(l.lo >= x.lo) : flip(less(l, x));
    case Rel::eq: return eq;
    case Rel::ne: return flip(eq);
  }
  return Truth::unknown;
}

Interval exactly(const Q& q) { return {q, q}; }

std::optional<Interval> numeric(const std::string& name, Facts& f) {
  if (name == "region_components") return exactly(Q(f.region->topology.components));
  if (name.rfind("sup_", 0) == 0 || name.rfind("inf_", 0) == 0) {
    // The exact extremes of a bounded, non-empty region; otherwise undecided.
    if (!f.box) f.box = geom::ExactRegion(*f.section).exact_box();
    if (!*f.box) return std::nullopt;
    const geom::ExactBox& b = **f.box;
    const geom::ExtremeValue& e = name == "sup_k1" ? b.k1_sup : name == "inf_k1" ? b.k1_inf : name == "sup_k2" ? b.k2_sup : b.k2_inf;
    return Interval{e.lo, e.hi};
  }
  const geom::ParametricCurve curve = geom::as_parametric(f.region->dd);
  if (name == "curve_cusps") {
    if (!f.cusps) f.cusps = static_cast<int>(geom::analyse_curve(curve).singular.size());
    return exactly(Q(*f.cusps));
  }
  if (!f.self_intersections) {
    const auto si = geom::find_self_intersections(curve);
    if (si.overlap) return std::nullopt;  // infinitely many
    f.self_intersections = static_cast<int>(si.points.size());
  }
  return exactly(Q(*f.self_intersections));
}

Truth decide(const Term& t, const std::vector<Q>& v, Facts& f) {
  if (t.predicate) {
    Truth r = Truth::unknown;
    if (*t.predicate == "stable") r = truth(is_stable(f.a));
    else if (*t.predicate == "region_empty") r = truth(f.region->topology.empty);
    else if (*t.predicate == "region_bounded") r = truth(!f.region->topology.empty && !f.region->topology.unbounded);
    else if (*t.predicate == "region_convex")
      r = f.region->topology.empty ? Truth::yes
          : f.region->convexity.convex ? truth(*f.region->convexity.convex) : Truth::unknown;
    if (t.negated && r != Truth::unknown) r = r == Truth::yes ? Truth::no : Truth::yes;
    return r;
  }
  auto value = [&](const Side& s) {
    return s.predicate ? numeric(*s.predicate, f) : std::optional<Interval>(exactly(eval(s.expr, v)));
  };
  const auto l = value(t.lhs), r = value(t.rhs);
  if (!l || !r) return Truth::unknown;
  return compare(*l, t.rel, *r);
}

Truth all(const std::vector<Term>& ts, const std::vector<Q>& v, Facts& f, std::string& detail) {
  Truth r = Truth::yes;
  for (const auto& t : ts) {
    const Truth x = decide(t, v, f);
    detail += "\"" + t.text + "\" " + std::string(to_string(x)) + "; ";
    if (x == Truth::no) r = Truth::no;
    else if (x == Truth::unknown && r == Truth::yes) r = Truth::unknown;
  }
  return r;
}

// The floating truth margin of a term (positive: true), when it has one.
std::optional<double> float_truth(const Term& t, const std::vector<double>& v, const std::vector<double>& a) {
  if (t.predicate) {
    if (*t.predicate != "stable") return std::nullopt;
    const double m = -max_real_part(a);
    return t.negated ? -m : m;
  }
  if (t.lhs.predicate || t.rhs.predicate) return std::nullopt;
  const double l = eval(t.lhs.expr, v), r = eval(t.rhs.expr, v), scale = 1 + std::fabs(l) + std::fabs(r);
  switch (t.rel) {
    case Rel::lt:
    case Rel::le: return (r - l) / scale;
    case Rel::gt:
    case Rel::ge: return (l - r) / scale;
    case Rel::eq: return -std::fabs(l - r) / scale;
    case Rel::ne: return std::fabs(l - r) / scale;
  }
  return std::nullopt;
}

// ---- Reading the TOML ----

std::string text_of(const toml::node& n) {
  std::ostringstream o;
  if (n.is_string()) o << *n.value<std::string>();
  else if (n.is_integer()) o << *n.value<std::int64_t>();
  else if (n.is_floating_point()) o << *n.value<double>();
  else if (n.is_boolean()) o << (*n.value<bool>() ? "true" : "false");
  else if (n.is_array()) o << "[...]";
  else if (n.is_table()) o << "{...}";
  else o << "a date or time";
  return o.str();
}

const toml::node& need(const toml::table& t, const std::string& key, const std::string& path, const toml::node& owner,
                       const std::string& expected) {
  const toml::node* n = t.get(key);
  if (!n) bad(at(path, owner), "", "'" + key + "' is missing", expected);
  return *n;
}

std::string string_at(const toml::node& n, const std::string& path, const std::string& expected) {
  if (!n.is_string()) bad(at(path, n), text_of(n), "wrong type: not a string", expected);
  return *n.value<std::string>();
}

Q rational_at(const toml::node& n, const std::string& path) {
  const std::string expected = "an exact rational: an integer or a string such as \"3/4\" or \"-2\"";
  if (!n.is_string() && !n.is_integer()) bad(at(path, n), text_of(n), "wrong type: not an exact rational", expected);
  const std::string s = text_of(n);
  if (s.size() > kMaxDigits) bad(at(path, n), s.substr(0, 40) + "...", "a number with more than " + std::to_string(kMaxDigits) + " digits", expected);
  try {
    return parse_rational(s, at(path, n).str());
  } catch (const Error&) {
    bad(at(path, n), s, "not an exact rational", expected);
  }
}

std::vector<std::string> strings_at(const toml::node& n, const std::string& path, const std::string& expected) {
  std::vector<std::string> out;
  if (n.is_string()) return {*n.value<std::string>()};
  const toml::array* a = n.as_array();
  if (!a) bad(at(path, n), text_of(n), "wrong type: neither a string nor a list of strings", expected);
  for (const auto& e : *a) out.push_back(string_at(e, path, expected));
  return out;
}

}  // namespace

FileClaim load_claim_text(const std::string& text, const std::string& path) {
  if (text.size() > kMaxFileBytes)
    bad({path, 1, 1}, std::to_string(text.size()) + " bytes", "the file is too large", "at most 1 MB");
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    bad({path, e.source().begin.line, e.source().begin.column}, "", std::string("not valid TOML: ") + std::string(e.description()),
        "a TOML claim file (see examples/)");
  }
  const toml::node& root = doc;
  auto model = std::make_shared<Model>();
  FileClaim fc;
  fc.path = path;
  Claim& c = fc.claim;
  c.file = path;
  for (const auto& [key, node] : doc)
    if (std::string k(key.str()); k != "id" && k != "statement" && k != "source" && k != "reading" && k != "expect" &&
                                   k != "parameters" && k != "polynomial" && k != "plane" && k != "section" && k != "claim")
      bad(at(path, node), k, "unknown key",
          "id, statement, source, reading, expect, [parameters], [polynomial], [plane] or [section], [claim]");
  c.id = string_at(need(doc, "id", path, root, "id = \"my.claim\""), path, "a string id");
  if (c.id.empty() || c.id.size() > 100 || c.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789._-") != std::string::npos)
    bad(at(path, *doc.get("id")), c.id, "not a valid id", "1 to 100 characters of a-z, 0-9, '.', '_' and '-'");
  if (find_claim(c.id)) bad(at(path, *doc.get("id")), c.id, "the id of a built-in claim", "an id of your own");
  c.statement = string_at(need(doc, "statement", path, root, "statement = \"...\""), path, "a string");
  c.source = doc.get("source") ? string_at(*doc.get("source"), path, "a string") : path;
  c.reading = doc.get("reading") ? string_at(*doc.get("reading"), path, "a string") : "as stated in " + path;
  c.normalisation = "none (a claim file)";
  if (const toml::node* e = doc.get("expect")) {
    fc.expect = string_at(*e, path, "\"confirmed\" or \"refuted\"");
    if (*fc.expect != "confirmed" && *fc.expect != "refuted")
      bad(at(path, *e), *fc.expect, "not a verdict to expect", "\"confirmed\" or \"refuted\"");
  }

  // Parameters, in the table's (alphabetical) order.
  Symbols symbols;
  const toml::node& params_node = need(doc, "parameters", path, root, "a [parameters] table");
  const toml::table* params = params_node.as_table();
  if (!params) bad(at(path, params_node), text_of(params_node), "wrong type: not a table", "[parameters]");
  if (params->size() > kMaxParameters)
    bad(at(path, params_node), std::to_string(params->size()), "too many parameters", "at most 32");
  for (const auto& [key, node] : *params) {
    Parameter p;
    p.name = std::string(key.str());
    if (p.name.empty() || !std::isalpha(static_cast<unsigned char>(p.name[0])) ||
        p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos ||
        p.name.find("__") != std::string::npos ||
        std::find(kBoolean.begin(), kBoolean.end(), p.name) != kBoolean.end() ||
        std::find(kNumeric.begin(), kNumeric.end(), p.name) != kNumeric.end() || p.name == "not" || p.name == "I" ||
        p.name == "Pi" || p.name == "Euler" || p.name == "Catalan")
      bad(at(path, node), p.name, "not a usable parameter name", "a letter, then letters, digits or single '_' (not a predicate or a GiNaC constant)");
    const toml::node* range = &node;
    if (const toml::table* t = node.as_table()) {
      for (const auto& [k, v] : *t)
        if (k.str() != "range" && k.str() != "linear" && k.str() != "integer")
          bad(at(path, v), std::string(k.str()), "unknown key", "range, linear, integer");
      range = &need(*t, "range", path, node, "range = [lo, hi]");
      if (const toml::node* l = t->get("linear")) {
        if (!l->is_boolean()) bad(at(path, *l), text_of(*l), "wrong type: not a boolean", "true or false");
        p.linear = *l->value<bool>();
      }
      if (const toml::node* i = t->get("integer")) {
        if (!i->is_boolean()) bad(at(path, *i), text_of(*i), "wrong type: not a boolean", "true or false");
        p.integer = *i->value<bool>();
      }
    }
    const toml::array* r = range->as_array();
    if (!r || r->size() != 2) bad(at(path, *range), text_of(*range), "not a range", "[lo, hi] with lo <= hi, exact rationals");
    p.lo = rational_at(*r->get(0), path);
    p.hi = rational_at(*r->get(1), path);
    if (p.lo > p.hi) bad(at(path, *range), text_of(*range), "an inverted range (lo > hi)", "[lo, hi] with lo <= hi");
    if (p.integer && (p.lo.get_den() != 1 || p.hi.get_den() != 1))
      bad(at(path, *range), text_of(*range), "an integer parameter with a fractional bound", "integer bounds");
    symbols.index[p.name] = c.parameters.size();
    symbols.names.push_back(p.name);
    symbols.table[p.name] = GiNaC::symbol(p.name);
    c.parameters.push_back(p);
  }
  model->names = symbols.names;

  // The polynomial.
  const toml::node& poly_node = need(doc, "polynomial", path, root, "a [polynomial] table with coefficients = [...]");
  const toml::table* poly = poly_node.as_table();
  if (!poly) bad(at(path, poly_node), text_of(poly_node), "wrong type: not a table", "[polynomial]");
  const toml::node& coeffs = need(*poly, "coefficients", path, poly_node, "coefficients = [\"a0\", \"a1\", ..., \"1\"] (ascending)");
  const toml::array* list = coeffs.as_array();
  if (!list || list->size() < 2) bad(at(path, coeffs), text_of(coeffs), "not a list of at least two coefficients", "[\"a0\", \"a1\", ...], ascending");
  if (list->size() > kMaxDegree + 1)
    bad(at(path, coeffs), std::to_string(list->size() - 1), "the degree is too large", "degree at most 64");
  for (const auto& e : *list) {
    if (e.is_integer()) {
      model->coefficients.push_back(expression(text_of(e), symbols, at(path, e)));
      continue;
    }
    model->coefficients.push_back(expression(string_at(e, path, "an expression in a string, or an integer"), symbols, at(path, e)));
  }

  // The plane or section.
  if (const toml::node* pl = doc.get("plane")) {
    const toml::table* t = pl->as_table();
    if (!t) bad(at(path, *pl), text_of(*pl), "wrong type: not a table", "[plane] with axes = [i, j]");
    const toml::node& axes = need(*t, "axes", path, *pl, "axes = [i, j]");
    const toml::array* ax = axes.as_array();
    if (!ax || ax->size() != 2 || !ax->get(0)->is_integer() || !ax->get(1)->is_integer())
      bad(at(path, axes), text_of(axes), "not two coefficient indices", "axes = [i, j] with 0 <= i < j <= degree");
    const auto i = *ax->get(0)->value<std::int64_t>(), j = *ax->get(1)->value<std::int64_t>();
    if (!(0 <= i && i < j && j < static_cast<std::int64_t>(list->size())))
      bad(at(path, axes), text_of(axes), "not a plane of the polynomial's coefficients", "axes = [i, j] with 0 <= i < j <= degree");
    model->plane = {static_cast<int>(i), static_cast<int>(j)};
  }
  if (const toml::node* sc = doc.get("section")) {
    if (model->plane) bad(at(path, *sc), "", "both [plane] and [section]", "one of them");
    const toml::table* t = sc->as_table();
    if (!t) bad(at(path, *sc), text_of(*sc), "wrong type: not a table", "[section] with p0, p1, p2");
    std::array<std::vector<Expr>, 3> ps;
    for (int k = 0; k < 3; ++k) {
      const std::string key = "p" + std::to_string(k);
      const toml::node& n = need(*t, key, path, *sc, key + " = [coefficients, ascending]");
      const toml::array* a = n.as_array();
      if (!a || a->empty() || a->size() > kMaxDegree + 1)
        bad(at(path, n), text_of(n), "not a coefficient list", "1 to 65 expressions, ascending");
      for (const auto& e : *a)
        ps[static_cast<std::size_t>(k)].push_back(
            expression(e.is_integer() ? text_of(e) : string_at(e, path, "an expression"), symbols, at(path, e)));
    }
    model->section = ps;
  }

  // The claim.
  const toml::node& claim_node = need(doc, "claim", path, root, "a [claim] table with hypotheses and conclusion");
  const toml::table* claim = claim_node.as_table();
  if (!claim) bad(at(path, claim_node), text_of(claim_node), "wrong type: not a table", "[claim]");
  for (const auto& [k, v] : *claim)
    if (k.str() != "hypotheses" && k.str() != "conclusion")
      bad(at(path, v), std::string(k.str()), "unknown key", "hypotheses, conclusion");
  auto terms = [&](const toml::node& n, std::vector<Term>& out) {
    const std::string expected = "a term or a list of terms, such as \"stable\" or \"a2*a3 > a1\"";
    const auto texts = strings_at(n, path, expected);
    if (texts.size() > kMaxTerms) bad(at(path, n), std::to_string(texts.size()), "too many terms", "at most 32");
    const toml::array* a = n.as_array();
    for (std::size_t i = 0; i < texts.size(); ++i) out.push_back(term(texts[i], symbols, at(path, a ? *a->get(i) : n)));
  };
  if (const toml::node* h = claim->get("hypotheses")) terms(*h, model->hypotheses);
  terms(need(*claim, "conclusion", path, claim_node, "conclusion = \"...\""), model->conclusion);
  if (model->conclusion.empty()) bad(at(path, claim_node), "", "an empty conclusion", "at least one term");
  for (const auto* ts : {&model->hypotheses, &model->conclusion})
    for (const auto& t : *ts) model->needs_region = model->needs_region || t.needs_region();
  if (model->needs_region && !model->plane && !model->section)
    bad(at(path, claim_node), "", "region and curve predicates need a plane or a section", "a [plane] or [section] table");

  c.evaluate = [model](const Point& p) {
    Evaluation e;
    Facts f;
    f.a = model->polynomial_at(p.values);
    if (f.a.back() == 0) fail("degenerate-polynomial", "claim file", "", "the leading coefficient vanishes at this point", "");
    f.section = model->section_at(p.values, f.a);
    if (model->needs_region) {
      f.region = section_region(*f.section, true);
    }
    std::string detail = "P with " + describe(f.a) + ": ";
    e.hypothesis = all(model->hypotheses, p.values, f, detail);
    e.conclusion = e.hypothesis == Truth::no ? Truth::unknown : all(model->conclusion, p.values, f, detail);
    if (detail.size() >= 2) detail.resize(detail.size() - 2);
    e.detail = detail + " (exact)";
    e.witnesses.push_back(polynomial_witness("P at the point", f.a));
    if (f.section) {
      e.plot = f.section;
      if (model->plane) e.witnesses.push_back({"the plane", "", plane_command("region", f.a, model->plane->first, model->plane->second)});
    }
    return e;
  };
  if (!model->needs_region)  // every term has a floating view
    c.margin = [model](const std::vector<double>& v) {
      std::vector<double> a;
      for (const auto& k : model->coefficients) a.push_back(eval(k, v));
      double m = HUGE_VAL, worst = -HUGE_VAL;
      for (const auto& t : model->hypotheses) m = std::min(m, float_truth(t, v, a).value_or(0));
      for (const auto& t : model->conclusion) worst = std::max(worst, -float_truth(t, v, a).value_or(0));
      return std::min(m, worst);
    };
  return fc;
}

std::vector<FileClaim> load_claim_files(const std::vector<std::string>& paths) {
  std::vector<FileClaim> out;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("bad-claim-file", path, path, "the file cannot be read", "a readable claim file");
    std::ostringstream s;
    s << in.rdbuf();
    out.push_back(load_claim_text(s.str(), path));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].claim.id == out.back().claim.id)
        fail("bad-claim-file", path, out.back().claim.id, "the same id as a claim of " + out[i].path, "distinct ids");
  }
  return out;
}

}  // namespace stabgeom::proofs
