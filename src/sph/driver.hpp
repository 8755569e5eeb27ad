/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: the time integration loop.
 *
 * Kick-drift-kick leapfrog with one global time step: dt = min over the
 * particles of 2 CFL kernel_gamma h_i / v_sig_i (SWIFT's CFL condition),
 * limited to dt_max and shortened to land on snapshot times and t_end; a CFL
 * step below dt_min stops the run naming the particle and what sets its
 * signal velocity (SWIFT stops too).  Before the run, dt_min, dt_max and the
 * snapshot times are checked against the resolution of t (doubles near
 * |t|), so that t always advances and the first snapshot is found directly.
 * Internal energies may not drop by more than a factor 2 in one kick
 * (SWIFT's rule).  The state (rho, u, P, c, h, x, v) of every particle is
 * checked before the first density, after every drift and after every step: a
 * NaN or infinity stops the run with an eoskit::Error naming the step, the
 * particle (index, ID, MaterialID) and its state.
 *
 * Self-gravity (when RunConfig::gravity.enabled; 3D, non-periodic): the
 * octree acceleration of src/gravity is added to the hydro acceleration in
 * the same kicks, and the step is also limited by SWIFT's gravity criterion
 * dt <= sqrt(2 eta epsilon / |a_grav|) of every particle. */
#ifndef EOSKIT_SPH_DRIVER_HPP
#define EOSKIT_SPH_DRIVER_HPP

#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "eos/parameters.hpp"
#include "eos/table_flags.hpp"
#include "eos/units.hpp"
#include "hydro.hpp"
#include "io/particles.hpp"
#include "restart.hpp"
#include "statistics.hpp"

namespace eoskit::sph {

/* SWIFT's Gravity: section. */
struct GravityConfig {
  bool enabled = false;  /* the section is present */
  double G = 0.;         /* Newton's G in internal units */
  double eta = 0.025;    /* Gravity:eta */
  double theta = 0.5;    /* Gravity:theta_cr */
  double epsilon = 0.;   /* Gravity:max_physical_baryon_softening (Plummer-equivalent) */
};

/* Reads Gravity: (absent: gravity off).  eta, MAC, theta_cr and
 * max_physical_baryon_softening are required (SWIFT's keys); MAC "adaptive"
 * or "gadget" is accepted with a warning (eoskit's tree uses the geometric
 * criterion with theta_cr), and comoving_* keys are ignored with a warning
 * (no cosmology).  Warnings are appended to `warnings`. */
GravityConfig gravity_from_parameters(const Parameters &params, const UnitSystem &units,
                                      std::vector<std::string> &warnings);

struct RunConfig {
  SphSettings sph;
  GravityConfig gravity;
  double h_min_ratio = 0.;   /* SPH:h_min_ratio: h_min = ratio x smallest initial h */
  double time_begin = 0.;    /* TimeIntegration:time_begin */
  double time_end = 0.;      /* TimeIntegration:time_end */
  double dt_min = 0.;        /* TimeIntegration:dt_min (0: 1e-10 of the run, at least the
                                resolution of t) */
  double dt_max = 0.;        /* TimeIntegration:dt_max (0: the whole run) */
  bool write_snapshots = true;
  std::string snapshot_basename = "snapshot"; /* Snapshots:basename */
  std::string snapshot_dir = ".";             /* output folder / Snapshots:subdir */
  double snapshot_first = 0.;                 /* Snapshots:time_first */
  double snapshot_delta = 0.;                 /* Snapshots:delta_time (0: the whole run) */
  bool quiet = false;                         /* no progress lines */
  double progress_interval = 1.;              /* seconds between progress lines */
  long max_steps = 0;                         /* 0: unlimited */
  StatisticsConfig statistics;                /* Statistics: */
  std::string output_dir = ".";               /* the statistics file's folder */
  UnitSystem units;                           /* for the statistics file's header */
  RestartConfig restart;                      /* Restarts: (checkpoints below output_dir) */
  std::string resume_from;                    /* a checkpoint to continue ("": a new run) */
};

/* Reads SPH:, TimeIntegration: and Snapshots: (keys absent from the file keep
 * the values already in `defaults`; a present but invalid key is an error). */
RunConfig run_config_from_parameters(const Parameters &params, RunConfig defaults);

/* The keys run_config_from_parameters reads, by section (SPH,
 * TimeIntegration, Snapshots). */
const std::vector<std::pair<std::string, std::vector<std::string>>> &run_config_keys();

/* SPH:kernel ("wendland_C2" or "cubic_spline"). */
KernelType kernel_from_parameters(const Parameters &params, KernelType fallback);

struct RunSummary {
  long steps = 0;
  size_t particles = 0;
  double time_end = 0.;
  double wall_seconds = 0.;        /* the integration loop (incl. first force) */
  double updates_per_second = 0.;  /* particles x force evaluations / wall */
  double energy_begin = 0., energy_end = 0.;
  double energy_error = 0.;        /* |E_end - E_begin| / |E_begin| (kinetic + internal
                                      + potential with gravity) */
  bool gravity = false;
  double eos_seconds = 0.;         /* P, c_s evaluation inside the steps */
  double eos_fraction = 0.;        /* eos_seconds / wall_seconds */
  double snapshot_seconds = 0.;
  int snapshots_written = 0;
  double mean_neighbours = 0.;
  double mean_h_iterations = 0.;
  int threads = 1;
  long resumed_at_step = -1;       /* the checkpoint's step (-1: a new run) */
  int checkpoints_written = 0;
  bool stopped = false;            /* ended by the stop file */
  /* Particle states outside their materials' tables, counted at every
   * snapshot and at the end (flag_out_of_table). */
  OutOfTableCounts out_of_table;
};

/* Called with the path and the particles (P, s, T, rho, h filled) for each
 * snapshot; the default writes an HDF5 snapshot with io::write_snapshot. */
using SnapshotWriter = std::function<void(const std::string &path, const io::ParticleSet &,
                                          const io::SimHeader &)>;

/* The out-of-table flags of every particle at density rho[i]
 * (gas_out_of_table_from_internal_energy) into p.table_flags, each state
 * counted into counts. */
void flag_out_of_table(io::ParticleSet &p, const std::vector<double> &rho,
                       OutOfTableCounts &counts);

/* Runs the particles from config.time_begin to config.time_end (or, with
 * config.resume_from, from the checkpoint's state: the particles given must
 * be the run's initial conditions, for its particle count and h_min).
 * Checkpoints (config.restart) are written after a step every delta_steps
 * steps or delta_hours of wall time; a file `stop` in the restart folder,
 * looked for every stop_steps steps, writes one and ends the run.  On return
 * the particles hold the final state (x, v, u, h, rho; P, s, T).  Progress
 * lines go to `progress` (unless quiet). */
RunSummary run(io::ParticleSet &particles, io::SimHeader &header, const RunConfig &config,
               std::ostream &progress, const SnapshotWriter &writer);

/* Total kinetic + internal energy. */
double total_energy(const io::ParticleSet &p);

/* Throws eoskit::Error (EOS_EDOM) naming the first particle with a NaN or
 * infinite rho, u, P, c_s, h, x or v.  `where` says when ("step 12, t = 0.1").
 * Fields not computed yet (f empty, before the first density) are skipped. */
void check_finite(const io::ParticleSet &p, const HydroFields &f, const std::string &where);

/* Prints the summary block. */
void print_summary(std::ostream &out, const RunSummary &s);

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_DRIVER_HPP */
