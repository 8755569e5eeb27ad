/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: a layer of a planetary material (by MaterialID) along a
 * T-rho relation, through the public gas_* functions of the planetary EoS.
 *
 *   power=alpha   T = K rho^alpha, K from the layer's top (alpha = 0:
 *                 isothermal); P = P(rho, T(rho))
 *   adiabatic     s = s(rho_top, u(rho_top, T_top)); P = P(rho, s)
 *   entropy=s     a given specific entropy (T jumps at the layer's top)
 *
 * Every planetary family has T(rho, u) and s(rho, u) with their inverses, so
 * each relation exists for each family; at the layer's top the relation is
 * still refused, naming the layer, where the material data cannot carry it:
 * T or s that does not determine u there (they must increase with u), a
 * given T or s outside what the material represents (the round trip
 * T(rho, u(rho, T)) or s(rho, u(rho, s)) misses by more than 1e-3), or P
 * not increasing with rho along the relation. */
#ifndef EOSKIT_PLANET_EOS_RELATION_HPP
#define EOSKIT_PLANET_EOS_RELATION_HPP

#include <string>

#include "planet/profile.hpp"

namespace eoskit::planet {

enum class TRhoKind { power, adiabatic, entropy };

struct TRho {
  TRhoKind kind = TRhoKind::power;
  double alpha = 0.;   /* power */
  double entropy = 0.; /* entropy, J/K/kg */
};

/* Parses WoMa's spelling: "power=2", "isothermal" (power=0), "adiabatic",
 * "entropy=2500".  Throws EOS_EINVAL naming `where` and what is allowed. */
TRho parse_T_rho(const std::string &text, const std::string &where);

/* "T = K rho^2", "isothermal", "adiabatic", "s = 2500 J/K/kg". */
std::string describe_T_rho(const TRho &t);

/* The MaterialID of a registry symbol ("Til_iron") or a number ("100");
 * throws EOS_EINVAL naming `where` for anything else. */
int material_id_from_text(const std::string &text, const std::string &where);

/* The registry name of a MaterialID ("Tillotson iron"). */
std::string material_name(int mat_id);

class EosRelation : public Relation {
 public:
  /* The EoS must be initialised with mat_id loaded; `label` names the layer
   * in messages ("layer 2"). */
  EosRelation(int mat_id, const TRho &t_rho, const std::string &label);

  double anchor(double P, double T) override;
  double pressure(double rho) const override;
  void state(double rho, double &T, double &u, double &s) const override;
  int material_id() const override { return id_; }
  std::string describe() const override;

 private:
  /* P at (rho, T) and at (rho, s), SI. */
  double pressure_T(double rho, double T) const;
  double pressure_s(double rho, double s) const;
  /* u(rho, T): u(rho, P(rho, T)), polished by Brent on T(rho, u). */
  double internal_energy(double rho, double T) const;
  double temperature(double rho, double u) const;
  double entropy(double rho, double u) const;
  double internal_energy_s(double rho, double s) const;
  /* The density at (P, T), near the EoS's own rho(P, T). */
  double density_PT(double P, double T) const;
  [[noreturn]] void refuse(const std::string &why) const;

  int id_;
  TRho t_rho_;
  std::string label_;
  /* Internal -> SI factors. */
  double f_rho_, f_P_, f_T_, f_u_, f_s_;
  /* The anchored constant: K of T = K rho^alpha, or s. */
  double K_ = 0., s_ = 0.;
  bool anchored_ = false;
  /* While anchoring a power law: P(rho) at the fixed T_fixed_. */
  bool fixed_T_ = false;
  double T_fixed_ = 0.;
};

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_EOS_RELATION_HPP */
