#include "aero/atmosphere.hpp"

#include <mpfr.h>

#include <fmt/format.h>

#include <string>

#include "geom/error.hpp"

namespace stabgeom::aero {
namespace {

// An MPFR number with its precision, freed on scope exit.
class Real {
 public:
  explicit Real(mpfr_prec_t prec) { mpfr_init2(v_, prec); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  ~Real() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }

 private:
  mpfr_t v_;
};

void check_altitude(double h) {
  if (!(h >= kMinAltitude && h <= kMaxAltitude))
    fail("bad-altitude", "standard atmosphere", fmt::format("{}", h), "the altitude is outside the model",
         fmt::format("a geometric altitude in [{}, {}] m", kMinAltitude, kMaxAltitude));
}

// The whole model at precision prec; `out(field, value)` receives each result.
template <class Out>
void compute(const Q& altitude, mpfr_prec_t prec, Out out) {
  const auto rnd = MPFR_RNDN;
  auto set = [&](Real& r, const char* decimal) { mpfr_set_str(r.get(), decimal, 10, rnd); };
  Real r(prec), g0(prec), gas(prec), kappa(prec), t0(prec), p0(prec), lapse(prec), h(prec), hg(prec), t(prec),
      p(prec), tmp(prec), tmp2(prec);
  set(r, "6356766");
  set(g0, "9.80665");
  set(gas, "287.05287");
  set(kappa, "1.4");
  set(t0, "288.15");
  set(p0, "101325");
  set(lapse, "0.0065");
  mpfr_set_q(h.get(), altitude.get_mpq_t(), rnd);
  // Hg = r h / (r + h)
  mpfr_add(tmp.get(), r.get(), h.get(), rnd);
  mpfr_mul(hg.get(), r.get(), h.get(), rnd);
  mpfr_div(hg.get(), hg.get(), tmp.get(), rnd);
  // exponent g0 / (R lapse)
  Real expo(prec);
  mpfr_mul(tmp.get(), gas.get(), lapse.get(), rnd);
  mpfr_div(expo.get(), g0.get(), tmp.get(), rnd);
  Real tropopause(prec);
  set(tropopause, "11000");
  if (mpfr_lessequal_p(hg.get(), tropopause.get())) {
    mpfr_mul(tmp.get(), lapse.get(), hg.get(), rnd);
    mpfr_sub(t.get(), t0.get(), tmp.get(), rnd);
    mpfr_div(tmp.get(), t.get(), t0.get(), rnd);
    mpfr_pow(tmp.get(), tmp.get(), expo.get(), rnd);
    mpfr_mul(p.get(), p0.get(), tmp.get(), rnd);
  } else {
    Real t11(prec), p11(prec);
    mpfr_mul(tmp.get(), lapse.get(), tropopause.get(), rnd);
    mpfr_sub(t11.get(), t0.get(), tmp.get(), rnd);  // 216.65
    mpfr_div(tmp.get(), t11.get(), t0.get(), rnd);
    mpfr_pow(tmp.get(), tmp.get(), expo.get(), rnd);
    mpfr_mul(p11.get(), p0.get(), tmp.get(), rnd);
    mpfr_set(t.get(), t11.get(), rnd);
    // p = p11 exp(-g0 (Hg - 11000) / (R T11))
    mpfr_sub(tmp.get(), hg.get(), tropopause.get(), rnd);
    mpfr_mul(tmp.get(), tmp.get(), g0.get(), rnd);
    mpfr_mul(tmp2.get(), gas.get(), t11.get(), rnd);
    mpfr_div(tmp.get(), tmp.get(), tmp2.get(), rnd);
    mpfr_neg(tmp.get(), tmp.get(), rnd);
    mpfr_exp(tmp.get(), tmp.get(), rnd);
    mpfr_mul(p.get(), p11.get(), tmp.get(), rnd);
  }
  Real rho(prec), a(prec);
  mpfr_mul(tmp.get(), gas.get(), t.get(), rnd);
  mpfr_div(rho.get(), p.get(), tmp.get(), rnd);
  mpfr_mul(tmp.get(), tmp.get(), kappa.get(), rnd);
  mpfr_sqrt(a.get(), tmp.get(), rnd);
  out(hg.get(), t.get(), p.get(), rho.get(), a.get());
  // MPFR caches constants (log 2 for exp and pow) per thread; a search's worker threads
  // would leave theirs behind when they exit.
  mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
}

}  // namespace

AtmosphereState<double> standard_atmosphere(double altitude) {
  check_altitude(altitude);
  AtmosphereState<double> s{};
  compute(Q(altitude), 80, [&](mpfr_ptr hg, mpfr_ptr t, mpfr_ptr p, mpfr_ptr rho, mpfr_ptr a) {
    s = {mpfr_get_d(hg, MPFR_RNDN), mpfr_get_d(t, MPFR_RNDN), mpfr_get_d(p, MPFR_RNDN), mpfr_get_d(rho, MPFR_RNDN),
         mpfr_get_d(a, MPFR_RNDN)};
  });
  return s;
}

AtmosphereState<Q> standard_atmosphere_q(const Q& altitude) {
  check_altitude(to_double(altitude));
  AtmosphereState<Q> s{};
  // 20 significant decimal digits: shorter witnesses, and far below any margin here.
  auto q = [](mpfr_ptr v) {
    mpfr_exp_t e = 0;
    char* digits = mpfr_get_str(nullptr, &e, 10, 20, v, MPFR_RNDN);
    std::string m(digits);
    mpfr_free_str(digits);
    const bool negative = !m.empty() && m[0] == '-';
    if (negative) m.erase(0, 1);
    // value = 0.m * 10^e
    mpz_class num(m), ten(10), scale;
    const long shift = static_cast<long>(e) - static_cast<long>(m.size());
    mpz_pow_ui(scale.get_mpz_t(), ten.get_mpz_t(), static_cast<unsigned long>(shift < 0 ? -shift : shift));
    Q r = shift < 0 ? Q(num, scale) : Q(num * scale);
    r.canonicalize();
    return negative ? Q(-r) : r;
  };
  compute(altitude, 256, [&](mpfr_ptr hg, mpfr_ptr t, mpfr_ptr p, mpfr_ptr rho, mpfr_ptr a) {
    s = {q(hg), q(t), q(p), q(rho), q(a)};
  });
  return s;
}

}  // namespace stabgeom::aero
