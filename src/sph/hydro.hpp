/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: SWIFT's planetary ("Minimal", density-energy) SPH scheme.
 *
 * density(): rho_i = sum_j m_j W(r_ij, h_i), with h_i solved per particle to
 * h = eta (m_i / rho_i)^(1/d) (Newton iteration, bisection fallback, bounded
 * iterations, h limited to [h_min, h_max]); grad-h term
 * f_i = 1 / (1 + h_i / (d rho_i) d rho_i / d h_i); velocity divergence and curl.
 * equation_of_state(): P and c_s of every particle from the configured EoS
 * for its MaterialID.  forces(): the grad-h equation of motion and du/dt of
 * Price (2012), eqs. 43-45, with Monaghan viscosity and the Balsara switch
 * as in SWIFT's hydro/Planetary: v_sig = c_i + c_j - beta mu_ij (beta = 4),
 * Pi_ij = -(1/4) v_sig mu_ij (B_i + B_j) / rho_ij, convolved with
 * (f_i grad W_i + f_j grad W_j) / 2 (SWIFT's f_ij, which is 1 / Omega_i
 * for equal masses).  Every loop over particles is OpenMP-parallel (schedule
 * dynamic); each particle accumulates only its own sums, so results do not
 * depend on the thread count or the schedule. */
#ifndef EOSKIT_SPH_HYDRO_HPP
#define EOSKIT_SPH_HYDRO_HPP

#include <atomic>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kernel.hpp"
#include "neighbours.hpp"

namespace eoskit::sph {

/* Below this much work the OpenMP loops run on one thread: forking a team
 * costs more than the work.  Work is counted in neighbour interactions
 * (particles x mean neighbours), because a 1D particle has ~4 neighbours
 * and a 3D one ~60-100: counting particles, 3,600 1D particles ran 15x
 * slower on two busy threads than on one.  Plain O(N) loops count 16 per
 * particle (use_threads_for_particles).  A variable so that tests can force
 * threads. */
inline double omp_min_work = 1e5;
inline bool use_threads_for(double work) { return work >= omp_min_work; }
inline bool use_threads_for_particles(size_t N) { return use_threads_for(16. * (double)N); }

/* A particle whose h exceeds this times the median h is "long" in the force
 * search (see Hydro::reach_).  3: both sides of a Sod tube (h ratio 2) are
 * short.  A variable so that tests can turn the split off (infinity). */
inline double long_h_ratio = 3.;

struct SphSettings {
  KernelType kernel = KernelType::wendland_c2;
  double eta = 1.2348;          /* SPH:resolution_eta */
  double cfl = 0.1;             /* SPH:CFL_condition */
  double h_tolerance = 1e-4;    /* SPH:h_tolerance */
  double h_max = std::numeric_limits<double>::infinity(); /* SPH:h_max */
  double h_min = 0.;            /* absolute; from SPH:h_min_ratio */
  double alpha = 1.5;           /* SPH:viscosity_alpha */
  double beta = 4.;             /* v_sig = c_i + c_j - beta mu_ij (SPH:viscosity_beta;
                                   SWIFT's planetary scheme compiles in 4) */
  bool visc_grad_h = true;      /* the viscous term's kernel gradients carry f_i, f_j
                                   (SPH:viscosity_grad_h; SWIFT's planetary scheme) */
  int max_h_iterations = 50;    /* SPH:max_ghost_iterations */
};

/* Per-particle quantities of the scheme, indexed like the particles. */
struct HydroFields {
  std::vector<double> rho, rho_dh, f, div_v, curl_v; /* density loop */
  std::vector<double> P, c, balsara;                  /* equation of state */
  std::vector<Vec3> a;                                /* forces */
  std::vector<double> du_dt, h_dt, v_sig;
  std::vector<int> num_ngb; /* neighbours within H_i (excluding i) */
  void resize(size_t n);
};

class Hydro {
 public:
  Hydro(const SphSettings &settings, const Domain &domain);

  const SphSettings &settings() const { return s_; }
  const Kernel &kernel() const { return kernel_; }
  const Domain &domain() const { return domain_; }
  const CellGrid &grid() const { return grid_; }

  /* Rebuilds the grid and solves h (in place: the given h is the first
   * guess) and rho for every particle.  Throws eoskit::Error naming the
   * particle if the iteration fails or h exceeds half a periodic box. */
  void density(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
               const std::vector<double> &m, std::vector<double> &h,
               const std::vector<long long> &id, HydroFields &out);

  /* P and c_s of every particle from (rho, u, mat_id) through the
   * configured EoS, plus the Balsara factor.  Returns the wall time of the
   * EoS loop in seconds. */
  double equation_of_state(const std::vector<double> &u, const std::vector<int> &mat_id,
                           const std::vector<double> &h, HydroFields &out) const;

  /* Accelerations, du/dt, dh/dt and signal velocities (after density() and
   * equation_of_state() at the same positions). */
  void forces(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
              const std::vector<double> &m, const std::vector<double> &h,
              HydroFields &out) const;

  /* The CFL time step 2 CFL kernel_gamma h_i / v_sig_i, minimised over the
   * particles; `which` receives the limiting particle. */
  double timestep(const std::vector<double> &h, const HydroFields &f, size_t *which) const;

  /* Particles of the last density() that are long (see reach_). */
  size_t num_long() const { return long_.size(); }

  /* Statistics of the last density(): mean and maximum h iterations. */
  double mean_h_iterations() const { return mean_iter_; }
  int max_h_iterations_used() const { return max_iter_; }

  /* Whether loops over N particles use the OpenMP threads: the work is
   * N times the last density()'s mean neighbour count (before the first,
   * the count that eta gives). */
  bool use_threads(size_t N) const;

 private:
  /* What a neighbour contributes to the force sums, in grid entry order. */
  struct ForceSource {
    Vec3 v;
    double inv_H, inv_h_d1, H2; /* 1/H, 1/h^(d+1), H^2 (H = kernel_gamma h) */
    double m, c, rho, balsara, pfr2, m_over_rho; /* pfr2 = P f / rho^2 */
    double fv; /* f in the viscous term (1 without SPH:viscosity_grad_h) */
  };
  template <class K>
  void density_impl(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                    const std::vector<double> &m, std::vector<double> &h,
                    const std::vector<long long> &id, HydroFields &out);
  template <class K>
  void forces_impl(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                   const std::vector<double> &m, const std::vector<double> &h,
                   HydroFields &out) const;

  /* After the density loop: sorts long_ and grids the long particles. */
  void build_long_grid(const std::vector<Vec3> &x, const std::vector<double> &h);
  /* The force pairs of entry k whose partner is long: the normal
   * candidates (long ones dropped) within `radius`, then the long ones
   * within reach_long_[k], translated to grid_ entries. */
  void collect_force_candidates(size_t k, const Vec3 &xk, double radius,
                                NeighbourList &list) const;

  SphSettings s_;
  Domain domain_;
  Kernel kernel_;
  CellGrid grid_;
  double half_box_min_ = std::numeric_limits<double>::infinity();
  /* Force search radius of each entry: max(H_i, H_j over every short j
   * that has i within H_j).  A "long" particle (h > long_h_ratio times the
   * median h) does not widen it: the long ones sit in their own grid, and
   * reach_long_ is the radius searched there (0: no long j reaches i).
   * Otherwise one ejected particle at h_max would make every particle it
   * touches search its whole support. */
  std::unique_ptr<std::atomic<double>[]> reach_, reach_long_;
  size_t reach_size_ = 0;
  std::vector<size_t> long_;           /* grid_ entries of the long ones, sorted */
  std::vector<unsigned char> is_long_; /* per grid_ entry (when long_ is not empty) */
  CellGrid long_grid_;
  std::vector<size_t> long_entry_;     /* long_grid_ entry -> grid_ entry */
  std::vector<double> sorted_m_; /* masses and velocities in entry order */
  std::vector<Vec3> sorted_v_;
  mutable std::vector<ForceSource> sources_;
  double mean_iter_ = 0., mean_ngb_ = 0.;
  int max_iter_ = 0;
};

/* h^d and h^(d+1) for the kernel's dimension. */
inline double pow_dim(double h, int d) { return d == 1 ? h : d == 2 ? h * h : h * h * h; }

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_HYDRO_HPP */
