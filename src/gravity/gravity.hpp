/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit gravity: softened Newtonian self-gravity by a Barnes-Hut octree
 * with quadrupole moments, O(N log N), OpenMP over leaf groups.
 *
 * Softening is SWIFT's Wendland-C2 kernel with support H = 3 epsilon
 * (epsilon the Plummer-equivalent softening length, SWIFT's
 * Gravity:max_physical_baryon_softening): for r >= H the pair interaction
 * is exactly Newtonian; for r < H, with u = r / H,
 *   phi(r) = G m W_phi(u) / H,  W_phi(u) = 3u^7 - 15u^6 + 28u^5 - 21u^4 + 7u^2 - 3,
 *   a(r)   = -G m r_vec W_a(u) / H^3,  W_a(u) = 21u^5 - 90u^4 + 140u^3 - 84u^2 + 14.
 *
 * A tree node is used through its multipole (monopole + traceless
 * quadrupole about its centre of mass) when, seen from the group of
 * particles it acts on, it subtends less than the opening angle theta:
 *   size(node) < theta (d - r_group),   d - r_group - r_node > H,
 * where d is the distance from the node's centre of mass to the group's
 * centre, r_group the group's radius and r_node the node's extent about its
 * centre of mass; the second condition keeps softened pairs out of the
 * expansion.  Otherwise the node is opened, down to direct pair sums. */
#ifndef EOSKIT_GRAVITY_GRAVITY_HPP
#define EOSKIT_GRAVITY_GRAVITY_HPP

#include <array>
#include <cstddef>
#include <vector>

namespace eoskit::gravity {

using Vec3 = std::array<double, 3>;

/* Softening kernel support H of a Plummer-equivalent softening epsilon. */
constexpr double kernel_support_per_plummer_epsilon = 3.;

struct Settings {
  double G = 0;       /* gravitational constant, internal units */
  double theta = 0.5; /* opening angle (SWIFT's Gravity:theta_cr) */
  double epsilon = 0; /* Plummer-equivalent softening, internal length units (> 0) */
  int leaf_size = 12; /* particles per leaf (the tree's bucket size) */
};

struct Result {
  std::vector<Vec3> a;      /* acceleration of every particle */
  std::vector<double> phi;  /* specific potential of every particle (self excluded) */
  long multipole_interactions = 0, pair_interactions = 0;
};

/* Accelerations and potentials of particles at x with masses m (x.size() ==
 * m.size()).  Throws eoskit::Error (EOS_EINVAL) for settings out of range
 * (G <= 0, epsilon <= 0, theta outside (0, 1)) and (EOS_EDOM) for a
 * non-finite position or mass, naming the particle index. */
Result accelerations(const std::vector<Vec3> &x, const std::vector<double> &m,
                     const Settings &settings);

/* The same by direct summation over all pairs, O(N^2): the reference of the
 * tests and benchmarks.  With `targets`, only those particles' entries are
 * computed (O(N) each; the others stay 0). */
Result accelerations_direct(const std::vector<Vec3> &x, const std::vector<double> &m,
                            const Settings &settings, const std::vector<int> &targets = {});

/* The softened potential energy (1/2) sum_i m_i phi_i of a Result. */
double potential_energy(const std::vector<double> &m, const Result &r);

/* SWIFT's gravity time-step criterion, dt = sqrt(2 eta epsilon / |a|)
 * (Gravity:eta), for one particle; +inf for a = 0. */
double timestep(const Vec3 &a, double eta, double epsilon);

}  // namespace eoskit::gravity

#endif /* EOSKIT_GRAVITY_GRAVITY_HPP */
