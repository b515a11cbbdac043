#include "proofs/claim.hpp"

#include "proofs/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "geom/error.hpp"

namespace stabgeom::proofs {
namespace {

std::vector<Claim>& registry() {
  static std::vector<Claim> claims;
  return claims;
}

std::vector<void (*)()>& loaders() {
  static std::vector<void (*)()> l;
  return l;
}

// The registry with every deferred loader run (once, on first use).
const std::vector<Claim>& loaded() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (void (*load)() : loaders()) load();
    // A claim's fixed-degree form, by the catalogue's naming: X.fixed-degree states X.
    auto& r = registry();
    for (Claim& c : r) {
      const std::string form = c.id + ".fixed-degree";
      const bool exists = std::any_of(r.begin(), r.end(), [&](const Claim& x) { return x.id == form && x.parts; });
      const bool named = std::any_of(c.forms.begin(), c.forms.end(), [&](const Form& f) { return f.id == form; });
      if (exists && !named) c.forms.push_back({form});
    }
  });
  return registry();
}

}  // namespace

double parameter_at(const Parameter& p, double u) {
  const double lo = to_double(p.lo), hi = to_double(p.hi), t = std::clamp(u, 0.0, 1.0);
  if (p.integer) return std::min(hi, std::floor(lo + t * (hi - lo + 1)));
  if (!p.linear && lo > 0) return std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)));
  return lo + t * (hi - lo);
}

double parameter_u(const Parameter& p, double value) {
  const double lo = to_double(p.lo), hi = to_double(p.hi);
  if (!(hi > lo)) return 0;
  if (p.integer) return std::clamp((value - lo + 0.5) / (hi - lo + 1), 0.0, 1.0);
  if (!p.linear && lo > 0) return std::clamp(std::log(value / lo) / std::log(hi / lo), 0.0, 1.0);
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

bool is_one_point(const std::vector<Parameter>& parameters) {
  return std::all_of(parameters.begin(), parameters.end(), [](const Parameter& p) { return p.lo == p.hi; });
}

namespace {
constexpr NameTable<Truth, 3> kTruthNames{{{Truth::yes, "true"}, {Truth::no, "false"}, {Truth::unknown, "unknown"}}};
}  // namespace

std::string_view to_string(Truth t) { return name_in(kTruthNames, t); }
std::optional<Truth> truth_named(std::string_view name) { return value_in(kTruthNames, name); }

bool register_claim(Claim claim) {
  auto& r = registry();
  for (const Claim& c : r)
    if (c.id == claim.id) throw InternalError("claim registered twice: " + claim.id);
  r.push_back(std::move(claim));
  std::sort(r.begin(), r.end(), [](const Claim& a, const Claim& b) { return a.id < b.id; });
  return true;
}

bool register_loader(void (*load)()) {
  loaders().push_back(load);
  return true;
}

const std::vector<Claim>& catalogue() { return loaded(); }

const Claim* find_claim(std::string_view id) {
  for (const Claim& c : loaded())
    if (c.id == id) return &c;
  return nullptr;
}

Point parse_point(const Claim& c, std::string_view text, std::string_view place) {
  std::map<std::string, std::string> given;
  std::string item;
  std::istringstream in{std::string(text)};
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      fail("bad-params", place, item, "not a name=value pair", "name=value,... such as a2=60,a3=54");
    const std::string name = item.substr(0, eq);
    if (given.count(name)) fail("bad-params", place, name, "the parameter is given twice", "each parameter once");
    given[name] = item.substr(eq + 1);
  }
  Point p;
  for (const Parameter& par : c.parameters) {
    const auto it = given.find(par.name);
    if (it == given.end()) {
      if (par.lo == par.hi) {
        p.values.push_back(par.lo);
        continue;
      }
      fail("bad-params", place, par.name, "the parameter is missing",
           "a value in [" + to_string(par.lo) + ", " + to_string(par.hi) + "]");
    }
    const Q v = parse_rational(it->second, std::string(place) + " " + par.name);
    if (v < par.lo || v > par.hi)
      fail("bad-params", std::string(place) + " " + par.name, it->second, "outside the claim's parameter space",
           "a value in [" + to_string(par.lo) + ", " + to_string(par.hi) + "]");
    p.values.push_back(v);
    given.erase(it);
  }
  if (!given.empty()) {
    std::string names;
    for (const Parameter& par : c.parameters) names += (names.empty() ? "" : ", ") + par.name;
    fail("bad-params", place, given.begin()->first, "no such parameter in " + c.id, "one of " + names);
  }
  return p;
}

std::string format_point(const Claim& c, const Point& p) {
  std::string out;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    if (!out.empty()) out += ',';
    out += c.parameters[i].name + "=" + to_string(p[i]);
  }
  return out;
}

}  // namespace stabgeom::proofs
