/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: planetary materials along T-rho relations (see
 * eos_relation.hpp). */
#include "planet/eos_relation.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "eos/error.hpp"
#include "equation_of_state.h"
#include "equation_of_state/planetary/registry.hpp"
#include "planet/roots.hpp"

namespace eoskit::planet {

namespace {

inline enum eos_planetary_material_id mid(int id) {
  return (enum eos_planetary_material_id)id;
}

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/* A number after '=' in "power=2" (whole text, finite). */
bool parse_number(const std::string &s, double &v) {
  if (s.empty()) return false;
  errno = 0;
  char *end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v) && errno != ERANGE;
}

}  // namespace

TRho parse_T_rho(const std::string &text, const std::string &where) {
  const char *expected =
      " (expected power=ALPHA for T = K rho^ALPHA, isothermal, adiabatic or entropy=S with S "
      "in J/K/kg)";
  TRho t;
  const auto eq = text.find('=');
  const std::string key = text.substr(0, eq);
  const std::string arg = eq == std::string::npos ? "" : text.substr(eq + 1);
  double v = 0.;
  if (key == "isothermal" && eq == std::string::npos) {
    t.kind = TRhoKind::power;
    t.alpha = 0.;
  } else if (key == "adiabatic" && eq == std::string::npos) {
    t.kind = TRhoKind::adiabatic;
  } else if (key == "power" && parse_number(arg, v)) {
    t.kind = TRhoKind::power;
    t.alpha = v;
  } else if (key == "entropy" && parse_number(arg, v)) {
    t.kind = TRhoKind::entropy;
    t.entropy = v;
  } else {
    throw Error(EOS_EINVAL, where + ": unknown T-rho relation '" + text + "'" + expected);
  }
  return t;
}

std::string describe_T_rho(const TRho &t) {
  switch (t.kind) {
    case TRhoKind::power:
      return t.alpha == 0. ? "isothermal" : "T = K rho^" + fmt6(t.alpha);
    case TRhoKind::adiabatic:
      return "adiabatic";
    case TRhoKind::entropy:
      return "s = " + fmt6(t.entropy) + " J/K/kg";
  }
  return "?";
}

int material_id_from_text(const std::string &text, const std::string &where) {
  for (const auto &e : planetary::registry)
    if (text == e.symbol) return e.id;
  errno = 0;
  char *end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (!text.empty() && end && *end == '\0' && errno != ERANGE && planetary::find_material((int)v))
    return (int)v;
  throw Error(EOS_EINVAL, where + ": unknown material '" + text +
                              "' (expected a MaterialID such as 101 or its symbol such as "
                              "Til_granite; eoskit materials lists them)");
}

std::string material_name(int mat_id) {
  const auto *e = planetary::find_material(mat_id);
  return e ? e->name : "unknown material";
}

EosRelation::EosRelation(int mat_id, const TRho &t_rho, const std::string &label)
    : id_(mat_id), t_rho_(t_rho), label_(label) {
  if (!eos_is_initialised())
    throw Error(EOS_ESTATE, label + ": the equation of state is not initialised");
  f_rho_ = eos_internal_to_si(eos_quantity_density);
  f_P_ = eos_internal_to_si(eos_quantity_pressure);
  f_T_ = eos_internal_to_si(eos_quantity_temperature);
  f_u_ = eos_internal_to_si(eos_quantity_specific_energy);
  f_s_ = eos_internal_to_si(eos_quantity_specific_entropy);
  /* An unloaded ID gives NaN from every function. */
  if (std::isnan(gas_pressure_from_internal_energy(1.f, 1.f, mid(id_))))
    throw Error(EOS_EMATERIAL, label + ": material " + std::to_string(id_) + " (" +
                                   material_name(id_) +
                                   ") is not loaded (initialise the EoS with its MaterialID)");
}

std::string EosRelation::describe() const {
  return "MaterialID " + std::to_string(id_) + ", " + material_name(id_) + ", " +
         describe_T_rho(t_rho_);
}

void EosRelation::refuse(const std::string &why) const {
  throw Error(EOS_EDOM, label_ + " (" + describe() + "): the material cannot follow this "
                            "T-rho relation: " + why);
}

double EosRelation::pressure_T(double rho, double T) const {
  return f_P_ * (double)gas_pressure_from_density_and_temperature(
                    (float)(rho / f_rho_), (float)(T / f_T_), mid(id_));
}

double EosRelation::pressure_s(double rho, double s) const {
  return f_P_ * (double)gas_pressure_from_entropy((float)(rho / f_rho_), (float)(s / f_s_),
                                                  mid(id_));
}

double EosRelation::temperature(double rho, double u) const {
  return f_T_ * (double)gas_temperature_from_internal_energy((float)(rho / f_rho_),
                                                             (float)(u / f_u_), mid(id_));
}

double EosRelation::entropy(double rho, double u) const {
  return f_s_ * (double)gas_entropy_from_internal_energy((float)(rho / f_rho_),
                                                         (float)(u / f_u_), mid(id_));
}

double EosRelation::internal_energy_s(double rho, double s) const {
  return f_u_ * (double)gas_internal_energy_from_entropy((float)(rho / f_rho_),
                                                         (float)(s / f_s_), mid(id_));
}

double EosRelation::internal_energy(double rho, double T) const {
  const float rho_i = (float)(rho / f_rho_);
  const float P_i = gas_pressure_from_density_and_temperature(rho_i, (float)(T / f_T_), mid(id_));
  double u = f_u_ * (double)gas_internal_energy_from_pressure(rho_i, P_i, mid(id_));
  if (u > 0. && std::fabs(temperature(rho, u) - T) <= 1e-6 * T) return u;
  /* T(rho, u) is non-decreasing in u: bracket in ln u from the guess. */
  auto g = [&](double x) { return temperature(rho, std::exp(x)) - T; };
  double x0 = std::log(u > 0. ? u : 1.), g0 = g(x0);
  if (g0 == 0.) return u;
  const double dir = g0 < 0. ? 1. : -1.;
  double step = 0.1;
  for (int i = 0; i < 60; ++i, step *= 2.) {
    const double x1 = x0 + dir * step, g1 = g(x1);
    if ((g1 > 0.) != (g0 > 0.) || g1 == 0.) {
      const RootResult r = brent(g, x0, x1, g0, g1, 1e-10, 0., 100);
      return std::exp(r.x);
    }
    x0 = x1;
    g0 = g1;
    if (!std::isfinite(g1)) break;
  }
  return nan_value;
}

double EosRelation::density_PT(double P, double T) const {
  const double guess = f_rho_ * (double)gas_density_from_pressure_and_temperature(
                                    (float)(P / f_P_), (float)(T / f_T_), mid(id_));
  const bool was = fixed_T_;
  const double was_T = T_fixed_;
  auto *self = const_cast<EosRelation *>(this);
  self->fixed_T_ = true;
  self->T_fixed_ = T;
  const double rho = Relation::density(P, guess > 0. && std::isfinite(guess) ? guess : 1e3);
  self->fixed_T_ = was;
  self->T_fixed_ = was_T;
  return rho;
}

double EosRelation::pressure(double rho) const {
  if (fixed_T_) return pressure_T(rho, T_fixed_);
  if (t_rho_.kind == TRhoKind::power) return pressure_T(rho, K_ * std::pow(rho, t_rho_.alpha));
  return pressure_s(rho, s_);
}

void EosRelation::state(double rho, double &T, double &u, double &s) const {
  if (t_rho_.kind == TRhoKind::power) {
    T = K_ * std::pow(rho, t_rho_.alpha);
    u = internal_energy(rho, T);
    s = entropy(rho, u);
  } else {
    s = s_;
    u = internal_energy_s(rho, s_);
    T = temperature(rho, u);
  }
}

double EosRelation::anchor(double P, double T) {
  anchored_ = false;
  double rho;
  if (t_rho_.kind == TRhoKind::entropy) {
    s_ = t_rho_.entropy;
    const double guess = density_PT(P, T);
    rho = Relation::density(P, guess > 0. ? guess : 1e3);
    if (!(rho > 0.))
      refuse("no density of this material has P = " + fmt6(P) + " Pa at s = " + fmt6(s_) +
             " J/K/kg");
  } else {
    rho = density_PT(P, T);
    if (!(rho > 0.))
      refuse("no density of this material has P = " + fmt6(P) + " Pa at T = " + fmt6(T) + " K");
  }
  if (t_rho_.kind == TRhoKind::power) {
    K_ = T / std::pow(rho, t_rho_.alpha);
    const double u = internal_energy(rho, T);
    if (!(u > 0.) || std::fabs(temperature(rho, u) - T) > 1e-3 * T)
      refuse("no internal energy at rho = " + fmt6(rho) + " kg/m^3 has T = " + fmt6(T) +
             " K (T(rho, u) reaches " + fmt6(temperature(rho, u > 0. ? u : 1.)) + " K)");
    if (!(temperature(rho, 2. * u) > temperature(rho, u)))
      refuse("T(rho, u) does not increase with u at rho = " + fmt6(rho) + " kg/m^3, u = " +
             fmt6(u) + " J/kg, so a temperature does not fix the state");
  } else {
    if (t_rho_.kind == TRhoKind::adiabatic) s_ = entropy(rho, internal_energy(rho, T));
    const double u = internal_energy_s(rho, s_);
    const double s_back = entropy(rho, u);
    const double scale = std::fabs(entropy(rho, 2. * u) - s_back);
    if (!(scale > 0.))
      refuse("s(rho, u) does not increase with u at rho = " + fmt6(rho) + " kg/m^3, u = " +
             fmt6(u) + " J/kg, so an entropy does not fix the state");
    if (!(std::fabs(s_back - s_) <= 1e-3 * scale))
      refuse("s = " + fmt6(s_) + " J/K/kg is outside what the material represents at rho = " +
             fmt6(rho) + " kg/m^3 (s(rho, u(rho, s)) = " + fmt6(s_back) + " J/K/kg)");
  }
  anchored_ = true;
  const double dP = pressure(rho * 1.001) - pressure(rho);
  if (!(dP > 0.))
    refuse("P does not increase with rho along the relation at rho = " + fmt6(rho) +
           " kg/m^3, P = " + fmt6(P) + " Pa: no hydrostatic layer can follow it");
  return rho;
}

}  // namespace eoskit::planet
