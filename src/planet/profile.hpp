/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: spherical hydrostatic profiles of 1-3 layers.
 *
 *   dm/dr = 4 pi r^2 rho,   dP/dr = -G m rho / r^2,   dI/dr = (8 pi / 3) rho r^4
 *
 * integrated inward from the surface (r = R, m = M, P = P_s, T = T_s) with an
 * adaptive embedded Runge-Kutta pair (GSL rk8pd, error per step <= tol in
 * m / M and in ln P), layer by layer.  Each layer's density at pressure P
 * comes from its Relation (a material plus a T-rho relation); at a layer
 * boundary P and T are continuous and rho jumps.  A boundary is either at a
 * radius or at an enclosed mass (then located as an event of the
 * integration).  A trial (R, M, boundaries) is consistent when the mass runs
 * out exactly at the centre; the unknown of the problem (R, M, one boundary
 * radius, or two radii given the moment of inertia) is found by bracketed
 * root finding (Brent) on the mass left at the centre.  See doc/planets.md. */
#ifndef EOSKIT_PLANET_PROFILE_HPP
#define EOSKIT_PLANET_PROFILE_HPP

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace eoskit::planet {

/* A number in messages (6 significant digits). */
inline std::string fmt6(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

/* SWIFT's Newton constant (const_newton_G_cgs = 6.67408e-8), also WoMa's. */
constexpr double newton_G = 6.67408e-11; /* m^3 kg^-1 s^-2 */
constexpr double pi = 3.14159265358979323846;

/* One layer's material along its T-rho relation, in SI.  anchor() fixes the
 * relation's free constant at the layer's outer boundary; the other
 * functions are valid after it. */
class Relation {
 public:
  virtual ~Relation() = default;
  /* The relation through (P, T) at the layer's top; returns the density
   * there.  Throws eoskit::Error naming the layer when the material cannot
   * follow this relation (describe() names it). */
  virtual double anchor(double P, double T) = 0;
  /* P(rho) on the relation. */
  virtual double pressure(double rho) const = 0;
  /* T, u, s at rho on the relation. */
  virtual void state(double rho, double &T, double &u, double &s) const = 0;
  /* The density with pressure(rho) = P nearest `hint` (bracketed from the
   * hint outward, Brent in ln rho); NaN if no density within a factor 1e3
   * of the hint has P.  Overridden where a closed form exists. */
  virtual double density(double P, double hint) const;
  /* SWIFT's MaterialID (0 for analytic test materials). */
  virtual int material_id() const = 0;
  /* "MaterialID 101 (Tillotson granite), T = K rho^2", for messages. */
  virtual std::string describe() const = 0;
};

struct LayerSpec {
  std::shared_ptr<Relation> relation;
  double radius = 0.; /* outer radius (m); 0: unknown */
  double mass = 0.;   /* mass of this layer alone (kg); 0: unknown */
};

struct ProfileSpec {
  std::vector<LayerSpec> layers; /* from the centre outwards, 1 to 3 */
  double surface_pressure = 0.;    /* P_s (Pa), > 0 */
  double surface_temperature = 0.; /* T_s (K), > 0 */
  double mass = 0.;                /* M (kg); 0: unknown */
  double radius = 0.;              /* R (m); 0: unknown */
  double moment_of_inertia = 0.;   /* I / (M R^2); 0: not given */
  double tolerance = 1e-8;         /* per-step error in m / M and ln P */
  /* Each layer's rho(P) is interpolated (monotone cubic in ln rho against
   * ln P) between nodes this far apart in ln rho; 0: the Relation's own
   * root search at every evaluation (slower, for checks). */
  double relation_step = 1e-4;
  int num_points = 2000;           /* rows of the profile over [0, R] */
  /* The integration stops at r_c = centre_fraction R (or a quarter of the
   * innermost given boundary radius, if smaller); inside, the series
   * P = P_c - a r^2 + b r^4 of the innermost layer (errors O(r_c^6)).  A
   * larger r_c keeps the mass the integration leaves at the centre (of the
   * order of tolerance x M) from dominating the gravity there. */
  double centre_fraction = 0.02;
  /* Prefix of messages ("earth_like.yml: Planet"). */
  std::string where = "planet";
};

struct Profile {
  /* Rows from the centre outwards; a layer boundary appears twice (same r,
   * the inner and the outer material). */
  std::vector<double> r, m, rho, P, T, u, s;
  std::vector<int> mat_id, layer; /* layer index from 0 (centre) */
  double mass = 0., radius = 0.;
  std::vector<double> layer_radius, layer_mass; /* outer radius, own mass */
  double P_c = 0., T_c = 0., rho_c = 0.;
  double moment_of_inertia = 0.; /* I / (M R^2) */
  double centre_residual = 0.;   /* mass left at the centre / M */
  /* What was solved ("R given M", ...), and the work it took. */
  std::string solved_for;
  long integrations = 0, steps = 0, rhs_calls = 0;
  double seconds = 0.;
};

/* Solves the planet that `spec` describes.  Exactly one of R, M and the
 * layer boundaries must be unknown (or R_1 and R_2 of three layers given M,
 * R and the moment of inertia).  Throws eoskit::Error (EOS_EINVAL for an
 * over- or under-determined spec, EOS_EDOM when no profile reaches the
 * given masses or radii or a layer order inverts the density, EOS_ENOCONV
 * when root finding fails), naming the layer and the reason. */
Profile make_profile(const ProfileSpec &spec);

/* The layer spec's name in messages: "layer 2 (MaterialID 101 ...)". */
std::string layer_name(const ProfileSpec &spec, size_t layer);

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_PROFILE_HPP */
