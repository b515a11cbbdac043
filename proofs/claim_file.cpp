// Claim files (claim_file.hpp). The TOML side is toml++; every expression and formula is
// parsed by the claim language (formula.hpp) into one typed tree, which the exact
// evaluator, the floating margin and the canonical printer share.
#include "proofs/claim_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "geom/error.hpp"
#include "proofs/formula.hpp"
#include "proofs/formula_eval.hpp"
#include "proofs/hermite.hpp"
#include "proofs/samplers.hpp"
#include "proofs/scaling.hpp"
#include "proofs/symmetry.hpp"

namespace stabgeom::proofs {
namespace {

namespace F = formula;

constexpr std::size_t kMaxParameters = 32, kMaxInstanceParameters = 64, kMaxInstances = 64, kMaxDegree = 64,
                      kMaxTerms = 32, kMaxUses = 16, kMaxDigits = 300, kMaxFileBytes = 1 << 20;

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

// A text of the claim language inside a TOML string: parsed, and its problems placed at
// their column (the string's opening quote, plus one, plus the offset).
struct Text {
  std::string text;
  Place where;
  F::Node tree;
  std::vector<Text> elements;  // a coefficient list's entries (then `tree` is built from them)
};

Place inside(const Text& t, std::size_t pos) {
  Place p = t.where;
  p.column += pos + 1;
  return p;
}

[[noreturn]] void bad_text(const Text& t, const F::Problem& e) {
  bad(inside(t, e.pos), t.text, e.reason, e.expected.empty() ? "a formula of the claim language (README.md)" : e.expected);
}

Text parse_text(const std::string& text, const Place& where) {
  Text t{text, where, {}, {}};
  try {
    t.tree = F::parse(text);
  } catch (const F::Problem& e) {
    bad_text(t, e);
  }
  return t;
}

void resolve_text(Text& t, F::Scope& scope) {
  if (t.elements.empty()) {
    try {
      F::resolve(t.tree, scope);
    } catch (const F::Problem& e) {
      bad_text(t, e);
    }
    return;
  }
  // A coefficient list: c0 + c1*s + c2*s^2 + ..., each entry free of s.
  F::Node sum;
  for (std::size_t k = 0; k < t.elements.size(); ++k) {
    Text& e = t.elements[k];
    resolve_text(e, scope);
    if (e.tree.type == F::Type::boolean || e.tree.type == F::Type::polynomial)
      bad(inside(e, 0), e.text, "a coefficient that is " + std::string(F::to_string(e.tree.type)),
          "an expression free of s (or write the polynomial in s as a string)");
    F::Node term = e.tree;
    if (k > 0) {
      F::Node s;
      s.kind = F::Node::Kind::name, s.name = "s", s.ref = F::Ref::s, s.type = F::Type::polynomial;
      F::Node power = s;
      if (k > 1) {
        F::Node exponent;
        exponent.value = Q(static_cast<long>(k)), exponent.type = F::Type::integer;
        power = F::Node{};
        power.kind = F::Node::Kind::pow, power.type = F::Type::polynomial;
        power.args = {s, exponent};
      }
      if (term.kind == F::Node::Kind::number && term.value == 1) {
        term = power;
      } else {
        F::Node product;
        product.kind = F::Node::Kind::mul, product.type = F::Type::polynomial;
        product.args = {term, power};
        term = std::move(product);
      }
    }
    if (k == 0) {
      sum = std::move(term);
      continue;
    }
    F::Node next;
    next.kind = F::Node::Kind::add, next.type = F::Type::polynomial;
    next.args = {std::move(sum), std::move(term)};
    sum = std::move(next);
  }
  t.tree = std::move(sum);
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



void only_keys(const toml::table& t, const std::string& path, std::initializer_list<const char*> keys, const std::string& expected) {
  for (const auto& entry : t) {  // (no structured binding: clang 14 cannot capture one)
    const std::string_view key = entry.first.str();
    if (std::none_of(keys.begin(), keys.end(), [&](const char* x) { return key == x; }))
      bad(at(path, entry.second), std::string(key), "unknown key", expected);
  }
}

bool flag_at(const toml::node* n, const std::string& path) {
  if (!n) return false;
  if (!n->is_boolean()) bad(at(path, *n), text_of(*n), "wrong type: not a boolean", "true or false");
  return *n->value<bool>();
}

// A coefficient list (ascending): each entry an expression free of s, resolved on its own
// (so that errors name the entry), then joined into c0 + c1*s + c2*s^2 + ...
Text coefficient_list(const toml::node& n, const std::string& path, std::size_t min_size = 2) {
  const toml::array* list = n.as_array();
  if (!list || list->size() < min_size)
    bad(at(path, n), text_of(n), "not a list of at least " + std::to_string(min_size) + " coefficients", "[\"a0\", \"a1\", ...], ascending");
  if (list->size() > kMaxDegree + 1)
    bad(at(path, n), std::to_string(list->size() - 1), "the degree is too large", "degree at most 64");
  Text t{"[...]", at(path, n), {}, {}};
  for (const auto& e : *list)
    t.elements.push_back(parse_text(e.is_integer() ? text_of(e) : string_at(e, path, "an expression in a string, or an integer"), at(path, e)));
  return t;
}

// Reads a claim file: a regular file only (a FIFO or a device is refused before it can
// block or stream forever), at most 1 MB, with the bound applied while reading.
std::string read_claim_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail("bad-claim-file", path, path, std::string("the file cannot be read: ") + std::strerror(errno), "a readable claim file");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    fail("bad-claim-file", path, path,
         S_ISDIR(st.st_mode) ? "a directory, not a claim file" : "not a regular file (a FIFO, a device or a socket)",
         "a claim file (TOML)");
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail("bad-claim-file", path, path, std::string("the file cannot be read: ") + std::strerror(errno), "a readable claim file");
    }
    if (got == 0) break;
    text.append(buf, static_cast<std::size_t>(got));
    if (text.size() > kMaxFileBytes)
      bad({path, 1, 1}, "more than " + std::to_string(kMaxFileBytes) + " bytes", "the file is too large", "at most 1 MB");
  }
  return text;
}

// Every region predicate that names a polynomial needs the [plane]; the section's take none.
void check_regions(const Text& t, const F::Node& n, bool plane) {
  if (n.kind == F::Node::Kind::call && F::is_region_predicate(n.name) && F::polynomial_arguments(n) > 0 && !plane)
    bad(inside(t, n.pos), t.text, "region and curve predicates need a plane or a section", "a [plane] or [section] table");
  for (const auto& a : n.args) check_regions(t, a, plane);
}

// ---- The claim's model ----

struct Model {
  F::Scope scope;
  F::Plane plane;
  // [plot]: the coefficient plane a report draws for each instance, with the instance's
  // own point marked, when no region predicate chose one.
  std::optional<std::pair<int, int>> plot_axes;
  std::size_t plot_polynomial = 0;
  std::vector<Text> hypotheses;
  Text conclusion;
  // lemma = "..." in [claim]: an intermediate statement, proved as a part of its own
  // (hypotheses => lemma) and then assumed (hypotheses and lemma => conclusion).
  std::optional<Text> lemma;
  bool needs_region = false;
};

// The formula a part evaluates: its hypotheses (the file's, and an iff's premise) and its
// conclusion.
struct Goal {
  std::vector<const F::Node*> hypotheses;
  const F::Node* conclusion = nullptr;
};

Goal goal_of(const Model& m, const std::string& direction) {
  Goal g;
  for (const auto& h : m.hypotheses) g.hypotheses.push_back(&h.tree);
  const F::Node& c = m.conclusion.tree;
  if (direction.empty()) {
    g.conclusion = &c;
  } else {
    const bool forward = direction == "=>";
    g.hypotheses.push_back(&c.args[forward ? 0 : 1]);
    g.conclusion = &c.args[forward ? 1 : 0];
  }
  return g;
}

Evaluation evaluate(const Model& m, const F::Instance& instance, const Goal& g, const Point& p) {
  Evaluation e;
  F::Exact x(m.scope, m.plane, instance, p.values);
  std::string terms;
  auto decide = [&](const F::Node& n) {
    Truth t = Truth::unknown;
    try {
      t = x.truth(n);
    } catch (const F::Undecided&) {
    }
    terms += "\"" + F::print(n) + "\" " + std::string(to_string(t)) + "; ";
    return t;
  };
  e.hypothesis = Truth::yes;
  for (const F::Node* h : g.hypotheses) {
    const Truth t = decide(*h);
    if (t == Truth::no) {
      e.hypothesis = Truth::no;
      break;  // the rest need not be computed (nor be defined here)
    }
    if (t == Truth::unknown) e.hypothesis = Truth::unknown;
  }
  e.conclusion = e.hypothesis == Truth::no ? Truth::unknown : decide(*g.conclusion);
  std::string polys;
  for (const auto& [slot, c] : x.computed())
    polys += m.scope.polynomials[slot].name + " = " + geom::to_string(geom::Polynomial(c)) + "; ";
  if (terms.size() >= 2) terms.resize(terms.size() - 2);
  e.detail = (instance.label.empty() ? "" : instance.label + ": ") + polys + terms + " (exact)";
  e.witnesses = x.witnesses();
  e.plot = x.plotted();
  if (!e.plot && m.plot_axes) {
    try {
      const std::vector<Q> a = x.polynomial(m.scope.polynomials[m.plot_polynomial].tree);
      if (static_cast<long>(a.size()) > m.plot_axes->second) plot_plane(e, a, m.plot_axes->first, m.plot_axes->second, true);
    } catch (const Error&) {  // a point where the polynomial degenerates: no plot
    } catch (const F::Undecided&) {
    }
  }
  return e;
}

double margin(const Model& m, const F::Instance& instance, const Goal& g, const std::vector<double>& v) {
  auto finite = [](double t) { return std::isnan(t) ? 0.0 : t; };
  double h = HUGE_VAL;
  for (const F::Node* n : g.hypotheses) h = std::min(h, finite(F::floating_truth(*n, m.scope, instance, v)));
  // The hypothesis' violation first: every point where it fails scores below every point
  // where it holds (in (-2, -1) against (-1, 1)), so the search moves into its region first.
  auto squash = [](double x) { return x / (1 + std::fabs(x)); };
  if (h < 0) return -1 + squash(h);
  return squash(std::min(h, -finite(F::floating_truth(*g.conclusion, m.scope, instance, v))));
}

// The canonical text of the claim, for reports: "hypotheses ⇒ conclusion".
std::string canonical(const Model& m) {
  std::string h;
  for (const auto& t : m.hypotheses) h += (h.empty() ? "" : " and ") + F::print(t.tree);
  return (h.empty() ? "" : h + " => ") + F::print(m.conclusion.tree);
}

// An index outside its parameter's indices is an error of the file, not of a point: each
// instance's definitions and (region-free) formulas are evaluated once at the space's
// lower corner, and only that error is reported from there.
void probe_indices(const Model& m, const std::vector<Text>& polys, const F::Instance& instance, const Claim& c,
                   const Place& where) {
  std::vector<Q> corner;
  for (const Parameter& p : c.parameters) corner.push_back(p.lo);
  F::Exact x(m.scope, m.plane, instance, corner);
  auto probe = [&](const std::function<void()>& f, const std::string& text) {
    try {
      f();
    } catch (const Error& e) {
      if (e.reason().rfind("an index", 0) == 0)  // outside the indices, or not an integer
        bad(where, e.read(), e.reason() + " in \"" + text + "\"" + (instance.label.empty() ? "" : " at " + instance.label), e.expected());
    } catch (const F::Undecided&) {
    }
  };
  for (std::size_t k = 0; k < m.scope.polynomials.size(); ++k)
    probe([&] { x.polynomial(m.scope.polynomials[k].tree); }, polys[k].text);
  std::vector<const Text*> formulas;
  for (const auto& h : m.hypotheses) formulas.push_back(&h);
  formulas.push_back(&m.conclusion);
  for (const Text* t : formulas)
    if (!F::uses_region(t->tree, m.scope)) probe([&] { x.truth(t->tree); }, t->text);
}

// A parameter's entry: its range, flags and (for an indexed one) its indices.
struct Declared {
  Parameter parameter;
  bool indexed = false;
  Text lo, hi;  // the indices' bounds
};

}  // namespace

const Claim& FileClaim::instance_for(std::string_view params) const {
  if (instances.size() == 1) return instances.front().whole;
  std::map<std::string, std::string> given;
  std::string item;
  std::istringstream in{std::string(params)};
  while (std::getline(in, item, ','))
    if (const auto eq = item.find('='); eq != std::string::npos) given[item.substr(0, eq)] = item.substr(eq + 1);
  std::string names;
  for (const auto& inst : instances) {
    bool match = true;
    for (const auto& [name, value] : inst.families) {
      const auto it = given.find(name);
      match = match && it != given.end() && it->second == std::to_string(value);
    }
    if (match) return inst.whole;
  }
  for (const auto& [name, value] : instances.front().families) names += (names.empty() ? "" : ", ") + name;
  fail("bad-params", "--params", std::string(params), "no instance of " + claim.id + " has these values of " + names,
       "one of " + instances.front().label + " ... " + instances.back().label);
}

namespace {

// Under a declared symmetry: a conjunct the provers left open is proved where the chain of
// conjuncts its symmetry links it to (k, image[k], image[image[k]], ...) reaches a proved one
// (symmetry.hpp: conjunct j at x is conjunct image[j] at sigma(x), and sigma keeps the
// domain and the hypotheses). A certified counterexample to a conjunct so proved is a bug.
void by_symmetry(const FileClaim::Instance& inst, std::vector<Verdict>& vs) {
  if (inst.parts.empty() || !inst.parts.front().statement.symmetry) return;
  const Symmetry& s = *inst.parts.front().statement.symmetry;
  std::vector<bool> proved;
  for (const Verdict& v : vs) proved.push_back(v.verdict == Outcome::confirmed && v.strength == Strength::proved);
  // Only parts not proved are changed, and a source is always a proved one: in place.
  for (std::size_t j = 0; j < vs.size(); ++j) {
    if (proved[j]) continue;
    const std::optional<std::size_t> source = proof_source(s, j, proved);
    if (!source) continue;
    const std::size_t k = *source;
    if (vs[j].verdict == Outcome::refuted)
      throw InternalError("the certified counterexample to " + inst.parts[j].label + " contradicts the proof of " +
                          inst.parts[k].label + " through the symmetry " + s.declared + " (checked when loaded): a bug");
    std::string chain;
    for (std::size_t i = j; i != k; i = s.image[i])
      chain += (chain.empty() ? "" : ", then ") + inst.parts[i].label + " at x is " + inst.parts[s.image[i]].label +
               " at sigma(x) times " + s.factor[i] + " > 0";
    Verdict& v = vs[j];
    v.verdict = Outcome::confirmed;
    v.strength = Strength::proved;
    v.by_symmetry = inst.parts[k].label;
    v.backend = vs[k].backend;
    v.encoding = vs[k].encoding;
    v.normalised = vs[k].normalised;
    v.seconds = 0, v.effort = 0;
    v.agreed.clear();
    v.stored.reset();
    v.confirmation.clear();
    v.certificate.reset();
    v.reason = "proved through the symmetry " + s.declared + " (checked exactly when loaded: it keeps the domain and the "
               "hypotheses) from the proof of " + inst.parts[k].label + ": " + chain + "; " + inst.parts[k].label + ": " +
               vs[k].reason;
  }
}

// A part whose conclusion has a certificate that needs no solver (hermite.hpp:
// solver_free_certificate, a positivity or else a Hermite certificate) is proved by it, in every run (it asks no
// solver); what the provers and the sampling said becomes its re-check.
void by_certificate(const FileClaim::Part& part, Verdict& v) {
  const std::optional<SolverFreeCertificate> c = solver_free_certificate(part);
  if (!c) return;
  const std::string& text = c->text;
  const std::string& backend = c->backend;
  (c->hermite ? v.hermite : v.positivity) = text;
  const std::string what = part.claim.id + (part.label.empty() ? "" : " (" + part.label + ")");
  if (v.verdict == Outcome::refuted)
    throw InternalError("the certified counterexample to " + what + " contradicts its " + backend + " (" + text + "): a bug");
  if (v.verdict == Outcome::confirmed && v.strength == Strength::proved) {
    v.agreed.push_back(backend);
    v.reason += "; agreed: the " + backend + " (" + text + ")";
    return;
  }
  v.reason = "proved by the " + backend + ", which needs no solver: " + text + "; besides, the sampling and the provers: " + v.reason;
  v.verdict = Outcome::confirmed;
  v.strength = Strength::proved;
  v.backend = backend;
  v.encoding = c->encoding;
  v.seconds = 0, v.effort = 0;
  v.agreed.clear();
  v.confirmation.clear();
  v.normalised.clear();  // the certificate is of the box itself (a Hermite one holds beyond it)
  v.stored.reset();
  v.certificate.reset();
}

// A counterexample to a claim's lemma (lemma = "...": the part hypotheses => lemma) refutes
// the lemma; it refutes the claim only where the claim itself fails at that point, which its
// exact evaluation decides. Elsewhere the claim is not proved through its lemma: inconclusive.
void by_lemma(const FileClaim::Instance& inst, const FileClaim::Part& part, Verdict& v) {
  if (!part.lemma || v.verdict != Outcome::refuted || !v.certificate) return;
  const Evaluation whole = inst.whole.evaluate(v.certificate->point);
  const std::string lemma = formula::print(*part.statement.conclusion);
  if (whole.violated()) {
    v.reason = "the counterexample to the lemma " + lemma + " violates the claim too: " + v.reason;
    return;
  }
  v.verdict = Outcome::inconclusive;
  v.strength = Strength::none;
  v.reason = "the lemma " + lemma + " is false at " + format_point(part.claim, v.certificate->point) +
             ", where the hypotheses hold, so the claim is not proved through it (the claim's conclusion there: " +
             std::string(to_string(whole.conclusion)) + ", decided exactly); the lemma's counterexample: " + v.reason;
  v.certificate.reset();
  v.found.reset();
}

}  // namespace

Verdict judge_file_claim(const FileClaim& f, const std::function<Verdict(const Claim&)>& judge, const Claim*& worst) {
  return judge_file_parts(f, [&](const FileClaim::Part& p) { return judge(p.claim); }, worst);
}

Verdict judge_file_parts(const FileClaim& f, const std::function<Verdict(const FileClaim::Part&)>& judge,
                         const Claim*& worst) {
  // Worse first: refuted, inconclusive, then confirmed by strength.
  auto rank = [](const Verdict& v) {
    if (v.verdict == Outcome::refuted) return 0;
    if (v.verdict == Outcome::inconclusive) return 1;
    if (v.strength == Strength::no_counterexample) return 2;
    if (v.strength == Strength::exact_instances) return 3;
    return 4;
  };
  Verdict combined;
  worst = nullptr;
  std::vector<PartVerdict> parts;
  for (const auto& inst : f.instances) {
    std::vector<Verdict> vs;
    for (const auto& part : inst.parts) {
      vs.push_back(judge(part));
      if (vs.back().interrupted) break;
      by_certificate(part, vs.back());
      by_lemma(inst, part, vs.back());
    }
    if (vs.size() == inst.parts.size()) by_symmetry(inst, vs);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      Verdict& v = vs[i];
      const FileClaim::Part& part = inst.parts[i];
      PartVerdict pv{part.label, part.direction, inst.families, v.verdict, v.strength, v.reason,
                     v.certificate ? v.certificate->recheck : "", v.decided, v.backend, v.encoding, v.seconds, v.effort,
                     v.agreed, v.stored, v.normalised, v.by_symmetry, v.positivity, v.hermite};
      parts.push_back(pv);
      if (!worst || rank(v) < rank(combined)) combined = std::move(v), worst = &part.claim;
      if (combined.interrupted) break;
    }
    if (combined.interrupted || (!vs.empty() && vs.back().interrupted)) break;
  }
  if (parts.size() > 1) {
    const PartVerdict& w = *std::find_if(parts.begin(), parts.end(), [&](const PartVerdict& p) {
      return p.verdict == combined.verdict && p.strength == combined.strength;
    });
    // Name the part the reason is about, unless every part got the same verdict.
    const bool uniform = std::all_of(parts.begin(), parts.end(), [&](const PartVerdict& p) {
      return p.verdict == combined.verdict && p.strength == combined.strength;
    });
    if (uniform)
      combined.reason = "each of the " + std::to_string(parts.size()) + " parts (" + parts.front().label + " ... " +
                        parts.back().label + "), e.g. " + parts.front().label + ": " + parts.front().reason;
    else if (combined.reason.rfind(w.label + ": ", 0) != 0)
      combined.reason = w.label + ": " + combined.reason;
    combined.parts = std::move(parts);
  }
  return combined;
}

namespace {

// Reads one claim file, in steps (after QEPCAD B's numbered steps): each member reads one
// part of the file, and the state they share is the reader's.
//
//   Input:  a TOML text of at most 1 MB, and the path that names it in errors.
//   Output: a FileClaim whose every formula is parsed, resolved and typed, with one
//           instance per combination of the degrees' values and one part per instance and
//           direction of an iff; or Error (bad-claim-file) naming path:line:column, what
//           was read and what was expected, for the first thing that is wrong. Nothing is
//           judged while reading, except what decides the instances (the indices' bounds).
// A conclusion that splits into conjuncts (conjunct_parts): all(body, k, lo, hi), or A and B.
bool is_conjunction(const F::Node& c) {
  return c.kind == F::Node::Kind::logic_and || (c.kind == F::Node::Kind::call && c.builtin == F::BuiltinId::all);
}

class ClaimFileReader {
 public:
  ClaimFileReader(const std::string& text, const std::string& path, bool builtin)
      : text_(text), path_(path), builtin_(builtin), model_(std::make_shared<Model>()), scope_(model_->scope) {}

  FileClaim read() {
    parse_toml();         // Step 1: the TOML.
    read_header();        // Step 2: id, statement and the other strings; [[checks]]; expect.
    read_parameters();    // Step 3: [parameters].
    read_definitions();   // Step 4: [let], [polynomial] and [polynomials], in file order.
    read_geometry();      // Step 5: [plane], [plot] or [section].
    read_claim();         // Step 6: [claim]: hypotheses and conclusion.
    find_degrees();       // Step 7: which integer parameters are degrees (fixed per instance).
    resolve_all();        // Step 8: names resolved and types checked, definitions in order.
    read_scaling();       // Step 9: [scaling], its weights resolved (checked per instance).
    read_symmetry();      //          [symmetry], its map resolved (checked per instance).
    check_split();        //          split = true: the conclusion must be a conjunction.
    check_lemma();        //          lemma = "...": neither with an iff, a split nor a symmetry.
    build_instances();    // Step 10: an instance per degree combination, a part per direction
                          //          (or per conjunct, under a symmetry or a split), the scaling's
                          //          invariance and the symmetry checked exactly at each.
    fc_.claim = fc_.instances.front().whole;
    return std::move(fc_);
  }

 private:
  Place at(const toml::node& n) const { return proofs::at(path_, n); }
  const toml::node& need(const toml::table& t, const std::string& key, const toml::node& owner, const std::string& expected) const {
    return proofs::need(t, key, path_, owner, expected);
  }
  std::string string_at(const toml::node& n, const std::string& expected) const { return proofs::string_at(n, path_, expected); }

  void parse_toml() {
    if (text_.size() > kMaxFileBytes)
      bad({path_, 1, 1}, std::to_string(text_.size()) + " bytes", "the file is too large", "at most 1 MB");
    try {
      doc_ = toml::parse(text_, path_);
    } catch (const toml::parse_error& e) {
      const Place where{path_, e.source().begin.line, e.source().begin.column};
      // toml++ reports a string left open as whatever it met next (a newline, the end of
      // the file): name it for what it is when the line holds an unmatched quote.
      std::string line;
      {
        std::istringstream lines(text_);
        for (std::size_t k = 0; k < where.line && std::getline(lines, line); ++k) {
        }
      }
      std::size_t quotes = 0;
      for (std::size_t i = 0; i < line.size(); ++i)
        if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) ++quotes;
      if (std::string(e.description()).find("string") != std::string::npos && quotes % 2 == 1)
        bad(where, line, "an unterminated string: its closing quote is missing on this line", "\"...\" on one line");
      bad(where, "", std::string("not valid TOML: ") + std::string(e.description()), "a TOML claim file (see examples/)");
    }
  }

  void read_header() {
    fc_.path = path_;
    base_.file = path_;
    only_keys(doc_, path_,
              {"id", "statement", "source", "reading", "expect", "degree", "normalisation", "proof", "corrected_by", "fails_where",
               "parameters", "polynomial", "polynomials", "let", "plane", "section", "plot", "claim", "scaling", "symmetry", "checks"},
              "id, statement, source, reading, expect, degree, normalisation, proof, corrected_by, fails_where, [parameters], "
              "[polynomials] or [polynomial], [let], [plane] or [section], [plot], [claim], [scaling], [symmetry], [[checks]]");
    base_.id = string_at(need(doc_, "id", doc_, "id = \"my.claim\""), "a string id");
    // Ids name pages (claims/ID.md), anchors and commands: a-z, 0-9, '.', '_', '-', starting
    // with a letter or digit (no ".", "..", hidden pages).
    auto valid_id = [](const std::string& id) {
      return !id.empty() && id.size() <= 100 && std::isalnum(static_cast<unsigned char>(id.front())) &&
             id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789._-") == std::string::npos;
    };
    const char* kIdRule = "1 to 100 characters of a-z, 0-9, '.', '_' and '-', the first a letter or digit";
    if (!valid_id(base_.id)) bad(at(*doc_.get("id")), base_.id, "not a valid id", kIdRule);
    if (!builtin_ && find_claim(base_.id)) bad(at(*doc_.get("id")), base_.id, "the id of a built-in claim", "an id of your own");
    if (builtin_) base_.file.clear();
    base_.definition = text_;
    base_.statement = string_at(need(doc_, "statement", doc_, "statement = \"...\""), "a string");
    base_.source = doc_.get("source") ? string_at(*doc_.get("source"), "a string") : path_;
    base_.normalisation = doc_.get("normalisation") ? string_at(*doc_.get("normalisation"), "a string") : "none (a claim file)";
    if (const toml::node* n = doc_.get("proof")) base_.proof = string_at(*n, "the argument, in words");
    if (const toml::node* n = doc_.get("corrected_by")) {
      base_.corrected_by = string_at(*n, "a claim id");
      if (!valid_id(*base_.corrected_by)) bad(at(*n), *base_.corrected_by, "not a valid claim id", kIdRule);
    }
    if (const toml::node* n = doc_.get("fails_where")) base_.fails_where = string_at(*n, "a string");
    if (const toml::node* n = doc_.get("checks")) read_checks(*n);
    if (const toml::node* d = doc_.get("degree")) {
      if (!d->is_integer() || *d->value<std::int64_t>() < 1 || *d->value<std::int64_t>() > static_cast<std::int64_t>(kMaxDegree))
        bad(at(*d), text_of(*d), "not a degree", "degree = n, an integer from 1 to 64");
      fc_.degree = *d->value<std::int64_t>();
    }
    if (const toml::node* e = doc_.get("expect")) {
      const std::string expect = string_at(*e, "\"confirmed\" or \"refuted\"");
      fc_.expect = outcome_named(expect);
      if (fc_.expect == Outcome::inconclusive) fc_.expect.reset();
      if (!fc_.expect) bad(at(*e), expect, "not a verdict to expect", "\"confirmed\" or \"refuted\"");
    }
  }

  // [[checks]]: hand-derived instances, each a point with the truths expected there.
  void read_checks(const toml::node& n) {
    const toml::array* a = n.as_array();
    if (!a) bad(at(n), text_of(n), "wrong type: not an array of tables", "[[checks]] entries");
    for (const auto& e : *a) {
      const toml::table* t = e.as_table();
      if (!t) bad(at(e), text_of(e), "wrong type: not a table", "[[checks]] with params, hypothesis, conclusion, derivation");
      only_keys(*t, path_, {"params", "hypothesis", "conclusion", "derivation"}, "params, hypothesis, conclusion, derivation");
      auto truth_at = [&](const char* key) {
        const std::string v = string_at(need(*t, key, e, std::string(key) + " = \"true\""), "\"true\", \"false\" or \"unknown\"");
        const std::optional<Truth> truth = truth_named(v);
        if (!truth) bad(at(*t->get(key)), v, "not a truth value", "\"true\", \"false\" or \"unknown\"");
        return *truth;
      };
      fc_.checks.push_back({string_at(need(*t, "params", e, "params = \"name=value,...\""), "a string"), truth_at("hypothesis"),
                            truth_at("conclusion"),
                            string_at(need(*t, "derivation", e, "derivation = \"how the answer follows, by hand\""), "a string")});
    }
  }

  // A name a file declares (a parameter, a polynomial, a [let] entry): usable, and once.
  void claim_name(const std::string& name, const toml::node& n, const std::string& what) {
    if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0])) ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos ||
        F::is_builtin(name) || name == "s" || name == "and" || name == "or" || name == "not" || name == "implies" ||
        name == "iff" || name == "true" || name == "false")
      bad(at(n), name, "not a usable " + what + " name",
          "a letter, then letters, digits or '_' (not s, a keyword or a function such as stable)");
    if (!names_.insert(name).second)
      bad(at(n), name, "the name is declared twice", "distinct names for parameters, polynomials and [let] entries");
  }

  // Parameters, in the table's (alphabetical) order.
  void read_parameters() {
    const toml::node* params_node = doc_.get("parameters");
    if (!params_node) return;
    const toml::table* params = params_node->as_table();
    if (!params) bad(at(*params_node), text_of(*params_node), "wrong type: not a table", "[parameters]");
    if (params->size() > kMaxParameters) bad(at(*params_node), std::to_string(params->size()), "too many parameters", "at most 32");
    for (const auto& [key, node] : *params) declared_.push_back(read_parameter(std::string(key.str()), node));
  }

  Declared read_parameter(const std::string& name, const toml::node& node) {
    Declared d;
    Parameter& p = d.parameter;
    p.name = name;
    claim_name(p.name, node, "parameter");
    const toml::node* range = &node;
    if (const toml::table* t = node.as_table()) {
      only_keys(*t, path_, {"range", "linear", "integer", "indices", "special"}, "range, linear, integer, indices, special");
      if (const toml::node* sp = t->get("special")) {
        const toml::array* a = sp->as_array();
        if (!a) bad(at(*sp), text_of(*sp), "wrong type: not a list", "special = [exact rationals]: boundary cases drawn in a quarter of the draws");
        for (const auto& v : *a) p.special.push_back(rational_at(v, path_));
      }
      range = &need(*t, "range", node, "range = [lo, hi]");
      p.linear = flag_at(t->get("linear"), path_);
      p.integer = flag_at(t->get("integer"), path_);
      if (const toml::node* ix = t->get("indices")) {
        const toml::array* a = ix->as_array();
        if (!a || a->size() != 2)
          bad(at(*ix), text_of(*ix), "not the indices' bounds", "indices = [lo, hi]: integers or expressions in a degree, such as [0, \"n - 1\"]");
        d.indexed = true;
        auto bound = [&](const toml::node& b) {
          return parse_text(b.is_integer() ? text_of(b) : string_at(b, "an integer expression"), at(b));
        };
        d.lo = bound(*a->get(0));
        d.hi = bound(*a->get(1));
      }
    }
    const toml::array* r = range->as_array();
    if (!r || r->size() != 2) bad(at(*range), text_of(*range), "not a range", "[lo, hi] with lo <= hi, exact rationals");
    p.lo = rational_at(*r->get(0), path_);
    p.hi = rational_at(*r->get(1), path_);
    if (p.lo > p.hi) bad(at(*range), text_of(*range), "an inverted range (lo > hi)", "[lo, hi] with lo <= hi");
    if (p.integer && (p.lo.get_den() != 1 || p.hi.get_den() != 1))
      bad(at(*range), text_of(*range), "an integer parameter with a fractional bound", "integer bounds");
    if (p.integer && d.indexed) bad(at(node), p.name, "an indexed integer parameter", "integer = true or indices, not both");
    return d;
  }

  void read_definitions() {
    read_table("let", lets_, let_names_, false);
    if (const toml::node* legacy = doc_.get("polynomial")) {
      if (doc_.get("polynomials")) bad(at(*legacy), "", "both [polynomial] and [polynomials]", "one of them ([polynomial] names P)");
      const toml::table* t = legacy->as_table();
      if (!t) bad(at(*legacy), text_of(*legacy), "wrong type: not a table", "[polynomial]");
      only_keys(*t, path_, {"coefficients"}, "coefficients");
      const toml::node& coeffs = need(*t, "coefficients", *legacy, "coefficients = [\"a0\", \"a1\", ..., \"1\"] (ascending)");
      claim_name("P", coeffs, "polynomial");
      polys_.push_back(coefficient_list(coeffs, path_));
      poly_names_.push_back("P");
    }
    read_table("polynomials", polys_, poly_names_, true);
  }

  // One table of definitions, in file order (toml++ sorts keys).
  void read_table(const char* table, std::vector<Text>& out, std::vector<std::string>& out_names, bool lists) {
    const toml::node* n = doc_.get(table);
    if (!n) return;
    const toml::table* t = n->as_table();
    if (!t) bad(at(*n), text_of(*n), "wrong type: not a table", std::string("[") + table + "]");
    std::vector<std::pair<std::string, const toml::node*>> entries;
    for (const auto& [k, v] : *t) entries.emplace_back(std::string(k.str()), &v);
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
      const auto &x = a.second->source().begin, &y = b.second->source().begin;
      return std::make_pair(x.line, x.column) < std::make_pair(y.line, y.column);
    });
    for (const auto& [name, v] : entries) {
      claim_name(name, *v, lists ? "polynomial" : "[let]");
      if (lists && v->is_array()) out.push_back(coefficient_list(*v, path_));
      else out.push_back(parse_text(string_at(*v, lists ? "a polynomial in s, or a coefficient list" : "an expression or a formula"), at(*v)));
      out_names.push_back(name);
    }
  }

  // axes = [i, j] of a [plane] or [plot] table: 0 <= i < j <= the largest degree.
  std::pair<int, int> read_axes(const toml::table& t, const toml::node& owner) {
    const toml::node& ax_node = need(t, "axes", owner, "axes = [i, j]");
    const toml::array* ax = ax_node.as_array();
    if (!ax || ax->size() != 2 || !ax->get(0)->is_integer() || !ax->get(1)->is_integer())
      bad(at(ax_node), text_of(ax_node), "not two coefficient indices", "axes = [i, j] with 0 <= i < j");
    const auto i = *ax->get(0)->value<std::int64_t>(), j = *ax->get(1)->value<std::int64_t>();
    if (!(0 <= i && i < j && j <= static_cast<std::int64_t>(kMaxDegree)))
      bad(at(ax_node), text_of(ax_node), &owner == plane_node_ ? "not a plane of a polynomial's coefficients" : "not two coefficient indices",
          &owner == plane_node_ ? "axes = [i, j] with 0 <= i < j <= degree" : "axes = [i, j] with 0 <= i < j");
    return {static_cast<int>(i), static_cast<int>(j)};
  }

  void read_geometry() {
    plane_node_ = doc_.get("plane");
    if (plane_node_) {
      const toml::table* t = plane_node_->as_table();
      if (!t) bad(at(*plane_node_), text_of(*plane_node_), "wrong type: not a table", "[plane] with axes = [i, j]");
      only_keys(*t, path_, {"axes", "polynomial"}, "axes, polynomial");
      axes_ = read_axes(*t, *plane_node_);
      if (const toml::node* pn = t->get("polynomial")) {
        plane_polynomial_ = string_at(*pn, "the name of a polynomial");
        if (std::find(poly_names_.begin(), poly_names_.end(), plane_polynomial_) == poly_names_.end())
          bad(at(*pn), plane_polynomial_, "no such polynomial", "a name from [polynomials]");
      }
    }
    if (const toml::node* pl = doc_.get("plot")) {
      const toml::table* t = pl->as_table();
      if (!t) bad(at(*pl), text_of(*pl), "wrong type: not a table", "[plot] with axes = [i, j]");
      only_keys(*t, path_, {"axes", "polynomial"}, "axes, polynomial");
      model_->plot_axes = read_axes(*t, *pl);
      const std::string name = t->get("polynomial") ? string_at(*t->get("polynomial"), "the name of a polynomial")
                               : poly_names_.size() == 1 ? poly_names_[0]
                                                         : "P";
      const auto it = std::find(poly_names_.begin(), poly_names_.end(), name);
      if (it == poly_names_.end()) bad(at(*pl), name, "no such polynomial to plot", "polynomial = \"NAME\" from [polynomials]");
      model_->plot_polynomial = static_cast<std::size_t>(it - poly_names_.begin());
    }
    if (const toml::node* sc = doc_.get("section")) {
      if (plane_node_) bad(at(*sc), "", "both [plane] and [section]", "one of them");
      const toml::table* t = sc->as_table();
      if (!t) bad(at(*sc), text_of(*sc), "wrong type: not a table", "[section] with p0, p1, p2");
      only_keys(*t, path_, {"p0", "p1", "p2"}, "p0, p1, p2");
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string key = "p" + std::to_string(k);
        const toml::node& n = need(*t, key, *sc, key + " = [coefficients, ascending] or a polynomial in s");
        section_[k] = n.is_array() ? coefficient_list(n, path_, 1)
                                   : parse_text(string_at(n, "a coefficient list or a polynomial in s"), at(n));
      }
      has_section_ = true;
    }
  }

  // A formula, or a list of them (all must hold).
  std::vector<Text> formulas(const toml::node& n) {
    const std::string expected = "a formula or a list of formulas, such as \"stable(P)\" or \"a2*a3 > a1\"";
    std::vector<Text> out;
    if (n.is_string()) {
      out.push_back(parse_text(*n.value<std::string>(), at(n)));
      return out;
    }
    const toml::array* a = n.as_array();
    if (!a) bad(at(n), text_of(n), "wrong type: neither a string nor a list of strings", expected);
    if (a->size() > kMaxTerms) bad(at(n), std::to_string(a->size()), "too many terms", "at most 32");
    for (const auto& e : *a) out.push_back(parse_text(string_at(e, expected), at(e)));
    return out;
  }

  void read_claim() {
    claim_node_ = &need(doc_, "claim", doc_, "a [claim] table with hypotheses and conclusion");
    const toml::table* claim = claim_node_->as_table();
    if (!claim) bad(at(*claim_node_), text_of(*claim_node_), "wrong type: not a table", "[claim]");
    only_keys(*claim, path_, {"hypotheses", "conclusion", "split", "uses", "lemma"}, "hypotheses, conclusion, split, uses, lemma");
    if (const toml::node* h = claim->get("hypotheses")) model_->hypotheses = formulas(*h);
    conclusions_ = formulas(need(*claim, "conclusion", *claim_node_, "conclusion = \"...\""));
    if (conclusions_.empty()) bad(at(*claim_node_), "", "an empty conclusion", "at least one term");
    if (flag_at(claim->get("split"), path_)) split_node_ = claim->get("split");
    if (const toml::node* u = claim->get("uses")) read_uses(*u);
    if (const toml::node* l = claim->get("lemma")) {
      lemma_node_ = l;
      model_->lemma = parse_text(string_at(*l, "one formula, such as \"stable(H)\""), at(*l));
    }
  }

  // uses = ["id", ...] in [claim]: the claims this one's argument rests on (its lemmas), each
  // a built-in claim stated in the claim language. A user's file is checked against the
  // catalogue here; the catalogue's own files, which load before it exists, when it is made
  // (catalogue/data_claims.cpp).
  void read_uses(const toml::node& n) {
    const std::string expected = "a list of the ids of built-in claims stated in the claim language, such as [\"nik23.hb-phase.rate.every-n\"]";
    const toml::array* a = n.as_array();
    if (!a) bad(at(n), text_of(n), "wrong type: not a list of strings", expected);
    if (a->empty() || a->size() > kMaxUses) bad(at(n), std::to_string(a->size()) + " ids", "not 1 to 16 ids", expected);
    for (const auto& e : *a) {
      const std::string id = string_at(e, expected);
      if (id == base_.id) bad(at(e), id, "the claim's own id: a claim cannot rest on itself", expected);
      if (std::find(fc_.uses.begin(), fc_.uses.end(), id) != fc_.uses.end()) bad(at(e), id, "named twice", "distinct ids");
      if (!builtin_) {
        const Claim* used = find_claim(id);
        if (!used) bad(at(e), id, "no built-in claim has this id (stabgeom list shows them)", expected);
        if (!used->parts) bad(at(e), id, "a built-in claim stated in C++, whose parts no proof store holds", expected);
      }
      fc_.uses.push_back(id);
    }
  }

  // split = true in [claim]: the conclusion, a conjunction, is judged conjunct by conjunct,
  // one query per conjunct (as under a [symmetry], without the map).
  void check_split() const {
    if (!split_node_) return;
    const F::Node& c = model_->conclusion.tree;
    if (c.kind == F::Node::Kind::iff)
      bad(at(*split_node_), F::print(c), "split = true with an iff, which is judged in its two directions already",
          "a conclusion that is a conjunction");
    if (!is_conjunction(c))
      bad(at(*split_node_), F::print(c), "split judges the conclusion conjunct by conjunct, and this conclusion is no conjunction",
          "a conclusion all(..., k, lo, hi), or A and B and ... (a list of conclusions is one)");
  }

  // lemma = "..." in [claim]: two parts, the lemma and the conclusion from it. An iff, a
  // split or a symmetry makes parts of its own, and the two ways do not compose (yet).
  void check_lemma() const {
    if (!lemma_node_) return;
    const std::string expected = "a lemma without split, [symmetry] or an iff conclusion (split the claim into files instead)";
    if (model_->conclusion.tree.kind == F::Node::Kind::iff)
      bad(at(*lemma_node_), F::print(model_->conclusion.tree), "a lemma with an iff, which is judged in its two directions already", expected);
    if (split_node_) bad(at(*lemma_node_), model_->lemma->text, "a lemma with split = true", expected);
    if (symmetry_node_) bad(at(*lemma_node_), model_->lemma->text, "a lemma with a [symmetry]", expected);
  }

  // An integer parameter used where an integer is needed (an exponent, an index, a sum's
  // bounds, the indices of a parameter) is a degree: fixed per instance.
  void find_degrees() {
    std::vector<std::string> in_integer_context;
    auto collect = [&](const Text& t) { F::integer_context_names(t.tree, in_integer_context); };
    for (const auto* group : {&lets_, &polys_, &model_->hypotheses, &conclusions_})
      for (const auto& t : *group) collect(t);
    if (model_->lemma) collect(*model_->lemma);
    for (const auto& t : section_) collect(t);
    for (const auto& d : declared_)
      if (d.indexed)
        for (const Text* b : {&d.lo, &d.hi}) F::names_in(b->tree, in_integer_context);
    // A [let] used as an integer makes its own names integer too.
    for (std::size_t i = 0; i < in_integer_context.size(); ++i)
      for (std::size_t k = 0; k < let_names_.size(); ++k)
        if (let_names_[k] == in_integer_context[i]) {
          std::vector<std::string> used;
          F::names_in(lets_[k].tree, used);
          for (const auto& name : used)
            if (std::find(in_integer_context.begin(), in_integer_context.end(), name) == in_integer_context.end())
              in_integer_context.push_back(name);
        }
    for (const auto& d : declared_) {
      const bool family = d.parameter.integer && std::find(in_integer_context.begin(), in_integer_context.end(),
                                                           d.parameter.name) != in_integer_context.end();
      (family ? families_ : d.indexed ? indexed_ : scalars_).push_back(&d);
    }
    for (const Declared* d : families_) scope_.families.push_back(d->parameter.name);
    for (const Declared* d : scalars_) scope_.parameters.push_back(d->parameter.name);
    for (const Declared* d : indexed_) scope_.indexed.push_back({d->parameter.name, d->lo.tree, d->hi.tree});
  }

  void resolve_all() {
    resolve_indices();
    resolve_definitions();
    resolve_geometry();
    resolve_formulas();
  }

  void resolve_indices() {
    for (std::size_t k = 0; k < scope_.indexed.size(); ++k) {
      Text lo = indexed_[k]->lo, hi = indexed_[k]->hi;
      for (Text* b : {&lo, &hi}) {
        resolve_text(*b, scope_);
        if (b->tree.type != F::Type::integer)
          bad(inside(*b, 0), b->text, "an index bound that is not an integer expression",
              "integers, and integer parameters that are degrees (integer = true)");
      }
      scope_.indexed[k].lo = lo.tree, scope_.indexed[k].hi = hi.tree;
    }
  }

  // In file order across both tables: each definition sees the ones above it.
  void resolve_definitions() {
    for (std::size_t k = 0; k < lets_.size(); ++k) scope_.lets.push_back({let_names_[k], {}, F::Type::scalar});
    for (std::size_t k = 0; k < polys_.size(); ++k) scope_.polynomials.push_back({poly_names_[k], {}, F::Type::polynomial});
    auto before = [](const Text& x, const Text& y) {
      return std::make_pair(x.where.line, x.where.column) < std::make_pair(y.where.line, y.where.column);
    };
    for (std::size_t i = 0, j = 0; i < lets_.size() || j < polys_.size();) {
      scope_.visible_lets = i, scope_.visible_polynomials = j;
      if (j == polys_.size() || (i < lets_.size() && before(lets_[i], polys_[j]))) {
        resolve_text(lets_[i], scope_);
        scope_.lets[i].tree = lets_[i].tree, scope_.lets[i].type = lets_[i].tree.type;
        ++i;
        continue;
      }
      resolve_text(polys_[j], scope_);
      if (polys_[j].tree.type == F::Type::boolean)
        bad(inside(polys_[j], 0), polys_[j].text, "not a polynomial in s: a formula", "a polynomial in s, such as s^2 + a1*s + a0");
      scope_.polynomials[j].tree = polys_[j].tree;
      ++j;
    }
    scope_.visible_lets = lets_.size();
    scope_.visible_polynomials = polys_.size();
    const auto p_at = std::find(poly_names_.begin(), poly_names_.end(), "P");
    scope_.default_polynomial = p_at != poly_names_.end() ? p_at - poly_names_.begin() : poly_names_.size() == 1 ? 0 : -1;
    scope_.region_polynomial = plane_polynomial_.empty()
                                   ? scope_.default_polynomial
                                   : std::find(poly_names_.begin(), poly_names_.end(), plane_polynomial_) - poly_names_.begin();
  }

  void resolve_geometry() {
    scope_.has_section = has_section_;
    if (has_section_) {
      std::array<F::Node, 3> s;
      for (std::size_t k = 0; k < 3; ++k) {
        resolve_text(section_[k], scope_);
        if (section_[k].tree.type == F::Type::boolean)
          bad(inside(section_[k], 0), section_[k].text, "not a polynomial in s: a formula", "a polynomial in s");
        s[k] = section_[k].tree;
      }
      model_->plane.section = s;
    }
    model_->plane.axes = axes_;
  }

  void resolve_formulas() {
    const bool geometry = axes_.has_value() || has_section_;
    auto formula_of = [&](Text& t) {
      resolve_text(t, scope_);
      if (t.tree.type != F::Type::boolean)
        bad(inside(t, 0), t.text, "not a formula: " + std::string(F::to_string(t.tree.type)),
            "a comparison (a0 > 0, 0 < a0 < 2*a1), a predicate (stable(P)), or and/or/not/implies/iff of them");
      check_regions(t, t.tree, geometry);
      model_->needs_region = model_->needs_region || F::uses_region(t.tree, scope_);
    };
    for (auto& h : model_->hypotheses) formula_of(h);
    for (auto& c : conclusions_) formula_of(c);
    if (model_->lemma) formula_of(*model_->lemma);
    for (auto& t : lets_)
      if (t.tree.type == F::Type::boolean) check_regions(t, t.tree, geometry);
    if (model_->needs_region && !geometry)
      bad(at(*claim_node_), "", "region and curve predicates need a plane or a section", "a [plane] or [section] table");
    // A list of conclusions is their conjunction.
    model_->conclusion = conclusions_.front();
    if (conclusions_.size() > 1) {
      F::Node all;
      all.kind = F::Node::Kind::logic_and;
      all.type = F::Type::boolean;
      for (auto& c : conclusions_) all.args.push_back(c.tree);
      model_->conclusion.tree = std::move(all);
    }
    base_.formula = canonical(*model_);
    base_.reading = doc_.get("reading") ? string_at(*doc_.get("reading"), "a string") : "as stated in " + path_ + ": " + canonical(*model_);
  }

  // A key of [scaling] weights or a [symmetry] map: "x" for a scalar parameter, "a[k]" for an
  // indexed one (k its index variable, returned); `name` receives the parameter's name.
  std::string keyed_parameter(const std::string& k, const toml::node& value, std::string& name, const std::string& verb,
                              const std::string& example_indexed, const std::string& example_scalar) const {
    std::string index;
    if (const auto open = k.find('['); open != std::string::npos && k.back() == ']') {
      name = k.substr(0, open);
      index = k.substr(open + 1, k.size() - open - 2);
    } else {
      name = k;
    }
    const auto is = [&](const std::vector<const Declared*>& group) {
      return std::find_if(group.begin(), group.end(), [&](const Declared* d) { return d->parameter.name == name; }) != group.end();
    };
    const bool indexed = is(indexed_);
    if (!is(scalars_) && !indexed)
      bad(at(value), k, "not a real parameter of the file",
          "a scalar parameter, or \"a[k]\" for an indexed one (degrees do not " + verb + ")");
    if (indexed != !index.empty() || (indexed && (index.empty() || !std::isalpha(static_cast<unsigned char>(index[0])) ||
                                          index.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
                                              std::string::npos)))
      bad(at(value), k, indexed ? "an indexed parameter without its index variable" : "an index on a scalar parameter",
          indexed ? "\"" + name + "[k]\" = " + example_indexed : name + " = " + example_scalar);
    for (const Declared* d : scalars_)
      if (d->parameter.name == name && d->parameter.integer)
        bad(at(value), k, "an integer parameter cannot " + verb, "real parameters");
    return index;
  }

  // [symmetry] (proofs/symmetry.hpp): map = { "a[k]" = "coeff(P, n - k) / coeff(P, 0)" }. Each
  // image is a scalar expression (with the index named in the brackets); unlisted parameters
  // stay. The conclusion is then judged conjunct by conjunct.
  void read_symmetry() {
    const toml::node* n = doc_.get("symmetry");
    if (!n) return;
    symmetry_node_ = n;
    const toml::table* t = n->as_table();
    const char* kShape = "[symmetry] with map = { name = \"image\", \"a[k]\" = \"coeff(P, n - k) / coeff(P, 0)\" }";
    if (!t) bad(at(*n), text_of(*n), "wrong type: not a table", kShape);
    only_keys(*t, path_, {"map"}, "map");
    const toml::node& m = need(*t, "map", *n, "map = { name = \"image\", ... }");
    const toml::table* mt = m.as_table();
    if (!mt || mt->empty()) bad(at(m), text_of(m), "not a table of images", kShape);
    for (const auto& [key, value] : *mt) {
      Weight entry;
      entry.index = keyed_parameter(std::string(key.str()), value, entry.name, "move", "\"coeff(P, n - k)\"", "\"y\"");
      entry.text = parse_text(string_at(value, "the parameter's image, a scalar expression"), at(value));
      F::Scope in_scope = scope_;
      if (!entry.index.empty()) in_scope.bound.push_back(entry.index);
      resolve_text(entry.text, in_scope);
      if (entry.text.tree.type != F::Type::scalar && entry.text.tree.type != F::Type::integer)
        bad(inside(entry.text, 0), entry.text.text, "an image that is not a scalar expression",
            "an expression in the parameters, such as \"coeff(P, n - k) / coeff(P, 0)\"");
      if (F::uses_region(entry.text.tree, scope_))
        bad(inside(entry.text, 0), entry.text.text, "an image that uses a region predicate", "an expression in the parameters");
      symmetry_declared_ += (symmetry_declared_.empty() ? "" : ", ") +
                            (entry.index.empty() ? entry.name : entry.name + "[" + entry.index + "]") + " -> " +
                            F::print(entry.text.tree);
      images_.push_back(std::move(entry));
    }
    const F::Node& c = model_->conclusion.tree;
    if (!is_conjunction(c))
      bad(at(*n), F::print(c), "a symmetry permutes the conjuncts of the conclusion, and this conclusion is none",
          "a conclusion all(..., k, lo, hi), or A and B and ...");
    if (model_->needs_region)
      bad(at(*n), "", "a claim with region or curve predicates cannot declare a symmetry (they are not checked)",
          "a claim over comparisons and stable(...)");
  }

  // [scaling] (proofs/scaling.hpp): weights = { name = W, "a[k]" = "n - k" }, fix = "a[n - 1]".
  // Each weight is an integer expression in the degrees (and, for an indexed parameter, the
  // index named in the brackets); unlisted parameters have weight 0.
  void read_scaling() {
    const toml::node* n = doc_.get("scaling");
    if (!n) return;
    scaling_node_ = n;
    const toml::table* t = n->as_table();
    const char* kShape = "[scaling] with weights = { name = W, \"a[k]\" = \"n - k\" } and fix = \"name\"";
    if (!t) bad(at(*n), text_of(*n), "wrong type: not a table", kShape);
    only_keys(*t, path_, {"weights", "fix"}, "weights, fix");
    const toml::node& w = need(*t, "weights", *n, "weights = { name = W, ... }");
    const toml::table* wt = w.as_table();
    if (!wt || wt->empty()) bad(at(w), text_of(w), "not a table of weights", kShape);
    for (const auto& [key, value] : *wt) {
      Weight entry;
      const std::string index = keyed_parameter(std::string(key.str()), value, entry.name, "scale", "\"n - k\"", "W");
      entry.index = index;
      entry.text = parse_text(value.is_integer() ? text_of(value) : string_at(value, "an integer or an integer expression"), at(value));
      F::Scope in_scope = scope_;
      if (!index.empty()) in_scope.bound.push_back(index);
      resolve_text(entry.text, in_scope);
      if (entry.text.tree.type != F::Type::integer)
        bad(inside(entry.text, 0), entry.text.text, "a weight that is not an integer expression",
            "an integer, or an expression in the degrees and the index, such as \"n - k\"");
      weights_.push_back(std::move(entry));
    }
    fix_ = parse_text(string_at(need(*t, "fix", *n, "fix = \"a[n - 1]\""), "the parameter set to 1"), at(*t->get("fix")));
    resolve_text(fix_, scope_);
    const F::Node& f = fix_.tree;
    const bool named = (f.kind == F::Node::Kind::name && f.ref == F::Ref::parameter) || f.kind == F::Node::Kind::index;
    if (!named) bad(inside(fix_, 0), fix_.text, "not a parameter", "a real parameter of positive range, such as \"a[n - 1]\"");
  }

  // The instance's scaling: every parameter's weight, the one fixed to 1, and the exact check
  // that every atom is invariant. Errors name the [scaling] table and the instance.
  std::shared_ptr<const Scaling> scaling_at(const F::Instance& fi, const Claim& c, const Goal& g) const {
    if (!scaling_node_) return nullptr;
    auto s = std::make_shared<Scaling>();
    s->weights.assign(c.parameters.size(), Q(0));
    const std::string where = fi.label.empty() ? "" : " (at " + fi.label + ")";
    const std::vector<Q> none;
    for (const Weight& w : weights_) {
      auto value = [&](long index) {
        // The weight's index variable, where it has one, is its only bound name (slot 0).
        const std::optional<Q> v =
            fixed_value(scope_, fi, w.text.tree, w.index.empty() ? std::vector<long>{} : std::vector<long>{index});
        if (!v || v->get_den() != 1)  // a weight such as "k/2": not an integer at this index
          bad(inside(w.text, 0), w.text.text, "a weight that is no integer" + where + (w.index.empty() ? "" : " and " + w.index + " = " + std::to_string(index)),
              "an integer weight at every instance and index");
        return *v;
      };
      for (std::size_t k = 0; k < scalars_.size(); ++k)
        if (scalars_[k]->parameter.name == w.name) s->weights[fi.scalars[k]] = value(0);
      for (std::size_t k = 0; k < indexed_.size(); ++k)
        if (indexed_[k]->parameter.name == w.name)
          for (long i = fi.indexed[k].lo; i <= fi.indexed[k].hi; ++i)
            s->weights[fi.indexed[k].first + static_cast<std::size_t>(i - fi.indexed[k].lo)] = value(i);
    }
    // The parameter fixed to 1.
    const F::Node& f = fix_.tree;
    if (f.kind == F::Node::Kind::index) {
      F::Exact ex(scope_, model_->plane, fi, none);
      long i = 0;
      try {
        i = ex.integer_value(f.args[0]);
      } catch (const Error&) {
        bad(inside(fix_, 0), fix_.text, "an index that is no integer" + where, "an integer index at every instance");
      }
      const F::Instance::Span& span = fi.indexed[f.slot];
      const std::optional<std::size_t> at = span.at(i);
      if (!at)
        bad(inside(fix_, 0), fix_.text, "an index outside the parameter's indices" + where,
            std::to_string(span.lo) + " ... " + std::to_string(span.hi));
      s->fixed = *at;
    } else {
      s->fixed = fi.scalars[f.slot];
    }
    const Parameter& fixed = c.parameters[s->fixed];
    if (s->weights[s->fixed] == 0)
      bad(inside(fix_, 0), fixed.name, "a parameter of weight 0" + where + ": no scale takes it to 1", "a parameter of nonzero weight");
    if (fixed.lo <= 0)
      bad(inside(fix_, 0), fixed.name, "a range that is not positive" + where + ": the scale that takes a point's value to 1 needs it > 0",
          "a parameter whose range has lo > 0");
    try {
      check_invariance(model_->scope, fi, g.hypotheses, *g.conclusion, s->weights);
    } catch (const NotInvariant& e) {
      bad(at(*scaling_node_), e.term, "the claim is not invariant under the declared scaling" + where + ": " + e.reason,
          "weights under which every hypothesis and the conclusion keep their truth (docs/claim-language.md, [scaling])");
    }
    std::string declared;
    for (const Weight& w : weights_) {
      // Printed from the trees (canonical, one line): the text goes into solver files' comments.
      const std::string p = w.index.empty() ? w.name : w.name + "[" + w.index + "]";
      const bool atom = w.text.tree.kind == F::Node::Kind::number || w.text.tree.kind == F::Node::Kind::name;
      const std::string e = F::print(w.text.tree);
      declared += (declared.empty() ? "" : ", ") + p + " -> lambda^" + (atom ? e : "(" + e + ")") + " " + p;
    }
    s->declared = "s -> lambda s: " + declared + "; " + F::print(fix_.tree) + " = 1";
    return s;
  }

  // Every combination of the degrees' values, at most 64.
  std::vector<std::vector<long>> degree_combinations() const {
    std::vector<std::vector<long>> combos = {{}};
    for (const Declared* d : families_) {
      std::vector<std::vector<long>> next;
      for (const auto& c : combos)
        for (Q v = d->parameter.lo; v <= d->parameter.hi; v += 1) {
          if (next.size() >= kMaxInstances)
            bad(at(*doc_.get("parameters")), d->parameter.name, "more than 64 instances of the degree family",
                "smaller ranges of the integer parameters that are degrees");
          auto e = c;
          e.push_back(v.get_num().get_si());
          next.push_back(e);
        }
      combos = std::move(next);
    }
    return combos;
  }

  void build_instances() {
    for (const auto& values : degree_combinations()) fc_.instances.push_back(instance(values));
  }

  // One instance: its parameters (the degrees fixed, the indexed ones spelled out), the whole
  // claim, and its parts.
  FileClaim::Instance instance(const std::vector<long>& values) {
    FileClaim::Instance inst;
    auto shared = std::make_shared<F::Instance>();
    F::Instance& fi = *shared;
    fi.families = values;
    Claim c = base_;
    for (std::size_t k = 0; k < families_.size(); ++k) {
      Parameter p = families_[k]->parameter;
      p.lo = p.hi = Q(values[k]);
      c.parameters.push_back(p);
      inst.families.emplace_back(p.name, values[k]);
      inst.label += (inst.label.empty() ? "" : ", ") + p.name + " = " + std::to_string(values[k]);
    }
    fi.label = inst.label;
    for (const Declared* d : scalars_) {
      fi.scalars.push_back(c.parameters.size());
      c.parameters.push_back(d->parameter);
    }
    for (std::size_t k = 0; k < indexed_.size(); ++k) {
      const std::vector<Q> none;
      F::Exact bounds(scope_, model_->plane, fi, none);
      F::Instance::Span span;
      span.first = c.parameters.size();
      span.lo = bounds.integer_value(scope_.indexed[k].lo);
      span.hi = bounds.integer_value(scope_.indexed[k].hi);
      fi.indexed.push_back(span);
      for (long i = span.lo; i <= span.hi; ++i) {
        if (c.parameters.size() >= kMaxInstanceParameters)
          bad(at(*doc_.get("parameters")), indexed_[k]->parameter.name, "more than 64 parameters in one instance",
              "fewer indices (at " + inst.label + ")");
        Parameter p = indexed_[k]->parameter;
        p.name += "[" + std::to_string(i) + "]";
        c.parameters.push_back(p);
      }
    }
    probe_indices(*model_, polys_, fi, c, at(doc_.get("parameters") ? *doc_.get("parameters") : static_cast<const toml::node&>(doc_)));
    inst.whole = c;
    const bool iff = model_->conclusion.tree.kind == F::Node::Kind::iff && model_->conclusion.tree.args.size() == 2;
    if (symmetry_node_ || split_node_) {  // read_symmetry and check_split refused an iff
      conjunct_parts(inst, c, shared);
    } else if (model_->lemma) {  // check_lemma refused an iff, a split and a symmetry
      inst.parts.push_back(part(inst, c, shared, "", &model_->lemma->tree, "lemma"));
      inst.parts.back().lemma = true;
      inst.parts.push_back(part(inst, c, shared, "", nullptr, "from the lemma", nullptr, &model_->lemma->tree));
    } else {
      for (const std::string& direction : iff ? std::vector<std::string>{"=>", "<="} : std::vector<std::string>{""})
        inst.parts.push_back(part(inst, c, shared, direction));
    }
    if (iff || symmetry_node_ || split_node_ || model_->lemma) {
      const Goal g = goal_of(*model_, "");
      inst.whole.evaluate = [model = model_, shared, g](const Point& p) { return evaluate(*model, *shared, g, p); };
    } else {
      inst.whole = inst.parts.front().claim;
    }
    return inst;
  }

  // Under a [symmetry] or split = true: one part per conjunct of the conclusion (an all(body,
  // k, lo, hi) gives all(body, k, j, j) for each j, an and its operands), and under a symmetry
  // the symmetry checked at the instance, which each part's statement carries.
  void conjunct_parts(FileClaim::Instance& inst, const Claim& c, const std::shared_ptr<F::Instance>& shared) {
    auto nodes = std::make_shared<std::deque<F::Node>>();
    std::vector<std::string> labels;
    std::vector<Conjunct> conjuncts;
    const F::Node& conclusion = model_->conclusion.tree;
    const std::string where = inst.label.empty() ? "" : " (at " + inst.label + ")";
    if (conclusion.kind == F::Node::Kind::call) {  // all(body, k, lo, hi)
      const std::optional<Q> lo = fixed_value(scope_, *shared, conclusion.args[2], {});
      const std::optional<Q> hi = fixed_value(scope_, *shared, conclusion.args[3], {});
      if (!lo || !hi || lo->get_den() != 1 || hi->get_den() != 1 || *hi - *lo > 64 || *hi < *lo)
        bad(at(*(symmetry_node_ ? symmetry_node_ : split_node_)), F::print(conclusion), "the conclusion's conjuncts are not 1 to 65 integers" + where,
            "an all(...) whose bounds are integers, lo <= hi <= lo + 64");
      for (long j = lo->get_num().get_si(); j <= hi->get_num().get_si(); ++j) {
        F::Node one = conclusion;
        for (std::size_t b : {std::size_t{2}, std::size_t{3}}) {
          F::Node v;
          v.kind = F::Node::Kind::number, v.value = Q(j), v.type = F::Type::integer, v.pos = conclusion.args[b].pos;
          one.args[b] = v;
        }
        nodes->push_back(std::move(one));
        labels.push_back(conclusion.args[1].name + " = " + std::to_string(j));
        conjuncts.push_back({&conclusion.args[0], {j}});
      }
    } else {  // A and B and ...
      std::vector<const F::Node*> stack{&conclusion}, flat;
      while (!stack.empty()) {
        const F::Node* x = stack.back();
        stack.pop_back();
        if (x->kind == F::Node::Kind::logic_and)
          for (auto it = x->args.rbegin(); it != x->args.rend(); ++it) stack.push_back(&*it);
        else
          flat.push_back(x);
      }
      for (std::size_t j = 0; j < flat.size(); ++j) {
        nodes->push_back(*flat[j]);
        labels.push_back("conjunct " + std::to_string(j + 1));
        conjuncts.push_back({flat[j], {}});
      }
    }
    // The images, per parameter of the instance.
    std::vector<Image> images(c.parameters.size());
    for (const Weight& w : images_) {
      for (std::size_t k = 0; k < scalars_.size(); ++k)
        if (scalars_[k]->parameter.name == w.name) images[shared->scalars[k]] = {&w.text.tree, 0};
      for (std::size_t k = 0; k < indexed_.size(); ++k)
        if (indexed_[k]->parameter.name == w.name)
          for (long i = shared->indexed[k].lo; i <= shared->indexed[k].hi; ++i)
            images[shared->indexed[k].first + static_cast<std::size_t>(i - shared->indexed[k].lo)] = {&w.text.tree, i};
    }
    // The parts first: each checks the scaling's invariance on its own conjunct, and the
    // weights, the same for every conjunct, are what the symmetry check needs of it.
    std::vector<FileClaim::Part> parts;
    for (std::size_t j = 0; j < nodes->size(); ++j) parts.push_back(part(inst, c, shared, "", &(*nodes)[j], labels[j], nodes));
    if (!symmetry_node_) {
      for (auto& p : parts) inst.parts.push_back(std::move(p));
      return;
    }
    auto symmetry = std::make_shared<Symmetry>();
    try {
      *symmetry = check_symmetry(scope_, *shared, c.parameters, parts.front().statement.scaling.get(), images,
                                 goal_of(*model_, "").hypotheses, conjuncts);
    } catch (const NotSymmetric& e) {
      bad(at(*symmetry_node_), e.term, "the claim is not symmetric under the declared map" + where + ": " + e.reason,
          "a map under which the hypotheses keep their truth and the conjuncts are permuted (docs/claim-language.md, [symmetry])");
    }
    symmetry->declared = symmetry_declared_;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      parts[j].statement.symmetry = symmetry;
      parts[j].statement.conjunct = j;
      inst.parts.push_back(std::move(parts[j]));
    }
  }

  // One part: the instance's claim with the direction's goal (or one conjunct as its
  // conclusion, labelled `suffix`, its node kept by `keep`; `assumed`, a lemma, added to its
  // hypotheses), and its statement for the provers.
  FileClaim::Part part(const FileClaim::Instance& inst, const Claim& c, const std::shared_ptr<F::Instance>& shared,
                       const std::string& direction, const F::Node* conjunct = nullptr, const std::string& suffix = "",
                       std::shared_ptr<const void> keep = nullptr, const F::Node* assumed = nullptr) {
    Claim part = c;
    Goal g = goal_of(*model_, direction);
    if (conjunct) g.conclusion = conjunct;
    if (assumed) g.hypotheses.push_back(assumed);
    const std::shared_ptr<Model> model = model_;
    part.evaluate = [model, shared, g, keep](const Point& p) { return evaluate(*model, *shared, g, p); };
    if (!model->needs_region)  // every term has a floating view
      part.margin = [model, shared, g, keep](const std::vector<double>& v) { return margin(*model, *shared, g, v); };
    // Where the hypotheses' stability holds, and where the atoms change truth (samplers.hpp).
    F::SamplingGoal sg{&model->scope, &model->plane, shared.get(), g.hypotheses, g.conclusion, part.parameters,
                       std::make_shared<std::tuple<std::shared_ptr<Model>, std::shared_ptr<F::Instance>, std::shared_ptr<const void>>>(
                           model, shared, keep)};
    part.samplers = F::hypothesis_samplers(sg);
    part.boundaries = F::atom_boundaries(sg);
    std::string label = inst.label;
    if (!direction.empty()) label += (label.empty() ? "" : ", ") + direction;
    if (!suffix.empty()) label += (label.empty() ? "" : ", ") + suffix;
    Statement st;
    st.scope = &model->scope;
    st.instance = shared.get();
    st.hypotheses = g.hypotheses;
    st.conclusion = g.conclusion;
    st.plane = &model->plane;
    st.scaling = scaling_at(*shared, c, g);
    st.keep = std::make_shared<std::tuple<std::shared_ptr<Model>, std::shared_ptr<F::Instance>, std::shared_ptr<const void>>>(
        model, shared, keep);
    return {label, direction, std::move(part), std::move(st)};
  }

  const std::string& text_;
  const std::string& path_;
  const bool builtin_;
  toml::table doc_;
  std::shared_ptr<Model> model_;
  F::Scope& scope_;
  FileClaim fc_;
  Claim base_;
  std::vector<Declared> declared_;
  std::set<std::string> names_;
  std::vector<Text> lets_, polys_;
  std::vector<std::string> let_names_, poly_names_;
  const toml::node* plane_node_ = nullptr;
  std::optional<std::pair<int, int>> axes_;
  std::string plane_polynomial_;
  std::array<Text, 3> section_;
  bool has_section_ = false;
  const toml::node* claim_node_ = nullptr;
  std::vector<Text> conclusions_;
  std::vector<const Declared*> families_, scalars_, indexed_;
  // [scaling]: each weight as declared (name, index variable, expression), and `fix`.
  struct Weight {
    std::string name, index;
    Text text;
  };
  const toml::node* scaling_node_ = nullptr;
  std::vector<Weight> weights_;
  Text fix_;
  // [symmetry]: each image as declared (name, index variable, expression), and the map as
  // verdicts print it ("a[k] -> coeff(P, n - k)/coeff(P, 0)").
  const toml::node* symmetry_node_ = nullptr;
  const toml::node* split_node_ = nullptr;  // split = true in [claim]
  const toml::node* lemma_node_ = nullptr;  // lemma = "..." in [claim]
  std::vector<Weight> images_;
  std::string symmetry_declared_;
};

}  // namespace

std::string normalised_form(const FileClaim::Part& part) {
  const Scaling* s = part.statement.scaling.get();
  return s ? s->declared + "; " + normalised_domain(*s, part.claim.parameters) : "";
}

std::string negation_proved(const FileClaim::Part& part) {
  const Scaling* s = part.statement.scaling.get();
  if (!s) return "the negation (some point of the box satisfies the hypotheses and violates the conclusion) is unsatisfiable";
  return "no point of the scale-normalised form (" + s->declared + ", its invariance checked exactly when loaded), " +
         normalised_domain(*s, part.claim.parameters) +
         ", satisfies the hypotheses and violates the conclusion, so none on those points' orbits does (the box among them): "
         "the negation is unsatisfiable";
}

FileClaim load_claim_text(const std::string& text, const std::string& path, bool builtin) {
  return ClaimFileReader(text, path, builtin).read();
}

std::vector<FileClaim> load_claim_files(const std::vector<std::string>& paths) {
  std::vector<FileClaim> out;
  for (const auto& path : paths) {
    // The path goes into every printed command (quoted) and page: no control character,
    // which no quoting keeps from the terminal.
    for (const char c : path)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        fail("bad-claim-file", "claim file", "", "its path holds a control character, which no printed command could carry",
             "a path of printable characters");
    out.push_back(load_claim_text(read_claim_file(path), path));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].claim.id == out.back().claim.id)
        fail("bad-claim-file", path, out.back().claim.id, "the same id as a claim of " + out[i].path, "distinct ids");
  }
  return out;
}

}  // namespace stabgeom::proofs
