// The claim language's samplers (proofs/samplers.hpp): points where a stability hypothesis
// holds, and points on the boundaries of the atoms, exactly.
#include <catch2/catch.hpp>

#include <string>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::Q;

namespace {

// The part of a claim file's instance `label` ("n = 8"), direction `direction`.
const proofs::Claim& part_of(const proofs::FileClaim& f, const std::string& label, const std::string& direction = "") {
  for (const auto& inst : f.instances)
    if (inst.label == label)
      for (const auto& part : inst.parts)
        if (part.direction == direction) return part.claim;
  FAIL("no part " << label << " " << direction);
  throw;
}

proofs::Point centre(const proofs::Claim& c) {
  proofs::Point p;
  for (const auto& par : c.parameters) p.values.push_back(par.lo == par.hi ? par.lo : (par.lo + par.hi) / 2);
  return p;
}

void in_box(const proofs::Claim& c, const proofs::Point& p) {
  REQUIRE(p.values.size() == c.parameters.size());
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    CHECK(c.parameters[i].lo <= p[i]);
    CHECK(p[i] <= c.parameters[i].hi);
  }
}

const proofs::Boundary* boundary_named(const proofs::Claim& c, const std::string& part_of_name) {
  for (const auto& b : c.boundaries)
    if (b.name.find(part_of_name) != std::string::npos) return &b;
  return nullptr;
}

proofs::FileClaim load(const std::string& text) { return proofs::load_claim_text(text, "t.toml"); }

}  // namespace

TEST_CASE("hypothesis samplers draw where stable(P) and stable(Q) hold, inside the box", "[proofs][samplers]") {
  // Theorem 3.1's form at n = 8: uniform draws in [1/64, 64]^9 are almost never stable twice.
  const proofs::Claim* thm = proofs::find_claim("nik23.thm3_1.fixed-degree");
  REQUIRE(thm);
  REQUIRE(thm->parts);
  const proofs::Claim& c = part_of(*thm->parts, "n = 8");
  REQUIRE(c.samplers.size() == 1);
  CHECK(c.samplers[0].name == "stable(P), stable(Q) drawn from roots");
  int held = 0, drawn = 0;
  for (std::uint64_t word = 1; word <= 60; ++word) {
    const auto p = c.samplers[0].draw(centre(c), word * 0x9e3779b97f4a7c15ULL);
    if (!p) continue;
    ++drawn;
    in_box(c, *p);
    if (c.evaluate(*p).hypothesis == proofs::Truth::yes) ++held;
    // The same word, the same point.
    CHECK(c.samplers[0].draw(centre(c), word * 0x9e3779b97f4a7c15ULL)->values == p->values);
  }
  CHECK(drawn >= 50);
  CHECK(held >= drawn * 3 / 4);
}

TEST_CASE("a sampler only where a hypothesis asks for stability", "[proofs][samplers]") {
  const auto f = load(R"toml(id = "t.q"
statement = "s"
[parameters]
a0 = { range = [-4, 4], linear = true }
a1 = { range = [-4, 4], linear = true }
[polynomials]
P = "s^2 + a1*s + a0"
[claim]
conclusion = "stable(P) iff (a1 > 0 and a0 > 0)"
)toml");
  CHECK(part_of(f, "", "=>").samplers.size() == 1);  // stable(P) => ...
  CHECK(part_of(f, "", "<=").samplers.empty());       // a1 > 0 and a0 > 0 => stable(P)
}

TEST_CASE("atom boundaries solve l = r exactly for a parameter in which it is affine", "[proofs][samplers]") {
  const auto f = load(R"toml(id = "t.sector"
statement = "s"
[parameters]
a0 = { range = [-1, 16], linear = true }
a1 = { range = [-1, 16], linear = true }
mu = ["1/8", 8]
[polynomials]
P = "s^2 + a1*s + a0"
[claim]
conclusion = "sector_stable(P, mu) iff (a0 > 0 and a1 > 0 and 4*a0 <= (1 + mu^2)*a1^2)"
)toml");
  const proofs::Claim& c = part_of(f, "", "<=");
  const proofs::Boundary* b = boundary_named(c, "4*a0 = (1 + mu^2)*a1^2 (solved for a0)");
  REQUIRE(b);
  CHECK(boundary_named(c, "a1 = 0 (solved for a1)"));  // the other atoms' too
  // Quadratic in a1 and mu: kept only where affine; no such boundary for these.
  CHECK(boundary_named(c, "(1 + mu^2)*a1^2 (solved for a1)") == nullptr);
  CHECK(boundary_named(c, "(1 + mu^2)*a1^2 (solved for mu)") == nullptr);
  int on = 0;
  for (int k = 1; k <= 30; ++k) {
    proofs::Point p = centre(c);
    p.values[1] = Q(k, 4);           // a1
    p.values[2] = Q(1, 8) + Q(k, 5);  // mu
    const auto q = b->project(p);
    if (!q) continue;
    ++on;
    in_box(c, *q);
    CHECK(4 * (*q)[0] == (1 + (*q)[2] * (*q)[2]) * (*q)[1] * (*q)[1]);
    // There the roots lie on the sector's edge: the non-strict claim fails.
    CHECK(c.evaluate(*q).violated());
  }
  CHECK(on >= 5);
}

TEST_CASE("stability boundaries put a root of P on the edge of its region", "[proofs][samplers]") {
  const std::string base = R"toml(id = "t.cubic"
statement = "s"
[parameters]
a0 = ["1/16", 16]
a1 = ["1/16", 16]
a2 = ["1/16", 16]
[polynomials]
P = "s^3 + a2*s^2 + a1*s + a0"
[claim]
conclusion = "CONCLUSION"
)toml";
  auto with = [&](const std::string& conclusion) {
    std::string t = base;
    return load(t.replace(t.find("CONCLUSION"), 10, conclusion));
  };
  const auto f = with("stable(P) iff a2*a1 >= a0");
  const auto axis = with("axis_roots(P) >= 1");
  const proofs::Claim& c = part_of(f, "", "<=");
  const proofs::Boundary* b = boundary_named(c, "a root of P on the edge");
  REQUIRE(b);
  int on = 0;
  for (int k = 1; k <= 40; ++k) {
    proofs::Point p = centre(c);
    p.values[0] = Q(k, 3), p.values[1] = Q(41 - k, 3), p.values[2] = Q(k + 2, 7);
    const auto q = b->project(p);
    if (!q) continue;
    ++on;
    in_box(c, *q);
    CHECK(axis.claim.evaluate(*q).conclusion == proofs::Truth::yes);
  }
  CHECK(on >= 10);
}
