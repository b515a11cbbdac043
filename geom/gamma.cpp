// The Γ value type, its text form, and the operations that every root region shares; the
// regions themselves are the models in geom/gamma/.
#include "geom/gamma.hpp"

#include <algorithm>

#include "geom/error.hpp"

namespace stabgeom::geom {
namespace {

[[noreturn]] void bad(std::string_view place, std::string_view read, const std::string& reason) {
  fail("bad-gamma", place, read, reason, gamma_usage() + ", exact rationals");
}

std::string joined(const std::vector<std::string_view>& names, const char* separator) {
  std::string out;
  for (const auto n : names) out += (out.empty() ? "" : separator) + std::string(n);
  return out;
}

// "shift:SIGMA", "disc:C,R", "hurwitz".
std::string usage_of(const RootRegion& r) {
  const std::string params = joined(r.parameters(), ",");
  return std::string(r.name()) + (params.empty() ? "" : ":" + params);
}

}  // namespace

const RootRegion* root_region_named(std::string_view name) {
  for (const RootRegion* r : root_regions())
    if (r->name() == name) return r;
  return nullptr;
}

std::string gamma_usage() {
  const auto& all = root_regions();
  std::string out;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::string_view c = all[k]->condition();
    out += (k == 0 ? "" : k + 1 == all.size() ? " or " : ", ") + usage_of(*all[k]) + (c.empty() ? "" : " (" + std::string(c) + ")");
  }
  return out;
}

std::string gamma_help() {
  const auto& all = root_regions();
  std::string out;
  for (std::size_t k = 0; k < all.size(); ++k)
    out += (k == 0 ? "" : k + 1 == all.size() ? " or " : ", ") + usage_of(*all[k]) + " (" + std::string(all[k]->description()) + ")";
  return out;
}

std::string gamma_synopsis() {
  std::string out;
  for (const RootRegion* r : root_regions()) out += (out.empty() ? "" : "|") + usage_of(*r);
  return out;
}

Gamma::Gamma() : region_(root_regions().front()) {}

Gamma::Gamma(const RootRegion& region, std::vector<Q> params, std::string_view place, std::string_view read)
    : region_(&region), params_(std::move(params)) {
  const std::string text = read.empty() ? spec() : std::string(read);
  const std::size_t want = region.parameters().size();
  if (params_.size() != want)
    bad(place, text,
        want == 0 ? std::string(region.name()) + " takes no parameter"
                  : std::string(region.name()) + " needs " + std::to_string(want) + " parameter" + (want == 1 ? "" : "s") +
                        ", " + joined(region.parameters(), ","));
  if (const std::string why = region.invalid(params_); !why.empty()) bad(place, text, why);
}

Gamma Gamma::shift(const Q& sigma) { return Gamma(*root_region_named("shift"), {sigma}); }
Gamma Gamma::sector(const Q& mu, std::string_view place, std::string_view read) {
  return Gamma(*root_region_named("sector"), {mu}, place, read);
}
Gamma Gamma::disc(const Q& c, const Q& r, std::string_view place, std::string_view read) {
  return Gamma(*root_region_named("disc"), {c, r}, place, read);
}

bool Gamma::is_hurwitz() const noexcept { return region_ == root_regions().front(); }

std::string Gamma::spec() const {
  std::string p;
  for (const Q& q : params_) p += (p.empty() ? "" : ",") + stabgeom::to_string(q);
  return std::string(region_->name()) + (p.empty() ? "" : ":" + p);
}

Gamma parse_gamma(std::string_view text, std::string_view place) {
  const auto colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  const RootRegion* region = root_region_named(name);
  if (!region) bad(place, text, "an unknown root region");
  const std::size_t want = region->parameters().size();
  if (want == 0) {
    if (colon != std::string_view::npos) bad(place, text, std::string(name) + " takes no parameter");
    return Gamma(*region, {}, place, text);
  }
  if (colon == std::string_view::npos || colon + 1 == text.size())
    bad(place, text, std::string(name) + " needs its parameters after a colon");
  std::vector<Q> values;
  std::string_view rest = text.substr(colon + 1);
  for (;;) {
    const auto comma = rest.find(',');
    const std::string_view t = rest.substr(0, comma);
    try {
      values.push_back(parse_rational(t, place));
    } catch (const Error&) {
      bad(place, text, "\"" + std::string(t) + "\" is not an exact rational");
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return Gamma(*region, std::move(values), place, text);
}

Polynomial hurwitz_image(const Polynomial& p, const Gamma& gamma, int n) {
  STABGEOM_CHECK(n >= p.degree(), "the degree covers the polynomial");
  STABGEOM_CHECK(gamma.region().decomposition() == RootRegion::Decomposition::hurwitz_image, gamma.spec() + " has a Hurwitz image");
  return gamma.region().hurwitz_image(p, gamma.params(), n);
}

bool is_gamma_stable(const Polynomial& p, const Gamma& gamma) { return gamma.region().is_stable(p, gamma.params()); }

void check_gamma_size(const Gamma& gamma, int degree, std::string_view place) {
  std::size_t bits = 0;
  for (const Q& q : gamma.params())
    bits = std::max(bits, mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2));
  const std::size_t n = static_cast<std::size_t>(std::max(degree, 1));
  if (bits * n <= kMaxGammaBits) return;
  std::string shown = gamma.spec();
  if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
  fail("number-too-large", place, shown,
       "Γ's parameters have " + std::to_string(bits) + " bits: at degree " + std::to_string(degree) +
           " its exact images would hold numbers of about " + std::to_string(bits * n) + " bits",
       "at most " + std::to_string(kMaxGammaBits / n) + " bits in Γ's parameters at degree " + std::to_string(degree) +
           " (bits x degree <= " + std::to_string(kMaxGammaBits) + ")");
}

}  // namespace stabgeom::geom
