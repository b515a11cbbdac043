// The claim language: one typed formula layer for claim files (and, later, the solver
// back-ends).
//
// A text such as "stable(P) implies 0 < a0 < 2*a1" is parsed by hand (a recursive-descent
// parser with positions, so that every error names its column) into a syntax tree. The
// tree is then resolved against a Scope (which names are parameters, named polynomials,
// named subexpressions, bound index variables) and typed:
//   boolean   formulas: and, or, not, implies, iff, comparisons, predicates;
//   integer   what may stand in an exponent, an index or a sum's bounds: integer
//             literals, integer-only parameters (a degree n), sum variables, and + - * of
//             them; fixed within one instance of a degree family;
//   scalar    rational expressions in the parameters (and integer-valued terms such as
//             rhp_roots(P), or the region extremes sup_k1 ... that are known through
//             enclosures);
//   polynomial polynomials in s whose coefficients are scalars.
// Three consumers share the tree: the exact evaluator (formula_eval.hpp), the floating
// margin for searches (the same file), and `print`, the canonical text used in reports.
//
// Grammar (lowest precedence first; `implies` is right-associative, the rest left):
//   formula  := implies ("iff" implies)*
//   implies  := or ("implies" implies)?
//   or       := and ("or" and)*
//   and      := not ("and" not)*
//   not      := "not" not | chain
//   chain    := sum (rel sum)*          rel: < <= > >= == !=   (0 < a < b: both links)
//   sum      := product (("+" | "-") product)*
//   product  := unary (("*" | "/") unary)*
//   unary    := "-" unary | power
//   power    := postfix ("^" unary)?
//   postfix  := primary ("(" args ")" | "[" sum "]")*
//   primary  := number | name | "true" | "false" | "(" formula ")"
// Numbers are exact: 3, 3/4 (as a division), 0.25 and 1e-3 (exact decimals).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geom/rational.hpp"

namespace stabgeom::proofs::formula {

enum class Type { boolean, integer, scalar, polynomial };
std::string_view to_string(Type t);

enum class Rel { lt, le, gt, ge, eq, ne };

// The built-in functions of the claim language. resolve() looks a call's name up once and
// stores its id in the Node; every evaluator (exact, floating margin, Z3, QEPCAD B)
// switches on the id, compiled with -Werror=switch, so a new function is a compile error
// at every evaluator that has no case for it.
enum class BuiltinId {
  none,  // not a built-in: a named polynomial called, or not resolved yet
  stable, schur_stable, sector_stable, shifted_stable, real_simple_roots, interlaced,
  rhp_roots, axis_roots, lhp_roots, degree, diff, coeff, floor, sum, prod, all, any,
  region_empty, region_convex, region_bounded, region_components, curve_self_intersections, curve_cusps,
  sup_k1, inf_k1, sup_k2, inf_k2,
};

// What a built-in is: its name, argument and result types, and which evaluations it has
// beyond the exact one, in one table (formula.cpp). `region`: it needs a plane or a
// section, and has no floating margin (a claim that uses one is sampled, not searched);
// `z3`: it has an encoding for the decision procedures (QEPCAD B takes the same negation,
// except conditional terms such as degree's); a part that uses a function without one is
// "unsupported" there and keeps its sampling verdict.
struct Builtin {
  BuiltinId id = BuiltinId::none;
  const char* name = "";
  std::vector<Type> args;  // polynomial arguments may be omitted where a default applies
  Type result = Type::scalar;
  bool region = false;
  bool z3 = false;
};

// What a resolved name stands for.
enum class Ref {
  none,        // not resolved (yet)
  parameter,   // a scalar parameter: `slot` is its index in the Scope's parameters
  indexed,     // an indexed parameter a[k]: `slot` is its index in Scope::indexed
  family,      // an integer parameter fixed per instance (a degree n): index in Scope::families
  bound,       // a sum's index variable: `slot` counts the enclosing sums, outermost 0
  let,         // a named subexpression: index in Scope::lets
  polynomial,  // a named polynomial: index in Scope::polynomials
  s,           // the variable of the polynomials
};

struct Node {
  enum class Kind {
    number, boolean, name, index, call, neg, add, sub, mul, div, pow, chain, logic_not, logic_and, logic_or,
    implies, iff
  };
  Kind kind = Kind::number;
  std::size_t pos = 0;    // offset of the node's first character in its text
  Q value;                // number
  bool truth = false;     // boolean literal
  std::string name;       // name, index (the base), call (the function)
  std::vector<Rel> rels;  // chain: rels[i] relates args[i] and args[i + 1]
  std::vector<Node> args;
  // Set by resolve():
  Type type = Type::scalar;
  Ref ref = Ref::none;
  std::size_t slot = 0;
  BuiltinId builtin = BuiltinId::none;  // a call of a built-in function
};

// A syntax error or a type error: where (an offset into the text), why, what was expected.
struct Problem {
  std::size_t pos = 0;
  std::string reason, expected;
};

// Parses one text; throws Problem. Limits: 2000 characters, nesting 64 deep, 300 digits per
// number and |exponent| <= 300 in decimals.
Node parse(const std::string& text);

// A named subexpression or polynomial: its tree, and the offset of its text in the file
// that error messages count from.
struct Definition {
  std::string name;
  Node tree;
  Type type = Type::scalar;
};

struct IndexedParameter {
  std::string name;
  Node lo, hi;  // integer expressions in the family parameters
};

// Every name a formula may use. Definitions may use only those before them.
struct Scope {
  std::vector<std::string> parameters;  // scalar parameters
  std::vector<std::string> families;    // integer parameters fixed per instance
  std::vector<IndexedParameter> indexed;
  std::vector<Definition> lets, polynomials;
  std::vector<std::string> bound;       // the sum variables in scope (innermost last)
  std::size_t visible_lets = 0, visible_polynomials = 0;  // while resolving definitions
  // What stable, rhp_roots, ... without an argument (and the plane's region predicates)
  // apply to: the polynomial P, or the only one; -1 for none.
  long default_polynomial = -1;
  long region_polynomial = -1;  // the [plane]'s polynomial (its `polynomial` key, or the default)
  bool has_section = false;  // region predicates without an argument use the [section]
};

// The built-in functions, in the table's order; the one with an id, or with a name (null).
const std::vector<Builtin>& builtins();
const Builtin& builtin_of(BuiltinId id);
const Builtin* builtin_named(std::string_view name);
bool is_builtin(const std::string& name);
// Region and curve predicates: they need a plane or a section, and have no floating view.
bool is_region_predicate(const std::string& name);
// A region predicate's optional last argument names the root region Γ (geom/gamma.hpp):
// hurwitz(), shift(SIGMA), sector(MU) or disc(C, R), with scalar expressions, as in
// region_empty(P, sector(2)) or region_convex(shift(1/2)). Absent: hurwitz.
bool is_gamma_name(const std::string& name);
// The call's Γ argument, or nullptr; and how many arguments come before it.
const Node* gamma_argument(const Node& call);
std::size_t polynomial_arguments(const Node& call);

// The names that stand where an integer is needed (an exponent, an index, a sum's bounds),
// added to `out`: the integer parameters among them are the family parameters (fixed per
// instance), and the caller decides that before resolving.
void integer_context_names(const Node& n, std::vector<std::string>& out);
// Every name in the tree, in order (with repeats), added to `out`.
void names_in(const Node& n, std::vector<std::string>& out);

// Resolves names and computes types in place; throws Problem.
void resolve(Node& n, Scope& scope);

// True when the tree uses a region or curve predicate (through lets too).
bool uses_region(const Node& n, const Scope& scope);

// The canonical text: fixed spacing, minimal parentheses, numbers in lowest terms.
std::string print(const Node& n);

}  // namespace stabgeom::proofs::formula
