// A Hermite certificate: a proof, needing no solver, of a conclusion that is Hermite's
// quadratic form of a stable polynomial.
//
// For P(s) = a0 + a1 s + ... + ad s^d, P(j omega) = U(omega^2) + j omega V(omega^2) with
// U(x) = a0 - a2 x + a4 x^2 - ... and V(x) = a1 - a3 x + a5 x^2 - .... The Bezout matrix B of
// V and U,
//     (V(x) U(y) - V(y) U(x)) / (x - y) = sum over i, k of B[i][k] x^i y^k,
// is symmetric, and on the diagonal y = x it is V'(x) U(x) - V(x) U'(x) = v(x)^T B v(x),
// v(x) = (1, x, ..., x^(m-1)): the rate of the Hermite-Biehler curve U + jV. If P is stable
// and ad > 0, its Hurwitz determinants Delta(1) ... Delta(d) are positive (Hurwitz's
// criterion); where a nested chain of B's principal minors (the trailing ones, or the
// leading ones) is, identically in the parameters, positive multiples of Hurwitz
// determinants, B is positive definite (Sylvester's criterion), so v(x)^T B v(x) > 0 at
// every real x, since v(x) != 0.
//
// The certificate of a comparison L < R (or <=, >, >=) is that its gap R - L, expanded
// exactly over Q (expansion.hpp), is identically c v(x)^T B v(x) for a rational c > 0, one
// parameter x that P does not depend on, and B the Bezout matrix of a polynomial P that a
// hypothesis says is stable (its leading coefficient a positive constant). It then holds at
// every real x and for every stable P, not only in the box, whatever the other hypotheses
// say. An inequation L != R is certified the same way with c != 0 of either sign (the gap is
// then nowhere zero), and one of polynomials in s coefficient by coefficient, with x = s (the
// polynomial R - L has no real root, so it is not the zero polynomial).
//
// Three more kinds of conjunct rest on the same matrices. A gap that is identically c a_k
// (c > 0, a_k a coefficient of P) is positive since a stable P with a_d > 0 has every
// coefficient positive (Stodola's condition). A gap that is identically
// c (e(x)^T B0 e(x) + x e(x)^T B e(x)), B0 the Bezout matrix of x V and U, is the rate
// v'u - vu' of P(j omega) = u + j v at omega^2 = x (the Bezout form of v and u in omega,
// split into its even and odd part): where x >= 0 on the box and B0 too is positive
// definite by Hurwitz determinants, it is positive. And the root predicates of U and V:
// a nonreal root z of U or V would make v(z)^H B v(z) = B(conj z, z) =
// (V(conj z) U(z) - V(z) U(conj z)) / (conj z - z) zero, a multiple root r
// v(r)^T B v(r) = V'(r) U(r) - V(r) U'(r) zero, against B positive definite, so
// real_simple_roots(c U) and real_simple_roots(c V) hold (Hermite); with U(-t), V(-t) of
// positive coefficients (Stodola) their roots are positive, so stable(c U(-s)) and
// stable(c V(-s)); and V(r) U'(r) < 0 at U's roots, V'(t) U(t) > 0 at V's (the diagonal of
// the form), so each changes sign between consecutive roots of the other: interlaced of
// {c U, c' V}, and of {c U, c' s V} (at V's first root t1, V'(t1) < 0 < V(0), so
// U(t1) < 0 < U(0)).
//
// And a segment: stable(R) with R (up to a constant factor) t P + (1 - t) Q for stable
// hypotheses P, Q of one degree d and leading coefficient, t in [0, 1] on the box and in
// neither, where R's Bezout matrix is identically t B_P + (1 - t) B_Q (a difference P - Q in
// a0 and a1 only): B_R is then positive definite (B_P and B_Q are), so its principal minors
// are positive, and they are, identically for the generic polynomial of degree d, the
// determinants Delta(d - 1), Delta(d - 3), ... of Lienard-Chipart's criterion; R's
// coefficients are convex combinations of positive ones (Stodola), so R is stable.
//
// And the root gaps: a comparison, or stable(R), in a stable hypothesis P's coefficients.
// Every stable P of degree d (ad > 0) is E(s^2) + s O(s^2) with E, O their leading
// coefficients times prod (x + r) over roots 0 < t_1 < s_1 < t_2 < ... that alternate
// (Hermite-Biehler: the zeros of P(j omega)'s real and imaginary parts alternate), so with the
// roots written r_1 = g_1, r_2 = g_1 + g_2, ..., P's coefficients are polynomials of positive
// terms in d - 1 gaps g > 0 (hermite_biehler_roots). Each parameter the conclusion involves
// must be a coefficient of P (up to a rational factor); substituted, a gap R - L that has only
// positive terms is positive for every stable P, and so are R's coefficients and its
// determinants Delta(d - 1), Delta(d - 3), ... where those have only positive terms: R is then
// stable (Lienard-Chipart's criterion). not region_empty(P) on a [plane] gives such a P too,
// its two plane coordinates variables of their own. This proves Lemma 3.2's necessity
// (P-hat stable) and Kuznetsov-Nikolaev's inequalities over the coefficients at every n that
// the catalogue states, where nlsat and Routh's parameters both stop.
//
// Every step is an identity of polynomials over Q that is checked exactly; the two
// criteria are the classical theorems on which the Lienard-Chipart encoding of stable()
// rests too, and the root steps are the two-line arguments above, whose text the verdict
// carries. (tools/probe_bezoutian.py found the identities for the catalogue's phase rate.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "proofs/claim_file.hpp"
#include "proofs/multivariate.hpp"
#include "proofs/positivity.hpp"

namespace stabgeom::proofs {

// The back-end name that verdicts proved by a Hermite certificate carry; their encoding is
// "bezoutian".
inline constexpr const char* kHermiteCertificate = "Hermite certificate";

struct HermiteCertificate {
  std::size_t gaps = 0;         // comparisons certified
  std::size_t predicates = 0;   // predicates certified (real_simple_roots, stable, interlaced; segments)
  std::size_t inequations = 0;  // of them, L != R (scalars, or polynomials in s)
  std::size_t order = 0;        // the size of the largest Bezout matrix
  // "the gap of its comparison W(x) > 0, expanded exactly over Q, is identically
  // v(x)^T B v(x) in x, v(x) = (1, x, ..., x^3), B the 4 x 4 Bezout matrix ... so the
  // conclusion holds at every real x for every stable P, not only in the box, ..."
  std::string text;
};

// The certificate of the part's conclusion, or nullopt with `why` (where given) saying what
// failed first: no stable() hypothesis to take B from, a gap that is not the form, a minor
// that is no multiple of a Hurwitz determinant.
std::optional<HermiteCertificate> hermite_certificate(const FileClaim::Part& part, std::string* why = nullptr);

// A part's certificate that needs no solver, of either kind: its positivity certificate where
// it has one, else its Hermite certificate. What every run applies (judge_file_parts) and
// what a QEPCAD B "a counterexample exists" is held against (prove.cpp).
struct SolverFreeCertificate {
  std::string backend;   // kPositivityCertificate or kHermiteCertificate
  std::string encoding;  // "expansion" or "bezoutian"
  std::string text;      // what it shows
  bool hermite = false;
};
std::optional<SolverFreeCertificate> solver_free_certificate(const FileClaim::Part& part);

namespace hermite {

using Poly = multivariate::Polynomial;
using Matrix = std::vector<std::vector<Poly>>;

// The c with p == c q identically (nonzero), or nullopt.
std::optional<Q> multiple_of(const Poly& p, const Poly& q);

// U and V of P = a0 + a1 s + ... (ascending): P(j omega) = U(omega^2) + j omega V(omega^2),
// U = a0 - a2 x + a4 x^2 - ..., V = a1 - a3 x + ....
std::pair<std::vector<Poly>, std::vector<Poly>> hermite_biehler_parts(const std::vector<Poly>& a);

// The Bezout matrix of f and g (ascending coefficients, polynomials in the parameters):
// (f(x) g(y) - f(y) g(x)) / (x - y) = sum B[i][k] x^i y^k, of size max(deg f, deg g).
Matrix bezout(const std::vector<Poly>& f, const std::vector<Poly>& g);

// The leading principal minors det A[0..k)[0..k), k = 1 ... size, by Laplace expansion along
// the last row with the minors of the rows above kept per set of columns (no division).
// Throws std::length_error past 20000 terms in one minor, past 50 million products of terms
// (a bound on its time), or for a matrix larger than 16.
std::vector<Poly> leading_minors(const Matrix& a);

// The Hurwitz determinants Delta(1) ... Delta(d) of a0 + a1 s + ... + ad s^d (ascending), or
// Delta(1) ... Delta(up_to) only (the leading minors of the matrix's top left corner).
std::vector<Poly> hurwitz_determinants(const std::vector<Poly>& a, std::size_t up_to = SIZE_MAX);

// Hermite-Biehler's root parametrisation of degree d >= 2: the coefficients a0 ... ad, in the
// gaps g_1 ... g_(d-1) (variables 0 ... d - 2 of `vars`), of E(s^2) + s O(s^2) with
// E(x) = e prod (x + t_i), O(x) = o prod (x + s_j) and 0 < t_1 < s_1 < t_2 < s_2 < ..., the
// roots written r_1 = g_1, r_2 = g_1 + g_2, ... in that order; e and o are the two given
// leading coefficients, `lead` of s^d and `next` of s^(d-1). Every stable P of degree d is
// of this form for some gaps g > 0, with lead = ad > 0 and next = a(d-1) > 0: the roots of
// P(j omega)'s real part E(-omega^2) and of its imaginary part omega O(-omega^2) are real,
// simple and alternate, the imaginary part's at omega = 0 first (Hermite-Biehler).
std::vector<Poly> hermite_biehler_roots(std::size_t d, const Poly& lead, const Poly& next, std::size_t vars);

// Whether the symmetric matrix b is positive definite wherever every Hurwitz determinant in
// `hurwitz` (Delta(1) first) is positive: its trailing principal minors, or else its leading
// ones, each identically c Delta(j) for a rational c > 0. The chain in words ("trailing
// principal minors Delta(7), Delta(5), Delta(3), Delta(1)"), or nullopt with `why`.
// `indices`, where given, receives the j of each Delta(j) in the chain, in order.
std::optional<std::string> definite_by_hurwitz(const Matrix& b, const std::vector<Poly>& hurwitz, std::string* why = nullptr,
                                               std::vector<std::size_t>* indices = nullptr);

// For the generic polynomial c0 + c1 s + ... + c(d-1) s^(d-1) + lead s^d (its coefficients
// variables): the chain of its Bezout matrix's minors (definite_by_hurwitz) where it is,
// identically, positive multiples of exactly Delta(d - 1), Delta(d - 3), ... (the determinants
// of Lienard-Chipart's criterion), or nullopt with `why`. An identity of the generic
// polynomial holds for every polynomial of that degree and leading coefficient.
std::optional<std::string> lienard_chipart_chain(std::size_t d, const Q& lead, std::string* why = nullptr);

}  // namespace hermite
}  // namespace stabgeom::proofs
