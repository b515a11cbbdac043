// The claim language's parser, resolver and canonical printer (formula.hpp).
#include "proofs/formula.hpp"

#include "geom/error.hpp"
#include "geom/gamma.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <map>

namespace stabgeom::proofs::formula {
namespace {

constexpr std::size_t kMaxText = 2000, kMaxDepth = 64, kMaxDigits = 300;
constexpr long kMaxExponent = 300;

[[noreturn]] void problem(std::size_t pos, std::string reason, std::string expected = "") {
  throw Problem{pos, std::move(reason), std::move(expected)};
}

// ---- Tokens ----

enum class Tok { end, number, name, op, open, close, lbracket, rbracket, comma };

struct Token {
  Tok kind = Tok::end;
  std::size_t pos = 0;
  std::string text;
  Q value;
};

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// An exact decimal: digits, an optional fraction, an optional exponent (bounded).
Q decimal(const std::string& t, std::size_t pos) {
  const auto e = t.find_first_of("eE");
  const std::string mantissa = t.substr(0, e);
  const auto dot = mantissa.find('.');
  const std::string digits = dot == std::string::npos ? mantissa : mantissa.substr(0, dot) + mantissa.substr(dot + 1);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
      (dot != std::string::npos && mantissa.find('.', dot + 1) != std::string::npos))
    problem(pos, "a malformed number \"" + t + "\"", "an integer, a decimal such as 0.25, or 1e-3");
  if (digits.size() > kMaxDigits) problem(pos, "a number with more than 300 digits", "a shorter number");
  long exponent = 0;
  if (e != std::string::npos) {
    std::string x = t.substr(e + 1);
    const bool negative = !x.empty() && x[0] == '-';
    if (!x.empty() && (x[0] == '-' || x[0] == '+')) x = x.substr(1);
    if (x.empty() || x.size() > 3 || x.find_first_not_of("0123456789") != std::string::npos)
      problem(pos, "a malformed exponent in \"" + t + "\"", "e followed by at most three digits, such as 1e-3");
    exponent = std::stol(x) * (negative ? -1 : 1);
    if (std::labs(exponent) > kMaxExponent) problem(pos, "a decimal exponent beyond 300", "|exponent| <= 300");
  }
  if (dot != std::string::npos) exponent -= static_cast<long>(mantissa.size() - dot - 1);
  Q v(mpz_class(digits, 10));
  mpz_class ten;
  mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  if (exponent >= 0) v *= ten;
  else v /= ten;
  v.canonicalize();
  return v;
}

std::vector<Token> lex(const std::string& s) {
  if (s.size() > kMaxText) problem(0, "longer than 2000 characters", "a shorter expression (use [let] names)");
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    Token t;
    t.pos = i;
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                              ((s[j] == '-' || s[j] == '+') && (s[j - 1] == 'e' || s[j - 1] == 'E') &&
                               std::isdigit(static_cast<unsigned char>(s[i])))))
        ++j;
      t.kind = Tok::number;
      t.text = s.substr(i, j - i);
      t.value = decimal(t.text, i);
      out.push_back(t);
      i = j;
      continue;
    }
    if (name_start(c)) {
      std::size_t j = i;
      while (j < s.size() && name_char(s[j])) ++j;
      t.kind = Tok::name;
      t.text = s.substr(i, j - i);
      out.push_back(t);
      i = j;
      continue;
    }
    static const char* two[] = {"<=", ">=", "==", "!=", "**"};
    bool matched = false;
    for (const char* op : two)
      if (s.compare(i, 2, op) == 0) {
        if (std::string(op) == "**") problem(i, "\"**\" is not a power sign here", "^ for powers, such as s^3");
        t.kind = Tok::op, t.text = op, i += 2, matched = true;
        break;
      }
    if (matched) {
      out.push_back(t);
      continue;
    }
    switch (c) {
      case '+': case '-': case '*': case '/': case '^': case '<': case '>':
        t.kind = Tok::op, t.text = std::string(1, c); break;
      case '(': t.kind = Tok::open; break;
      case ')': t.kind = Tok::close; break;
      case '[': t.kind = Tok::lbracket; break;
      case ']': t.kind = Tok::rbracket; break;
      case ',': t.kind = Tok::comma; break;
      case '=': problem(i, "a lone '='", "== for equality, or <= >=");
      default: {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u >= 0x80) {
          // Name the character, not its first byte: U+2212 is the usual culprit.
          std::size_t len = u >= 0xF0 ? 4 : u >= 0xE0 ? 3 : u >= 0xC0 ? 2 : 1;
          const std::string ch = s.substr(i, len);
          problem(i, ch == "\xE2\x88\x92" ? "a Unicode minus sign \"\xE2\x88\x92\" (U+2212)"
                                          : "a character that is not ASCII: \"" + ch + "\"",
                  "ASCII operators: + - * / ^ < <= > >= == !=");
        }
        problem(i, std::string("an unexpected character '") + c + "'",
                "names, numbers, + - * / ^, comparisons, parentheses, brackets and commas");
      }
    }
    out.push_back(t);
    ++i;
  }
  Token end;
  end.pos = s.size();
  out.push_back(end);
  return out;
}

// ---- Parser ----

class Parser {
 public:
  explicit Parser(const std::string& text) : tokens_(lex(text)) {}

  Node formula() {
    Node n = top();
    if (peek().kind != Tok::end) problem(peek().pos, "unexpected " + describe(peek()), "an operator or the end");
    return n;
  }

 private:
  std::vector<Token> tokens_;
  std::size_t at_ = 0, depth_ = 0;

  const Token& peek() const { return tokens_[at_]; }
  Token take() { return tokens_[at_++]; }
  bool is_word(const char* w) const { return peek().kind == Tok::name && peek().text == w; }
  bool is_op(const char* o) const { return peek().kind == Tok::op && peek().text == o; }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Tok::end: return "end of text";
      case Tok::number: case Tok::name: case Tok::op: return "\"" + t.text + "\"";
      case Tok::open: return "\"(\"";
      case Tok::close: return "\")\"";
      case Tok::lbracket: return "\"[\"";
      case Tok::rbracket: return "\"]\"";
      case Tok::comma: return "\",\"";
    }
    return "?";
  }
  void expect(Tok k, const char* what) {
    if (peek().kind != k) problem(peek().pos, "expected " + std::string(what) + ", found " + describe(peek()), what);
    take();
  }
  struct Depth {
    Parser& p;
    explicit Depth(Parser& parser, std::size_t pos) : p(parser) {
      if (++p.depth_ > kMaxDepth) problem(pos, "nested more than 64 deep", "a flatter expression (use [let] names)");
    }
    ~Depth() { --p.depth_; }
  };

  static Node make(Node::Kind k, std::size_t pos, std::vector<Node> args) {
    Node n;
    n.kind = k;
    n.pos = pos;
    n.args = std::move(args);
    return n;
  }

  Node top() {
    Depth d(*this, peek().pos);
    Node n = implication();
    while (is_word("iff")) {
      take();
      const std::size_t pos = n.pos;
      std::vector<Node> a;
      a.push_back(std::move(n));
      a.push_back(implication());
      n = make(Node::Kind::iff, pos, std::move(a));
    }
    return n;
  }
  Node implication() {
    Node n = disjunction();
    if (!is_word("implies")) return n;
    take();
    Depth d(*this, peek().pos);
    const std::size_t pos = n.pos;
    std::vector<Node> a;
    a.push_back(std::move(n));
    a.push_back(implication());
    return make(Node::Kind::implies, pos, std::move(a));
  }
  Node joined(const char* word, Node::Kind kind, Node (Parser::*next)()) {
    Node n = (this->*next)();
    if (!is_word(word)) return n;
    std::vector<Node> a;
    const std::size_t pos = n.pos;
    a.push_back(std::move(n));
    while (is_word(word)) take(), a.push_back((this->*next)());
    return make(kind, pos, std::move(a));
  }
  Node disjunction() { return joined("or", Node::Kind::logic_or, &Parser::conjunction); }
  Node conjunction() { return joined("and", Node::Kind::logic_and, &Parser::negation); }
  Node negation() {
    if (!is_word("not")) return chain();
    const std::size_t pos = take().pos;
    Depth d(*this, pos);
    std::vector<Node> a;
    a.push_back(negation());
    return make(Node::Kind::logic_not, pos, std::move(a));
  }
  std::optional<Rel> relation() const {
    if (peek().kind != Tok::op) return std::nullopt;
    static const std::map<std::string, Rel> rels = {{"<", Rel::lt}, {"<=", Rel::le}, {">", Rel::gt},
                                                    {">=", Rel::ge}, {"==", Rel::eq}, {"!=", Rel::ne}};
    const auto it = rels.find(peek().text);
    if (it == rels.end()) return std::nullopt;
    return it->second;
  }
  Node chain() {
    Node first = sum();
    if (!relation()) return first;
    Node n = make(Node::Kind::chain, first.pos, {});
    n.args.push_back(std::move(first));
    while (const auto r = relation()) {
      take();
      n.rels.push_back(*r);
      n.args.push_back(sum());
    }
    return n;
  }
  Node sum() {
    Node n = product();
    while (is_op("+") || is_op("-")) {
      const bool plus = take().text == "+";
      const std::size_t pos = n.pos;
      std::vector<Node> a;
      a.push_back(std::move(n));
      a.push_back(product());
      n = make(plus ? Node::Kind::add : Node::Kind::sub, pos, std::move(a));
    }
    return n;
  }
  Node product() {
    Node n = unary();
    while (is_op("*") || is_op("/")) {
      const bool times = take().text == "*";
      const std::size_t pos = n.pos;
      std::vector<Node> a;
      a.push_back(std::move(n));
      a.push_back(unary());
      n = make(times ? Node::Kind::mul : Node::Kind::div, pos, std::move(a));
    }
    return n;
  }
  Node unary() {
    if (!is_op("-")) return power();
    const std::size_t pos = take().pos;
    Depth d(*this, pos);
    std::vector<Node> a;
    a.push_back(unary());
    return make(Node::Kind::neg, pos, std::move(a));
  }
  Node power() {
    Node base = postfix();
    if (!is_op("^")) return base;
    take();
    Depth d(*this, peek().pos);
    const std::size_t pos = base.pos;
    std::vector<Node> a;
    a.push_back(std::move(base));
    a.push_back(unary());
    return make(Node::Kind::pow, pos, std::move(a));
  }
  Node postfix() {
    Node n = primary();
    while (peek().kind == Tok::open || peek().kind == Tok::lbracket) {
      if (n.kind != Node::Kind::name) problem(peek().pos, "only a name can be called or indexed", "a name before ( or [");
      if (take().kind == Tok::lbracket) {
        Node ix = make(Node::Kind::index, n.pos, {});
        ix.name = n.name;
        ix.args.push_back(sum());
        expect(Tok::rbracket, "\"]\"");
        n = std::move(ix);
        continue;
      }
      Node call = make(Node::Kind::call, n.pos, {});
      call.name = n.name;
      if (peek().kind != Tok::close) {
        call.args.push_back(top());
        while (peek().kind == Tok::comma) take(), call.args.push_back(top());
      }
      expect(Tok::close, "\")\" or \",\"");
      n = std::move(call);
    }
    return n;
  }
  Node primary() {
    const Token t = peek();
    switch (t.kind) {
      case Tok::number: {
        take();
        Node n = make(Node::Kind::number, t.pos, {});
        n.value = t.value;
        return n;
      }
      case Tok::name: {
        static const char* reserved[] = {"and", "or", "not", "implies", "iff"};
        for (const char* w : reserved)
          if (t.text == w) problem(t.pos, "\"" + t.text + "\" where an operand belongs", "an expression or a predicate");
        take();
        if (t.text == "true" || t.text == "false") {
          Node n = make(Node::Kind::boolean, t.pos, {});
          n.truth = t.text == "true";
          return n;
        }
        Node n = make(Node::Kind::name, t.pos, {});
        n.name = t.text;
        return n;
      }
      case Tok::open: {
        take();
        Node n = top();
        expect(Tok::close, "\")\"");
        return n;
      }
      default:
        problem(t.pos, t.kind == Tok::end ? "the text ends where an operand belongs" : "unexpected " + describe(t),
                "a number, a name, or a parenthesised expression");
    }
  }
};

// ---- Built-in functions ----

using B = BuiltinId;
using T = Type;

}  // namespace

const std::vector<Builtin>& builtins() {
  // id, name, arguments, result, region (needs a plane or section; no margin), z3.
  static const std::vector<Builtin> b = {
      {B::stable, "stable", {T::polynomial}, T::boolean, false, true},
      {B::schur_stable, "schur_stable", {T::polynomial}, T::boolean, false, true},
      {B::sector_stable, "sector_stable", {T::polynomial, T::scalar}, T::boolean, false, true},
      {B::shifted_stable, "shifted_stable", {T::polynomial, T::scalar}, T::boolean, false, true},
      {B::real_simple_roots, "real_simple_roots", {T::polynomial}, T::boolean, false, true},
      {B::interlaced, "interlaced", {T::polynomial, T::polynomial}, T::boolean, false, true},
      {B::rhp_roots, "rhp_roots", {T::polynomial}, T::scalar, false, false},
      {B::axis_roots, "axis_roots", {T::polynomial}, T::scalar, false, false},
      {B::lhp_roots, "lhp_roots", {T::polynomial}, T::scalar, false, false},
      {B::degree, "degree", {T::polynomial}, T::scalar, false, true},
      {B::diff, "diff", {T::polynomial}, T::polynomial, false, true},
      {B::coeff, "coeff", {T::polynomial, T::integer}, T::scalar, false, true},
      {B::floor, "floor", {T::integer}, T::integer, false, true},
      {B::sum, "sum", {}, T::scalar, false, true},
      {B::prod, "prod", {}, T::scalar, false, true},
      {B::all, "all", {}, T::boolean, false, true},
      {B::any, "any", {}, T::boolean, false, true},
      {B::region_empty, "region_empty", {T::polynomial}, T::boolean, true, true},
      {B::region_convex, "region_convex", {T::polynomial}, T::boolean, true, false},
      {B::region_bounded, "region_bounded", {T::polynomial}, T::boolean, true, false},
      {B::region_components, "region_components", {T::polynomial}, T::scalar, true, false},
      {B::curve_self_intersections, "curve_self_intersections", {T::polynomial}, T::scalar, true, false},
      {B::curve_cusps, "curve_cusps", {T::polynomial}, T::scalar, true, false},
      {B::sup_k1, "sup_k1", {T::polynomial}, T::scalar, true, false},
      {B::inf_k1, "inf_k1", {T::polynomial}, T::scalar, true, false},
      {B::sup_k2, "sup_k2", {T::polynomial}, T::scalar, true, false},
      {B::inf_k2, "inf_k2", {T::polynomial}, T::scalar, true, false},
  };
  return b;
}

const Builtin& builtin_of(BuiltinId id) {
  for (const auto& b : builtins())
    if (b.id == id) return b;
  throw InternalError("no built-in with this id");
}

const Builtin* builtin_named(std::string_view name) {
  for (const auto& b : builtins())
    if (name == b.name) return &b;
  return nullptr;
}

namespace {

const Builtin* builtin(const std::string& name) { return builtin_named(name); }

std::string signature(const Builtin& b) {
  if (b.id == B::sum || b.id == B::prod) return std::string(b.name) + "(expression, k, lo, hi)";
  if (b.id == B::all || b.id == B::any) return std::string(b.name) + "(formula, k, lo, hi)";
  std::string s = std::string(b.name) + "(";
  for (std::size_t i = 0; i < b.args.size(); ++i)
    s += (i ? ", " : "") + std::string(b.args[i] == Type::polynomial ? "P" : b.args[i] == Type::integer ? "k" : "x");
  return s + ")";
}

// ---- Resolution and types ----

bool fits(Type have, Type want) {
  if (have == want) return true;
  if (want == Type::polynomial) return have == Type::scalar || have == Type::integer;
  if (want == Type::scalar) return have == Type::integer;
  return false;
}

Type join(Type a, Type b) {
  if (a == Type::polynomial || b == Type::polynomial) return Type::polynomial;
  if (a == Type::scalar || b == Type::scalar) return Type::scalar;
  return Type::integer;
}

void need(const Node& n, Type want, const std::string& where) {
  if (!fits(n.type, want))
    problem(n.pos, where + " is " + std::string(to_string(n.type)) + ", not " + std::string(to_string(want)),
            std::string(want == Type::boolean ? "a formula (a comparison, a predicate, and/or/not ...)"
                        : want == Type::integer ? "an integer expression in integer parameters and sum indices"
                        : want == Type::scalar  ? "an expression free of s"
                                                : "a polynomial in s"));
}

void resolve_name(Node& n, Scope& scope) {
  const std::string& x = n.name;
  for (std::size_t i = scope.bound.size(); i-- > 0;)
    if (scope.bound[i] == x) {
      n.ref = Ref::bound, n.slot = i, n.type = Type::integer;
      return;
    }
  if (x == "s") {
    n.ref = Ref::s, n.type = Type::polynomial;
    return;
  }
  auto find = [&](const std::vector<std::string>& v) {
    return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  if (const auto i = find(scope.parameters); i < scope.parameters.size()) {
    n.ref = Ref::parameter, n.slot = i, n.type = Type::scalar;
    return;
  }
  if (const auto i = find(scope.families); i < scope.families.size()) {
    n.ref = Ref::family, n.slot = i, n.type = Type::integer;
    return;
  }
  for (std::size_t i = 0; i < scope.indexed.size(); ++i)
    if (scope.indexed[i].name == x) problem(n.pos, "the indexed parameter " + x + " without an index", x + "[k]");
  for (std::size_t i = 0; i < scope.lets.size(); ++i)
    if (scope.lets[i].name == x) {
      if (i >= scope.visible_lets) problem(n.pos, "\"" + x + "\" is defined later (or is this definition)", "a name defined above");
      n.ref = Ref::let, n.slot = i, n.type = scope.lets[i].type;
      return;
    }
  for (std::size_t i = 0; i < scope.polynomials.size(); ++i)
    if (scope.polynomials[i].name == x) {
      if (i >= scope.visible_polynomials)
        problem(n.pos, "\"" + x + "\" is defined later (or is this definition)", "a polynomial defined above");
      n.ref = Ref::polynomial, n.slot = i, n.type = Type::polynomial;
      return;
    }
  if (const Builtin* b = builtin(x)) {  // a bare predicate: the call without arguments
    n.kind = Node::Kind::call;
    (void)b;
    resolve(n, scope);
    return;
  }
  std::string known;
  auto add = [&](const std::string& k) { known += (known.empty() ? "" : ", ") + k; };
  for (const auto& p : scope.parameters) add(p);
  for (const auto& p : scope.families) add(p);
  for (const auto& p : scope.indexed) add(p.name + "[k]");
  for (std::size_t i = 0; i < scope.visible_lets; ++i) add(scope.lets[i].name);
  for (std::size_t i = 0; i < scope.visible_polynomials; ++i) add(scope.polynomials[i].name);
  problem(n.pos, "an unknown name \"" + x + "\"", "s, a declared name (" + (known.empty() ? "none" : known) +
                                                      ") or a function such as stable(P)");
}

void resolve_call_plain(Node& n, Scope& scope);
std::optional<Q> constant_value(const Node& n);

void resolve_call(Node& n, Scope& scope) {
  const Builtin* b = builtin(n.name);
  if (!b || !b->region || n.args.empty() || n.args.back().kind != Node::Kind::call || !is_gamma_name(n.args.back().name)) {
    resolve_call_plain(n, scope);
    return;
  }
  // The root region: resolved here (its names are not functions), the rest as usual.
  Node gamma = std::move(n.args.back());
  n.args.pop_back();
  const std::vector<std::string_view> params = geom::root_region_named(gamma.name)->parameters();
  if (gamma.args.size() != params.size()) {
    std::string usage = gamma.name + "(";
    for (std::size_t k = 0; k < params.size(); ++k) usage += (k ? ", " : "") + std::string(params[k]);
    problem(gamma.pos, gamma.name + " with " + std::to_string(gamma.args.size()) + " arguments", usage + ")");
  }
  for (Node& a : gamma.args) {
    resolve(a, scope);
    need(a, Type::scalar, "the argument of " + gamma.name);
  }
  gamma.type = Type::scalar;
  // A Γ of constants is checked now, at load (sector(-1), disc(0, 0)); one that depends on
  // parameters is checked where it is evaluated.
  std::vector<Q> values;
  for (const Node& a : gamma.args)
    if (const auto v = constant_value(a)) values.push_back(*v);
  if (values.size() == gamma.args.size())
    if (const std::string why = geom::root_region_named(gamma.name)->invalid(values); !why.empty()) {
      std::string usage = gamma.name + "(";
      for (std::size_t k = 0; k < params.size(); ++k) usage += (k ? ", " : "") + std::string(params[k]);
      problem(gamma.pos, "an invalid root region: " + why,
              usage + ") with " + std::string(geom::root_region_named(gamma.name)->condition()));
    }
  resolve_call_plain(n, scope);
  n.args.push_back(std::move(gamma));
}

void resolve_call_plain(Node& n, Scope& scope) {
  // A named polynomial called: composition P(q(s)), or its value P(x) at a scalar x.
  for (std::size_t i = 0; i < scope.visible_polynomials; ++i)
    if (scope.polynomials[i].name == n.name) {
      if (n.args.size() != 1) problem(n.pos, n.name + " called with " + std::to_string(n.args.size()) + " arguments", n.name + "(expression)");
      resolve(n.args[0], scope);
      need(n.args[0], Type::polynomial, "the argument of " + n.name);
      n.ref = Ref::polynomial, n.slot = i;
      n.type = n.args[0].type == Type::polynomial ? Type::polynomial : Type::scalar;
      return;
    }
  const Builtin* b = builtin(n.name);
  if (!b) {
    std::string names;
    for (const auto& f : builtins()) names += (names.empty() ? "" : ", ") + std::string(f.name);
    problem(n.pos, "no function \"" + n.name + "\"", "a named polynomial or one of " + names);
  }
  n.builtin = b->id;
  if (b->id == B::sum || b->id == B::prod || b->id == B::all || b->id == B::any) {
    const bool quantifier = b->id == B::all || b->id == B::any;
    if (n.args.size() != 4 || n.args[1].kind != Node::Kind::name)
      problem(n.pos, n.name + " takes " + (quantifier ? "a formula" : "an expression") + ", an index name and two bounds",
              signature(*b));
    const std::string& k = n.args[1].name;
    if (builtin(k) || k == "s") problem(n.args[1].pos, "\"" + k + "\" cannot be a sum's index", "a fresh name such as k");
    for (int i : {2, 3}) {
      resolve(n.args[static_cast<std::size_t>(i)], scope);
      need(n.args[static_cast<std::size_t>(i)], Type::integer, "a sum's bound");
    }
    n.args[1].ref = Ref::bound, n.args[1].slot = scope.bound.size(), n.args[1].type = Type::integer;
    scope.bound.push_back(k);
    try {
      resolve(n.args[0], scope);
    } catch (...) {
      scope.bound.pop_back();
      throw;
    }
    scope.bound.pop_back();
    if (quantifier) {
      need(n.args[0], Type::boolean, "the body of " + n.name);
      n.type = Type::boolean;
      return;
    }
    if (n.args[0].type == Type::boolean) need(n.args[0], Type::polynomial, "a " + n.name + "'s term");
    n.type = n.args[0].type == Type::integer ? Type::integer : n.args[0].type;
    return;
  }
  // The polynomial argument may be left out where a default applies.
  const long fallback = b->region ? scope.region_polynomial : scope.default_polynomial;
  const bool omittable = !b->args.empty() && b->args[0] == Type::polynomial &&
                         ((b->region && scope.has_section) || fallback >= 0);
  if (n.args.empty() && b->args.size() == 1 && omittable && !(b->region && scope.has_section)) {
    Node p;
    p.kind = Node::Kind::name;
    p.pos = n.pos;
    p.name = scope.polynomials[static_cast<std::size_t>(fallback)].name;
    n.args.insert(n.args.begin(), std::move(p));
  }
  if (b->region && scope.has_section && n.args.empty()) {
    n.type = b->result;
    return;
  }
  if (n.args.size() != b->args.size())
    problem(n.pos, n.name + " with " + std::to_string(n.args.size()) + " arguments",
            signature(*b) + (b->args.empty() || b->args[0] != Type::polynomial || scope.default_polynomial >= 0
                                 ? std::string()
                                 : " (no polynomial P is declared, so P must be named)"));
  for (std::size_t i = 0; i < n.args.size(); ++i) {
    resolve(n.args[i], scope);
    need(n.args[i], b->args[i], "argument " + std::to_string(i + 1) + " of " + n.name);
  }
  if (b->region && (n.args[0].kind != Node::Kind::name || n.args[0].ref != Ref::polynomial))
    problem(n.args[0].pos, "a region predicate of an expression", "the name of a polynomial, whose [plane] is meant");
  n.type = b->result;
}

void resolve_chain(Node& n) {
  bool polynomial = false;
  for (const Node& a : n.args) {
    if (a.type == Type::boolean)
      problem(a.pos, "a comparison of a formula", "comparisons between expressions (use iff to equate formulas)");
    polynomial = polynomial || a.type == Type::polynomial;
  }
  if (polynomial)
    for (const Rel r : n.rels)
      if (r != Rel::eq && r != Rel::ne)
        problem(n.pos, "an order between polynomials in s", "== or != between polynomials, < <= > >= between scalars");
  n.type = Type::boolean;
}

const char* rel_text(Rel r) {
  switch (r) {
    case Rel::lt: return "<";
    case Rel::le: return "<=";
    case Rel::gt: return ">";
    case Rel::ge: return ">=";
    case Rel::eq: return "==";
    case Rel::ne: return "!=";
  }
  return "?";
}

// Precedence for printing: larger binds tighter.
int precedence(const Node& n) {
  switch (n.kind) {
    case Node::Kind::iff: return 1;
    case Node::Kind::implies: return 2;
    case Node::Kind::logic_or: return 3;
    case Node::Kind::logic_and: return 4;
    case Node::Kind::logic_not: return 5;
    case Node::Kind::chain: return 6;
    case Node::Kind::add: case Node::Kind::sub: return 7;
    case Node::Kind::mul: case Node::Kind::div: return 8;
    case Node::Kind::neg: return 9;
    case Node::Kind::pow: return 10;
    case Node::Kind::number: return n.value.get_den() == 1 && n.value >= 0 ? 12 : n.value < 0 ? 9 : 8;
    default: return 12;
  }
}

std::string wrap(const Node& n, int at_least) {
  const std::string t = print(n);
  return precedence(n) < at_least ? "(" + t + ")" : t;
}

// The exact value of a subexpression free of names (a literal, or + - * / ^ of them), or
// nullopt; a division by zero or an absurd power among literals is refused here, at load.
std::optional<Q> constant_value(const Node& n) {
  switch (n.kind) {
    case Node::Kind::number: return n.value;
    case Node::Kind::neg: {
      const auto a = constant_value(n.args[0]);
      return a ? std::optional<Q>(-*a) : std::nullopt;
    }
    case Node::Kind::add: case Node::Kind::sub: case Node::Kind::mul: case Node::Kind::div: {
      const auto a = constant_value(n.args[0]), b = constant_value(n.args[1]);
      if (n.kind == Node::Kind::div && b && *b == 0) problem(n.args[1].pos, "a division by zero", "a non-zero divisor");
      if (!a || !b) return std::nullopt;
      if (mpz_sizeinbase(a->get_num_mpz_t(), 2) + mpz_sizeinbase(b->get_num_mpz_t(), 2) > 1 << 16) return std::nullopt;
      switch (n.kind) {
        case Node::Kind::add: return Q(*a + *b);
        case Node::Kind::sub: return Q(*a - *b);
        case Node::Kind::mul: return Q(*a * *b);
        default: return Q(*a / *b);
      }
    }
    case Node::Kind::pow: {
      const auto k = constant_value(n.args[1]);
      if (!k) return std::nullopt;
      if (k->get_den() != 1) problem(n.args[1].pos, "an exponent that is not an integer", "an integer exponent");
      if (abs(*k) > 256) problem(n.args[1].pos, "an exponent beyond 256", "|exponent| <= 256");
      const auto a = constant_value(n.args[0]);
      if (a && *a == 0 && *k < 0) problem(n.pos, "a division by zero (0 to a negative power)", "a non-zero base");
      return std::nullopt;  // not folded further: large powers of literals stay lazy
    }
    default: return std::nullopt;
  }
}

}  // namespace

std::string_view to_string(Type t) {
  switch (t) {
    case Type::boolean: return "a formula";
    case Type::integer: return "an integer";
    case Type::scalar: return "a scalar";
    case Type::polynomial: return "a polynomial in s";
  }
  return "?";
}

Node parse(const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) problem(0, "empty", "an expression or a formula");
  return Parser(text).formula();
}

bool is_builtin(const std::string& name) { return builtin(name) != nullptr; }
bool is_gamma_name(const std::string& name) { return geom::root_region_named(name) != nullptr; }

const Node* gamma_argument(const Node& call) {
  if (call.kind != Node::Kind::call || !is_region_predicate(call.name) || call.args.empty()) return nullptr;
  const Node& last = call.args.back();
  return last.kind == Node::Kind::call && is_gamma_name(last.name) ? &last : nullptr;
}

std::size_t polynomial_arguments(const Node& call) { return call.args.size() - (gamma_argument(call) ? 1 : 0); }

bool is_region_predicate(const std::string& name) {
  const Builtin* b = builtin(name);
  return b && b->region;
}

void names_in(const Node& n, std::vector<std::string>& out) {
  if (n.kind == Node::Kind::name) out.push_back(n.name);
  for (const Node& a : n.args) names_in(a, out);
}

void integer_context_names(const Node& n, std::vector<std::string>& out) {
  auto all = [&](const Node& m) { names_in(m, out); };
  if (n.kind == Node::Kind::pow) all(n.args[1]);
  if (n.kind == Node::Kind::index) all(n.args[0]);
  // (on the unresolved tree: looked up by name)
  const Builtin* b = n.kind == Node::Kind::call ? builtin_named(n.name) : nullptr;
  if (b && (b->id == B::sum || b->id == B::prod || b->id == B::all || b->id == B::any) && n.args.size() == 4)
    all(n.args[2]), all(n.args[3]);
  if (b && b->id == B::coeff && n.args.size() == 2) all(n.args[1]);
  for (const Node& a : n.args) integer_context_names(a, out);
}

void resolve(Node& n, Scope& scope) {
  using K = Node::Kind;
  switch (n.kind) {
    case K::number:
      n.type = n.value.get_den() == 1 ? Type::integer : Type::scalar;
      return;
    case K::boolean: n.type = Type::boolean; return;
    case K::name: resolve_name(n, scope); return;
    case K::call: resolve_call(n, scope); return;
    case K::index: {
      const auto it = std::find_if(scope.indexed.begin(), scope.indexed.end(),
                                   [&](const IndexedParameter& p) { return p.name == n.name; });
      if (it == scope.indexed.end())
        problem(n.pos, "\"" + n.name + "\" is not an indexed parameter", "a parameter declared with indices = [lo, hi]");
      resolve(n.args[0], scope);
      need(n.args[0], Type::integer, "an index");
      n.ref = Ref::indexed, n.slot = static_cast<std::size_t>(it - scope.indexed.begin()), n.type = Type::scalar;
      return;
    }
    default: break;
  }
  for (Node& a : n.args) resolve(a, scope);
  switch (n.kind) {
    case K::neg:
      need(n.args[0], Type::polynomial, "the operand of '-'");
      n.type = n.args[0].type;
      return;
    case K::add: case K::sub: case K::mul:
      for (const Node& a : n.args) need(a, Type::polynomial, "an operand of '" + std::string(n.kind == K::add ? "+" : n.kind == K::sub ? "-" : "*") + "'");
      n.type = join(n.args[0].type, n.args[1].type);
      return;
    case K::div:
      need(n.args[0], Type::polynomial, "the dividend");
      need(n.args[1], Type::scalar, "a divisor");
      constant_value(n);
      // A quotient of integers is fixed per instance too: where an integer is needed it
      // must be one there (n/2 at odd n is refused), and floor(n/2) always is.
      n.type = join(n.args[0].type, n.args[1].type);
      return;
    case K::pow:
      need(n.args[0], Type::polynomial, "a power's base");
      need(n.args[1], Type::integer, "an exponent");
      constant_value(n);
      n.type = n.args[0].type == Type::integer ? Type::scalar : n.args[0].type;
      return;
    case K::chain: resolve_chain(n); return;
    case K::logic_not: case K::logic_and: case K::logic_or: case K::implies: case K::iff:
      for (const Node& a : n.args) need(a, Type::boolean, "an operand of " + std::string(n.kind == K::logic_not ? "not" : n.kind == K::logic_and ? "and" : n.kind == K::logic_or ? "or" : n.kind == K::implies ? "implies" : "iff"));
      n.type = Type::boolean;
      return;
    default: return;
  }
}

bool uses_region(const Node& n, const Scope& scope) {
  if (n.kind == Node::Kind::call && is_region_predicate(n.name)) return true;
  if (n.ref == Ref::let && n.kind == Node::Kind::name && uses_region(scope.lets[n.slot].tree, scope)) return true;
  for (const Node& a : n.args)
    if (uses_region(a, scope)) return true;
  return false;
}

std::string print(const Node& n) {
  using K = Node::Kind;
  auto binary = [&](const char* op, int p) {
    // Left-associative: the right operand needs parentheses at equal precedence.
    return wrap(n.args[0], p) + op + wrap(n.args[1], p + 1);
  };
  switch (n.kind) {
    case K::number: return stabgeom::to_string(n.value);
    case K::boolean: return n.truth ? "true" : "false";
    case K::name: return n.name;
    case K::index: return n.name + "[" + print(n.args[0]) + "]";
    case K::call: {
      if (n.args.empty()) return n.name;  // a region predicate of the [section]
      std::string s = n.name + "(";
      for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? ", " : "") + print(n.args[i]);
      return s + ")";
    }
    case K::neg: return "-" + wrap(n.args[0], 9);
    case K::add: return binary(" + ", 7);
    case K::sub: return binary(" - ", 7);
    case K::mul: return binary("*", 8);
    case K::div: return binary("/", 8);
    case K::pow: return wrap(n.args[0], 11) + "^" + wrap(n.args[1], 10);
    case K::chain: {
      std::string s = wrap(n.args[0], 7);
      for (std::size_t i = 0; i < n.rels.size(); ++i) s += " " + std::string(rel_text(n.rels[i])) + " " + wrap(n.args[i + 1], 7);
      return s;
    }
    case K::logic_not: return "not " + wrap(n.args[0], 5);
    case K::logic_and:
    case K::logic_or: {
      const int p = n.kind == K::logic_and ? 4 : 3;
      std::string s;
      for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? (p == 4 ? " and " : " or ") : "") + wrap(n.args[i], p + 1);
      return s;
    }
    case K::implies: return wrap(n.args[0], 3) + " implies " + wrap(n.args[1], 2);
    case K::iff: return wrap(n.args[0], 2) + " iff " + wrap(n.args[1], 2);
  }
  return "?";
}

}  // namespace stabgeom::proofs::formula
