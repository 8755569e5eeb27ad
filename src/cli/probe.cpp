/* SPDX-License-Identifier: LGPL-3.0-or-later */
#include "probe.hpp"

#include <cmath>

#include "eos/functions.hpp"

namespace eoskit {

namespace {

/* Relative step of the differences the derivatives are checked against,
 * and the tolerance of that check (float differences: 6e-8 / 1e-3). */
constexpr float kStep = 1e-3f;
constexpr double kDerivativeTolerance = 1e-2;

bool derivative(Output o) {
  return o == Output::dP_drho || o == Output::dP_du || o == Output::gruneisen ||
         o == Output::bulk_modulus || o == Output::specific_heat;
}

}  // namespace

std::vector<ProbeResult> probe_material(const MaterialInfo &m) {
  const int id = m.id;
  const float rho = float(m.rho_ref_si / eos_internal_to_si(eos_quantity_density));
  const float u = float(m.u_ref_si / eos_internal_to_si(eos_quantity_specific_energy));
  auto find = [](const char *name) -> const Function & {
    for (const auto &f : functions)
      if (std::string(f.name) == name) return f;
    throw std::logic_error(name);
  };
  const float P = find("gas_pressure_from_internal_energy").call(rho, u, rho, id);
  const float c = find("gas_soundspeed_from_internal_energy").call(rho, u, rho, id);
  const float T = find("gas_temperature_from_internal_energy").call(rho, u, rho, id);
  const float A = find("gas_entropy_from_internal_energy").call(rho, u, rho, id);
  /* The derivatives against one-sided differences of P and T on the side
   * whose table cell holds the state (forward: a cell is [x_i, x_i+1)). */
  const auto &Pf = find("gas_pressure_from_internal_energy");
  const auto &Tf = find("gas_temperature_from_internal_energy");
  const float rho_h = rho * (1.f + kStep), u_h = u * (1.f + kStep);
  const double P_rho = (double(Pf.call(rho_h, u, rho, id)) - P) / (double(rho_h) - rho);
  const double P_u = (double(Pf.call(rho, u_h, rho, id)) - P) / (double(u_h) - u);
  const double cv = (double(u_h) - u) / (double(Tf.call(rho, u_h, rho, id)) - T);

  std::vector<ProbeResult> out;
  for (const auto &f : functions) {
    float a = rho, b = u;
    switch (f.inputs) {
      case Inputs::rho_u: break;
      case Inputs::rho_entropy: b = A; break;
      case Inputs::rho_P: b = P; break;
      case Inputs::rho_T: b = T; break;
      case Inputs::P_T: a = P; b = T; break;
      case Inputs::P_u: a = P; break;
    }
    const double v = f.call(a, b, rho, id);
    double expected = NAN;
    switch (f.output) {
      case Output::u: expected = u; break;
      case Output::P: expected = P; break;
      case Output::c: expected = c; break;
      case Output::T: expected = T; break;
      case Output::entropy: expected = A; break;
      case Output::rho: expected = rho; break;
      case Output::s: break;
      case Output::dP_drho: expected = P_rho; break;
      case Output::dP_du: expected = P_u; break;
      case Output::gruneisen: expected = P_u / rho; break;
      case Output::bulk_modulus: expected = double(rho) * c * c; break;
      case Output::specific_heat: expected = cv; break;
    }
    ProbeResult r{std::isfinite(v), v, 0.};
    if (r.ok && std::isfinite(expected)) {
      r.rel_err = std::fabs(v - expected) / std::fmax(std::fabs(expected), 1e-30);
      r.ok = r.rel_err < (derivative(f.output) ? kDerivativeTolerance : 1e-4);
    }
    if (f.output == Output::P || f.output == Output::c || f.output == Output::T ||
        f.output == Output::rho)
      r.ok = r.ok && v > 0.;
    out.push_back(r);
  }
  return out;
}

}  // namespace eoskit
