// The standard atmosphere (GOST 4401-81, the same as ISA up to 20 km), from its defining
// formulas, not from tables.
//
// The model: dry air, a perfect gas with R = 287.05287 J/(kg K) and kappa = 1.4, in
// hydrostatic equilibrium under g0 = 9.80665 m/s^2, with sea-level T0 = 288.15 K and
// p0 = 101325 Pa. The temperature is a function of the geopotential altitude
// Hg = r h / (r + h) (r = 6356766 m, h the geometric altitude): T = T0 - 0.0065 Hg up to
// Hg = 11 km (the troposphere), T = 216.65 K from 11 to 20 km (isothermal). Then
//   p = p0 (T / T0)^(g0 / (R 0.0065))         in the troposphere,
//   p = p11 exp(-g0 (Hg - 11000) / (R T11))   above,
//   rho = p / (R T),   a = sqrt(kappa R T).
// GOST's tables are indexed by the geometric altitude; so is this.
#pragma once

#include "geom/rational.hpp"

namespace stabgeom::aero {

// The altitudes the model covers: geometric metres, from -2 km (GOST's lower limit) to the
// top of the isothermal layer (Hg = 20 km, h = 20 063 m).
inline constexpr double kMinAltitude = -2000, kMaxAltitude = 20063;

template <class T>
struct AtmosphereState {
  T geopotential;    // m
  T temperature;     // K
  T pressure;        // Pa
  T density;         // kg/m^3
  T speed_of_sound;  // m/s
};

// In doubles. Throws Error "bad-altitude" outside [kMinAltitude, kMaxAltitude].
AtmosphereState<double> standard_atmosphere(double altitude);

// Each quantity computed in MPFR with 256-bit precision and rounded to 20 significant
// decimal digits, as an exact rational: a rational model of the atmosphere, within 1e-19
// relative of the transcendental one, for exact decisions downstream.
AtmosphereState<Q> standard_atmosphere_q(const Q& altitude);

}  // namespace stabgeom::aero
