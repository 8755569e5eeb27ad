/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: equal-mass SPH particles that follow a profile.
 *
 * Nested spherical shells, one particle spacing d = (m / rho)^(1/3) thick:
 * with xi(r) = integral of (rho / m)^(1/3) dr (spacings from the centre),
 * each layer is cut into K = round(xi_top - xi_bottom) shells of equal
 * width in xi; each shell holds the whole number of particles of its mass
 * (rounding carried over, so that every layer holds round(its mass / m)
 * particles and the total is exactly N, all of mass M / N).  A shell's
 * particles sit at its mass-median radius on a spherical Fibonacci lattice
 * (z_i = 1 - (2 i + 1) / n, phi_i = i pi (3 - sqrt 5)), randomly rotated;
 * the central ball of ~4 particles is a tetrahedron.  rho, u, T, s, P come
 * from the profile at that radius, the MaterialID from the layer, and
 * h = eta (m / rho)^(1/3).  Placement is O(N).  See doc/planets.md for the
 * SPH density error against the profile and the comparison with SEAGen. */
#ifndef EOSKIT_PLANET_PARTICLES_HPP
#define EOSKIT_PLANET_PARTICLES_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planet/profile.hpp"

namespace eoskit::planet {

/* A profile as a function of r (rows as make_profile() writes them). */
class ProfileInterpolator {
 public:
  explicit ProfileInterpolator(const Profile &p);
  /* The layer at radius r (the outer one at a boundary). */
  size_t layer_at(double r) const;
  /* m(r) within layer k: cubic Hermite with dm/dr = 4 pi r^2 rho. */
  double mass(size_t k, double r) const;
  /* r(m) within layer k (inverse of mass()). */
  double radius(size_t k, double m) const;
  /* Linear interpolation of a row field within layer k. */
  double value(size_t k, const std::vector<double> &field, double r) const;
  const Profile &profile() const { return p_; }
  /* Rows [first, last] of layer k. */
  size_t first(size_t k) const { return first_[k]; }
  size_t last(size_t k) const { return last_[k]; }
  size_t num_layers() const { return first_.size(); }

 private:
  size_t segment(size_t k, double r) const;
  const Profile &p_;
  std::vector<size_t> first_, last_;
};

struct ParticleOptions {
  size_t number = 0;
  std::uint64_t seed = 1;
  double eta = 1.2348; /* SPH:resolution_eta: h = eta (m / rho)^(1/3) */
};

/* SI; positions centred on the planet's centre. */
struct Particles {
  std::vector<std::array<double, 3>> x, v;
  std::vector<double> m, h, rho, u, P, T, s;
  std::vector<int> mat_id, layer;
  size_t num_shells = 0;
  double seconds = 0.;
  size_t size() const { return m.size(); }
};

/* Places options.number particles.  Throws EOS_EINVAL when a layer holds
 * less than one particle mass. */
Particles place_particles(const Profile &profile, const ParticleOptions &options);

/* The SPH density of particles against the profile, by layer:
 * |rho_SPH / rho_profile - 1| (median, 95th percentile), for all particles
 * and for those whose kernel support H = kernel_gamma h reaches no layer
 * boundary and not the surface ("interior"); rho_SPH from the SPH driver's
 * density loop (sph::Hydro, its default kernel and the given eta). */
struct DensityError {
  size_t layer = 0;
  int mat_id = 0;
  size_t count = 0, interior_count = 0;
  double median = 0., p95 = 0., interior_median = 0., interior_p95 = 0.;
  double interior_bias = 0.; /* median of rho_SPH / rho_profile - 1 (signed) */
};
std::vector<DensityError> density_error(const Profile &profile,
                                        const std::vector<std::array<double, 3>> &x,
                                        const std::vector<double> &m, std::vector<double> h,
                                        double eta, double *seconds = nullptr);

/* The sound-crossing time t_sc = integral from 0 to R of dr / c_s(r), c_s from
 * the EoS at each row's (rho, u, MaterialID) (trapezoids over the rows; the
 * EoS must be initialised).  Settling runs are measured in it. */
double sound_crossing_time(const Profile &profile);

/* A particle set against the profile it was made from (SI): r_i = |x_i -
 * x_cm|, and for the particles with r_i < R - h_i (the outer smoothing
 * length excluded) |rho_i / rho_profile(r_i) - 1|, rho_profile taken in the
 * layer of the particle's MaterialID (r clamped into that layer, so that a
 * particle across a boundary is compared with its own material); and the
 * rms speed about the centre-of-mass velocity against the escape speed
 * v_esc = sqrt(2 G M / R). */
struct RadialMatch {
  size_t count = 0;               /* particles compared */
  double median = 0., p95 = 0.;   /* of |rho_i / rho_profile - 1| */
  double bias = 0.;               /* median of rho_i / rho_profile - 1 (signed) */
  double rms_speed = 0., v_esc = 0.;
};
RadialMatch radial_match(const Profile &profile, const std::vector<std::array<double, 3>> &x,
                         const std::vector<std::array<double, 3>> &v,
                         const std::vector<double> &m, const std::vector<double> &rho,
                         const std::vector<double> &h, const std::vector<int> &mat_id);

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_PARTICLES_HPP */
