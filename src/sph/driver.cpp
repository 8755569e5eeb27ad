/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: the time integration loop (see driver.hpp). */
#include "driver.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <omp.h>

#include "eos/error.hpp"
#include "eos/functions.hpp"
#include "gravity/gravity.hpp"
#include "io/hdf5_schema.hpp"

namespace eoskit::sph {

KernelType kernel_from_parameters(const Parameters &params, KernelType fallback) {
  const char *key = "SPH:kernel";
  if (!params.has(key)) return fallback;
  std::string name = params.get_string(key, "wendland_C2 or cubic_spline");
  std::string low = name;
  for (char &ch : low) ch = (char)std::tolower((unsigned char)ch);
  if (low == "wendland_c2") return KernelType::wendland_c2;
  if (low == "cubic_spline") return KernelType::cubic_spline;
  params.invalid(key, "unknown kernel", "wendland_C2 or cubic_spline");
}

const std::vector<std::pair<std::string, std::vector<std::string>>> &run_config_keys() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> keys = {
      {"SPH",
       {"kernel", "resolution_eta", "CFL_condition", "h_tolerance", "h_max", "h_min_ratio",
        "viscosity_alpha", "viscosity_beta", "viscosity_grad_h", "max_ghost_iterations"}},
      {"TimeIntegration", {"time_begin", "time_end", "dt_min", "dt_max"}},
      {"Snapshots", {"basename", "time_first", "delta_time", "subdir"}},
      {"Statistics", {"delta_time", "time_first", "energy_file_name"}},
      {"Restarts",
       {"enable", "delta_hours", "delta_steps", "subdir", "basename", "stop_steps", "onexit"}},
      {"Gravity",
       {"eta", "MAC", "theta_cr", "max_physical_baryon_softening", "epsilon_fmm",
        "comoving_baryon_softening", "comoving_DM_softening", "max_physical_DM_softening"}}};
  return keys;
}

GravityConfig gravity_from_parameters(const Parameters &params, const UnitSystem &units,
                                      std::vector<std::string> &warnings) {
  GravityConfig g;
  if (!params.has_section("Gravity")) return g;
  g.enabled = true;
  g.G = units.newton_G();
  g.eta = params.get_positive("Gravity:eta", "a positive number (SWIFT's 0.025)");
  const std::string mac =
      params.get_string("Gravity:MAC", "geometric, adaptive or gadget");
  if (mac == "adaptive" || mac == "gadget")
    warnings.push_back(params.where("Gravity:MAC") +
                       ": eoskit's tree uses the geometric criterion with Gravity:theta_cr "
                       "(Gravity:epsilon_fmm is not used)");
  else if (mac != "geometric")
    params.invalid("Gravity:MAC", "unknown criterion", "geometric, adaptive or gadget");
  g.theta = params.get_double("Gravity:theta_cr", "an opening angle in (0, 1)");
  if (!(g.theta > 0. && g.theta < 1.))
    params.invalid("Gravity:theta_cr", "out of range", "an opening angle in (0, 1)");
  for (const char *key : {"Gravity:comoving_baryon_softening", "Gravity:comoving_DM_softening",
                          "Gravity:max_physical_DM_softening"})
    if (params.has(key))
      warnings.push_back(params.where(key) +
                         ": ignored (no cosmology and no dark matter in eoskit sph; the "
                         "softening is Gravity:max_physical_baryon_softening)");
  g.epsilon = params.get_positive("Gravity:max_physical_baryon_softening",
                                  "a positive softening length in internal units");
  return g;
}

RunConfig run_config_from_parameters(const Parameters &params, RunConfig c) {
  SphSettings &s = c.sph;
  s.kernel = kernel_from_parameters(params, s.kernel);
  s.eta = params.get_positive("SPH:resolution_eta", s.eta, "a positive number");
  s.cfl = params.get_positive("SPH:CFL_condition", s.cfl, "a positive number");
  s.h_tolerance = params.get_positive("SPH:h_tolerance", s.h_tolerance, "a positive number");
  s.h_max = params.get_positive("SPH:h_max", s.h_max,
                                "a positive length in internal units");
  c.h_min_ratio = params.get_double("SPH:h_min_ratio", c.h_min_ratio,
                                    "a number in [0, 1)");
  if (!(c.h_min_ratio >= 0. && c.h_min_ratio < 1.))
    params.invalid("SPH:h_min_ratio", "out of range", "a number in [0, 1)");
  s.alpha = params.get_double("SPH:viscosity_alpha", s.alpha, "a number >= 0");
  if (!(s.alpha >= 0.) || !std::isfinite(s.alpha))
    params.invalid("SPH:viscosity_alpha", "out of range", "a number >= 0");
  /* eoskit's keys (SWIFT compiles these in): SWIFT's values by default. */
  s.beta = params.get_double("SPH:viscosity_beta", s.beta, "a number >= 0");
  if (!(s.beta >= 0.) || !std::isfinite(s.beta))
    params.invalid("SPH:viscosity_beta", "out of range", "a number >= 0");
  s.visc_grad_h = params.get_flag("SPH:viscosity_grad_h", s.visc_grad_h);
  const long it = params.get_int("SPH:max_ghost_iterations", s.max_h_iterations,
                                 "an integer >= 1");
  if (it < 1 || it > 100000)
    params.invalid("SPH:max_ghost_iterations", "out of range", "an integer in [1, 100000]");
  s.max_h_iterations = (int)it;

  c.time_begin = params.get_double("TimeIntegration:time_begin", c.time_begin,
                                   "a time in internal units");
  /* Required unless the scene supplies a default. */
  if (params.has("TimeIntegration:time_end") || !(c.time_end > 0.))
    c.time_end = params.get_double("TimeIntegration:time_end", "a time in internal units");
  if (!(c.time_end > c.time_begin))
    params.invalid("TimeIntegration:time_end", "not after TimeIntegration:time_begin",
                   "time_end > time_begin");
  /* Absent: 0, and run() takes 1e-10 of the run (at least the resolution
   * of t) and the whole run. */
  c.dt_min = params.get_positive("TimeIntegration:dt_min", c.dt_min,
                                 "a positive time in internal units");
  c.dt_max = params.get_positive("TimeIntegration:dt_max", c.dt_max,
                                 "a positive time in internal units");
  if (c.dt_min > 0. && c.dt_max > 0. && c.dt_min > c.dt_max)
    params.invalid("TimeIntegration:dt_min", "larger than TimeIntegration:dt_max",
                   "dt_min <= dt_max");

  c.snapshot_basename =
      params.get_string("Snapshots:basename", c.snapshot_basename, "a file name prefix");
  if (c.snapshot_basename.empty())
    params.invalid("Snapshots:basename", "empty", "a file name prefix");
  c.snapshot_first =
      params.get_double("Snapshots:time_first", c.time_begin, "a time in internal units");
  c.snapshot_delta = params.get_positive(
      "Snapshots:delta_time", c.snapshot_delta > 0. ? c.snapshot_delta : c.time_end - c.time_begin,
      "a positive time in internal units");
  if (params.has("Snapshots:subdir")) {
    const std::string sub = params.get_string("Snapshots:subdir", "a folder name");
    c.snapshot_dir = (std::filesystem::path(c.snapshot_dir) / sub).string();
  }
  return c;
}

double total_energy(const io::ParticleSet &p) {
  double e = 0.;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto &v = p.v[i];
    e += p.m[i] * (0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + p.u[i]);
  }
  return e;
}

void check_finite(const io::ParticleSet &p, const HydroFields &f, const std::string &where) {
  const size_t N = p.size();
  /* Before the first density() the fields are empty: check the particles only. */
  const bool fields = f.rho.size() == N && f.P.size() == N && f.c.size() == N;
  const double nan = std::nan("");
  size_t bad = (size_t)-1;
#pragma omp parallel for schedule(static) reduction(min : bad) if (use_threads_for_particles(N))
  for (size_t i = 0; i < N; ++i) {
    const double vals[] = {fields ? f.rho[i] : 0., p.u[i],    fields ? f.P[i] : 0.,
                           fields ? f.c[i] : 0.,   p.h[i],    p.x[i][0],
                           p.x[i][1],              p.x[i][2], p.v[i][0],
                           p.v[i][1],              p.v[i][2]};
    for (double x : vals)
      if (!std::isfinite(x)) {
        bad = std::min(bad, i);
        break;
      }
  }
  if (bad == (size_t)-1) return;
  const size_t i = bad;
  std::ostringstream msg;
  msg << std::setprecision(9) << "sph: " << where << ": particle " << i << " (ID " << p.id[i]
      << ", MaterialID " << p.mat_id[i] << ") has a non-finite state: rho = "
      << (fields ? f.rho[i] : nan) << ", u = " << p.u[i] << ", P = " << (fields ? f.P[i] : nan)
      << ", c_s = " << (fields ? f.c[i] : nan) << ", h = " << p.h[i] << ", x = (" << p.x[i][0]
      << ", " << p.x[i][1] << ", " << p.x[i][2] << "), v = (" << p.v[i][0] << ", "
      << p.v[i][1] << ", " << p.v[i][2] << "), m = " << p.m[i] << " (internal units"
      << (fields ? "" : "; rho, P, c_s not computed yet") << ")";
  throw Error(EOS_EDOM, msg.str());
}

namespace {

void check_sizes(const io::ParticleSet &p) {
  const size_t N = p.size();
  auto bad = [&](const char *what, size_t n) {
    if (n != N) {
      std::ostringstream msg;
      msg << "sph: the particle set has " << N << " positions but " << n << " " << what;
      throw Error(EOS_EINVAL, msg.str());
    }
  };
  bad("velocities", p.v.size());
  bad("masses", p.m.size());
  bad("smoothing lengths", p.h.size());
  bad("internal energies", p.u.size());
  bad("IDs", p.id.size());
  bad("MaterialIDs", p.mat_id.size());
}

std::string format_seconds(double s) {
  char buf[64];
  if (s < 60.)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600.)
    std::snprintf(buf, sizeof buf, "%d min %02d s", (int)(s / 60.), (int)std::fmod(s, 60.));
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", (int)(s / 3600.),
                  (int)std::fmod(s / 60., 60.));
  return buf;
}

/* The spacing of doubles at |t|: a step shorter than half of it leaves t
 * unchanged. */
double time_resolution(double t) {
  const double a = std::fabs(t);
  return std::nextafter(a, INFINITY) - a;
}

std::string g9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/* |v| without overflow (a velocity of 1e300 is a case to report). */
double speed(const Vec3 &v) { return std::hypot(v[0], v[1], v[2]); }

/* The time step limits and the snapshot times of a run, checked once so
 * that the loop can neither stall nor skip forever. */
struct Schedule {
  double dt_min, dt_max;
  double t_eps;             /* times closer than this are the same time */
  bool snapshots;
  double first, delta;      /* snapshot k at first + k delta */
  long long index = 0;      /* the next snapshot */

  explicit Schedule(const RunConfig &c) {
    if (!(c.time_end > c.time_begin))
      throw Error(EOS_EINVAL, "sph: time_end must be after time_begin");
    const double span = c.time_end - c.time_begin;
    const double T = std::max(std::fabs(c.time_begin), std::fabs(c.time_end));
    const double res = time_resolution(T);
    auto below_resolution = [&](const char *key, double v) {
      throw Error(EOS_EINVAL, std::string("sph: TimeIntegration:") + key + " = " + g9(v) +
                                  " is below the resolution of t near " + g9(T) + " (" +
                                  g9(res) + " in double precision): t + " + key +
                                  " would equal t and the run could not advance (shift "
                                  "time_begin and time_end towards 0, or raise " + key + ")");
    };
    if (!(span >= 16. * res))
      throw Error(EOS_EINVAL, "sph: TimeIntegration: time_end - time_begin = " + g9(span) +
                                  " spans fewer than 16 distinct times near t = " + g9(T) +
                                  " (resolution " + g9(res) + ")");
    dt_max = c.dt_max > 0. ? c.dt_max : span;
    if (dt_max < res) below_resolution("dt_max", dt_max);
    dt_min = c.dt_min > 0. ? c.dt_min : std::max(1e-10 * span, res);
    if (dt_min < res) below_resolution("dt_min", dt_min);
    if (dt_min > dt_max)
      throw Error(EOS_EINVAL, "sph: TimeIntegration:dt_min = " + g9(dt_min) +
                                  " is larger than dt_max = " + g9(dt_max));
    t_eps = std::max(1e-12 * std::max(span, std::fabs(c.time_end)), 4. * res);

    snapshots = c.write_snapshots;
    first = c.snapshot_first;
    delta = c.snapshot_delta > 0. ? c.snapshot_delta : span;
    if (!snapshots) return;
    if (!std::isfinite(first) || !(delta > 0.) || !std::isfinite(delta))
      throw Error(EOS_EINVAL, "sph: Snapshots: time_first = " + g9(first) + ", delta_time = " +
                                  g9(delta) + " (expected finite times, delta_time > 0)");
    if (delta < dt_min)
      throw Error(EOS_EINVAL, "sph: Snapshots:delta_time = " + g9(delta) +
                                  " is below TimeIntegration:dt_min = " + g9(dt_min) +
                                  ": every step would have to be shorter than dt_min to land "
                                  "on the snapshot times (expected delta_time >= dt_min)");
    const double count = (c.time_end - first) / delta;
    if (count > 4503599627370496.) /* 2^52: the times first + k delta stay distinct */
      throw Error(EOS_EINVAL, "sph: Snapshots: time_first = " + g9(first) + " and delta_time = " +
                                  g9(delta) + " give " + g9(count) +
                                  " snapshot times before time_end (expected at most 2^52)");
    const double in_run = (c.time_end - std::max(first, c.time_begin)) / delta;
    if (in_run > 1e6)
      throw Error(EOS_EINVAL, "sph: Snapshots:delta_time = " + g9(delta) + " would write " +
                                  g9(std::floor(in_run) + 1) +
                                  " snapshots (expected at most a million: raise delta_time)");
    /* The first snapshot at or after time_begin, directly (not by stepping
     * through the earlier ones), then settled against rounding. */
    const double t = c.time_begin;
    index = count > 0. ? (long long)std::max(0., std::ceil((t - t_eps - first) / delta)) : 0;
    while (time(index) < t - t_eps) ++index;
    while (index > 0 && time(index - 1) >= t - t_eps) --index;
  }

  double time(long long k) const { return first + (double)k * delta; }
  /* The next snapshot time (INFINITY when none is left before t_end). */
  double next(double t_end) const {
    if (!snapshots) return INFINITY;
    const double ts = time(index);
    return ts <= t_end + t_eps ? ts : INFINITY;
  }
};

/* One run of run(): the particles, the scheme and the clock, with the step
 * split into its phases. */
class Run {
 public:
  Run(io::ParticleSet &p, io::SimHeader &header, const RunConfig &config,
      std::ostream &progress, const SnapshotWriter &writer)
      : p_(p), header_(header), c_(config), progress_(progress), writer_(writer),
        N_(check_input(p, header)), sched_(config), domain_(make_domain(header)),
        hydro_(settings(config, p), domain_), v_pred_(N_), u_pred_(N_),
        gravity_(gravity_settings(config.gravity, domain_)) {
    for (Vec3 &x : p_.x) wrap(x);
    sum_.particles = N_;
    sum_.threads = omp_get_max_threads();
    sum_.gravity = c_.gravity.enabled;
    t_ = config.time_begin;
    header_.run_metadata = run_metadata();
  }

  /* Density, EoS and forces of the initial conditions. */
  void start() {
    header_.time = t_;
    check_finite(p_, f_, "initial conditions");
    density(p_.v, "initial conditions");
    if (header_.entropy_ics) {
      for (size_t i = 0; i < N_; ++i)
        p_.u[i] = eos_call<gas_internal_energy_from_entropy>((float)f_.rho[i], (float)p_.u[i],
                                                             p_.mat_id[i]);
      header_.entropy_ics = false;
    }
    hydro_.equation_of_state(p_.u, p_.mat_id, p_.h, f_);
    hydro_.forces(p_.x, p_.v, p_.m, p_.h, f_);
    self_gravity();
    check_finite(p_, f_, "initial conditions");
    sum_.energy_begin = energy();
    open_statistics();
    write_statistics();
    if (snapshot_due()) write_snapshot();
    loop0_ = last_print_ = omp_get_wtime();
    snap_in_loop0_ = sum_.snapshot_seconds;
  }

  /* The state of a checkpoint instead of start(). */
  void resume() {
    RestartReader r(c_.resume_from, c_.restart.fingerprint);
    std::uint64_t n = 0;
    r.get(n);
    if (n != N_)
      throw Error(EOS_EINVAL, "sph: restart file '" + r.path() + "': it holds " +
                                  std::to_string(n) + " particles, the run has " +
                                  std::to_string(N_));
    state(r);
    r.finish();
    header_.time = t_;
    sum_.resumed_at_step = steps_;
    if (c_.statistics.enabled) {
      stats_ = StatisticsFile::reopen(statistics_path(), steps_, c_.units);
    }
    if (!c_.quiet)
      progress_ << "[sph] continuing from " << r.path() << " at step " << steps_
                << ", t = " << t_ << "\n";
    loop0_ = last_print_ = omp_get_wtime();
    last_checkpoint_ = loop0_;
    snap_in_loop0_ = sum_.snapshot_seconds;
  }

  /* After a step: a checkpoint when due (delta_steps, delta_hours or the stop file). */
  void checkpoint_if_due() {
    const RestartConfig &rc = c_.restart;
    if (!rc.enabled) return;
    bool due = rc.delta_steps > 0 && steps_ % rc.delta_steps == 0;
    if (omp_get_wtime() - last_checkpoint_ >= rc.delta_hours * 3600.) due = true;
    if (steps_ % rc.stop_steps == 0) {
      const std::filesystem::path stop =
          std::filesystem::path(restart_file(rc, c_.output_dir)).parent_path() / "stop";
      std::error_code ec;
      if (std::filesystem::exists(stop, ec)) {
        std::filesystem::remove(stop, ec);
        sum_.stopped = due = true;
        if (!c_.quiet) progress_ << "[sph] " << stop.string() << " found: stopping\n";
      }
    }
    if (due) write_checkpoint();
  }

  bool done() const {
    return !(t_ < c_.time_end - sched_.t_eps) || (c_.max_steps > 0 && steps_ >= c_.max_steps) ||
           sum_.stopped;
  }

  /* The CFL step, limited to dt_max and shortened to land on the next
   * snapshot or t_end.  Below dt_min the run stops (as SWIFT's does). */
  double next_timestep() {
    size_t limiter = 0;
    const double dt_cfl = hydro_.timestep(p_.h, f_, &limiter);
    if (dt_cfl < sched_.dt_min) fail_below_dt_min(dt_cfl, limiter);
    limiter_ = limiter;
    limiter_gravity_ = false;
    double dt = std::min(dt_cfl, sched_.dt_max);
    if (c_.gravity.enabled) {
      size_t gi = 0;
      const double dt_grav = gravity_timestep(&gi);
      if (dt_grav < sched_.dt_min) fail_gravity_below_dt_min(dt_grav, gi);
      if (dt_grav < dt_cfl) {
        limiter_ = gi;
        limiter_gravity_ = true;
      }
      dt = std::min(dt, dt_grav);
    }
    const double t_target = std::min(c_.time_end, sched_.next(c_.time_end));
    if (t_ + dt >= t_target - sched_.t_eps) dt = t_target - t_;
    return dt;
  }

  /* v += a dt/2 and u += du/dt dt/2, u dropping at most by half (SWIFT's rule). */
  void half_kick(size_t i, double half) {
    for (int d = 0; d < 3; ++d) p_.v[i][d] += f_.a[i][d] * half;
    const double u0 = p_.u[i];
    p_.u[i] = std::max(u0 + f_.du_dt[i] * half, 0.5 * u0);
  }

  /* First half kick, drift, and v, u predicted at the end of the step. */
  void kick_and_drift(double dt) {
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N_))
    for (size_t i = 0; i < N_; ++i) {
      half_kick(i, half);
      for (int d = 0; d < 3; ++d) p_.x[i][d] += p_.v[i][d] * dt;
      wrap(p_.x[i]);
      const double w = std::clamp(f_.h_dt[i] / p_.h[i] * dt, -0.5, 0.5);
      p_.h[i] *= std::exp(w);
      for (int d = 0; d < 3; ++d) v_pred_[i][d] = p_.v[i][d] + f_.a[i][d] * half;
      u_pred_[i] = std::max(p_.u[i] + f_.du_dt[i] * half, 0.5 * p_.u[i]);
    }
    const double t0 = t_;
    t_ += dt;
    if (!(t_ > t0))
      throw Error(EOS_EDOM, "sph: step " + std::to_string(steps_ + 1) + ": t stopped advancing at t = " +
                                g9(t0) + " (dt = " + g9(dt) + ")");
    /* The drifted x, h and half-kicked v, u (rho, P, c_s still of the last step). */
    check_finite(p_, f_, when(steps_ + 1, " (after the drift)"));
  }

  /* Density, EoS and forces at the drifted positions. */
  void forces() {
    density(v_pred_, when(steps_ + 1, ""));
    eos_seconds_ += hydro_.equation_of_state(u_pred_, p_.mat_id, p_.h, f_);
    hydro_.forces(p_.x, v_pred_, p_.m, p_.h, f_);
    self_gravity();
  }

  /* Second half kick, then the checks, statistics, snapshot and progress. */
  void finish_step(double dt) {
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N_))
    for (size_t i = 0; i < N_; ++i) half_kick(i, half);
    ++steps_;
    double ngb = 0.;
    for (size_t i = 0; i < N_; ++i) ngb += f_.num_ngb[i];
    ngb_sum_ += ngb / (double)N_;
    iter_sum_ += hydro_.mean_h_iterations();
    check_finite(p_, f_, when(steps_, ""));
    write_statistics();
    if (snapshot_due()) write_snapshot();
    print_progress(dt);
  }

  /* The summary, with the final state complete (rho, P, s, T). */
  RunSummary finish() {
    if (c_.restart.enabled && c_.restart.onexit && !sum_.stopped) write_checkpoint();
    const double wall1 = omp_get_wtime();
    const double step_seconds =
        std::max(wall1 - loop0_ - (sum_.snapshot_seconds - snap_in_loop0_), 1e-12);
    sum_.steps = steps_;
    sum_.time_end = t_;
    sum_.wall_seconds = wall1 - wall0_;
    sum_.updates_per_second = steps_ > 0 ? (double)N_ * (double)steps_ / step_seconds : 0.;
    sum_.energy_end = energy();
    sum_.energy_error = std::fabs(sum_.energy_end - sum_.energy_begin) /
                        std::max(std::fabs(sum_.energy_begin), 1e-300);
    sum_.eos_seconds = eos_seconds_;
    sum_.eos_fraction = steps_ > 0 ? eos_seconds_ / step_seconds : 0.;
    sum_.snapshots_written = snap_number_;
    sum_.mean_neighbours = steps_ > 0 ? ngb_sum_ / (double)steps_ : 0.;
    sum_.mean_h_iterations = steps_ > 0 ? iter_sum_ / (double)steps_ : 0.;
    fill_outputs();
    header_.time = t_;
    return sum_;
  }

 private:
  static size_t check_input(const io::ParticleSet &p, const io::SimHeader &header) {
    check_sizes(p);
    if (p.size() == 0) throw Error(EOS_EINVAL, "sph: there are no particles to run");
    if (header.dimension != hydro_dimension) {
      std::ostringstream msg;
      msg << "sph: the initial conditions are " << header.dimension
          << "-dimensional but this eoskit was configured with --with-hydro-dimension="
          << hydro_dimension;
      throw Error(EOS_EINVAL, msg.str());
    }
    return p.size();
  }
  static Domain make_domain(const io::SimHeader &header) {
    Domain d;
    d.box = header.box;
    d.periodic = header.periodic;
    d.dim = hydro_dimension;
    if (d.periodic)
      for (int k = 0; k < d.dim; ++k)
        if (!(d.box[k] > 0.) || !std::isfinite(d.box[k]))
          throw Error(EOS_EINVAL, "sph: the run is periodic but the box size along axis " +
                                      std::to_string(k) + " is " + g9(d.box[k]) +
                                      " (expected a positive length: set the box in the "
                                      "initial conditions or InitialConditions:periodic: 0)");
    return d;
  }
  /* The tree's settings; gravity needs 3D and open boundaries (the tree
   * has no periodic images). */
  static gravity::Settings gravity_settings(const GravityConfig &g, const Domain &d) {
    gravity::Settings s;
    if (!g.enabled) return s;
    if (hydro_dimension != 3)
      throw Error(EOS_EINVAL, "sph: self-gravity (Gravity:) needs a 3D run, but this eoskit "
                              "was configured with --with-hydro-dimension=" +
                                  std::to_string(hydro_dimension));
    if (d.periodic)
      throw Error(EOS_EINVAL, "sph: self-gravity (Gravity:) needs open boundaries, but the "
                              "run is periodic (set InitialConditions:periodic: 0)");
    if (!(g.G > 0.) || !(g.epsilon > 0.) || !(g.eta > 0.) || !(g.theta > 0. && g.theta < 1.))
      throw Error(EOS_EINVAL, "sph: self-gravity needs G > 0, a softening > 0, eta > 0 and "
                              "theta_cr in (0, 1); got G = " + g9(g.G) + ", epsilon = " +
                                  g9(g.epsilon) + ", eta = " + g9(g.eta) + ", theta_cr = " +
                                  g9(g.theta));
    s.G = g.G;
    s.theta = g.theta;
    s.epsilon = g.epsilon;
    return s;
  }

  /* The tree's accelerations added to the hydro ones (same kicks); the
   * potentials kept for the energy and the snapshots. */
  void self_gravity() {
    if (!c_.gravity.enabled) return;
    gravity::Result r = gravity::accelerations(p_.x, p_.m, gravity_);
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N_))
    for (size_t i = 0; i < N_; ++i)
      for (int d = 0; d < 3; ++d) f_.a[i][d] += r.a[i][d];
    a_grav_ = std::move(r.a);
    phi_ = std::move(r.phi);
  }

  /* min_i sqrt(2 eta epsilon / |a_grav,i|), and the particle that sets it. */
  double gravity_timestep(size_t *which) const {
    double dt = INFINITY;
    for (size_t i = 0; i < N_; ++i) {
      const double t = gravity::timestep(a_grav_[i], c_.gravity.eta, c_.gravity.epsilon);
      if (t < dt) {
        dt = t;
        *which = i;
      }
    }
    return dt;
  }

  /* Statistics:: the file, and the index of the next line's time
   * time_first + k delta (the first not before the start). */
  void open_statistics() {
    const StatisticsConfig &sc = c_.statistics;
    if (!sc.enabled) return;
    std::error_code ec;
    std::filesystem::create_directories(c_.output_dir.empty() ? "." : c_.output_dir, ec);
    stats_ = StatisticsFile(statistics_path(), c_.units);
    stats_index_ = 0;
    if (t_ > sc.time_first)
      stats_index_ = (long long)std::ceil((t_ - sched_.t_eps - sc.time_first) / sc.delta_time);
  }

  /* One line when t has reached the next statistics time (SWIFT writes at
   * the first step that reaches it; the step is not shortened for it). */
  void write_statistics() {
    if (!stats_.is_open()) return;
    const StatisticsConfig &sc = c_.statistics;
    if (t_ < sc.time_first + (double)stats_index_ * sc.delta_time - sched_.t_eps) return;
    stats_.write(steps_, t_, compute_statistics(p_, phi_));
    while (sc.time_first + (double)stats_index_ * sc.delta_time <= t_ + sched_.t_eps)
      ++stats_index_;
  }

  std::string statistics_path() const {
    const std::filesystem::path dir(c_.output_dir.empty() ? "." : c_.output_dir);
    return (dir / (c_.statistics.file_name + ".txt")).string();
  }

  /* Everything the next step reads, in one order for writing and reading
   * (`io` is a RestartBuffer or a RestartReader). */
  template <class IO>
  void state(IO &io) {
    io_scalars(io, t_, steps_, snap_number_, sched_.index, stats_index_, header_.entropy_ics,
               sum_.energy_begin, ngb_sum_, iter_sum_, eos_seconds_, limiter_, limiter_gravity_);
    io_vectors(io, p_.x, p_.v, p_.m, p_.h, p_.u, p_.id, p_.mat_id, f_.rho, f_.rho_dh, f_.f,
               f_.div_v, f_.curl_v, f_.P, f_.c, f_.balsara, f_.a, f_.du_dt, f_.h_dt, f_.v_sig,
               f_.num_ngb);
    if (c_.gravity.enabled) io_vectors(io, a_grav_, phi_);
    io_counts(io);
  }
  /* The out-of-table counts so far (a continued run reports the whole run's). */
  void io_counts(RestartBuffer &b) const { b.put(sum_.out_of_table.serialise()); }
  void io_counts(RestartReader &r) {
    std::vector<long long> v;
    r.get(v);
    try {
      sum_.out_of_table.restore(v);
    } catch (const Error &e) {
      throw Error(EOS_EINVAL, "sph: restart file '" + r.path() + "': " + e.what());
    }
  }
  template <class... T>
  static void io_scalars(RestartBuffer &b, T &...v) { (b.put(v), ...); }
  template <class... T>
  static void io_scalars(RestartReader &r, T &...v) { (r.get(v), ...); }
  template <class... T>
  static void io_vectors(RestartBuffer &b, T &...v) { (b.put(v), ...); }
  template <class... T>
  void io_vectors(RestartReader &r, T &...v) const { (r.get(v, N_, "a particle field"), ...); }

  void write_checkpoint() {
    RestartBuffer b;
    b.put<std::uint64_t>(N_);
    state(b);
    const std::string path = restart_file(c_.restart, c_.output_dir);
    write_restart_file(path, c_.restart.fingerprint, b);
    last_checkpoint_ = omp_get_wtime();
    ++sum_.checkpoints_written;
    if (!c_.quiet) progress_ << "[sph] checkpoint " << path << " at step " << steps_ << "\n";
  }

  /* Kinetic + internal (+ softened potential with gravity). */
  double energy() const {
    double e = total_energy(p_);
    if (c_.gravity.enabled) e += 0.5 * dot_masses(phi_);
    return e;
  }
  double dot_masses(const std::vector<double> &q) const {
    double s = 0.;
    for (size_t i = 0; i < N_; ++i) s += p_.m[i] * q[i];
    return s;
  }

  [[noreturn]] void fail_gravity_below_dt_min(double dt, size_t i) const {
    std::ostringstream msg;
    msg << std::setprecision(6) << "sph: "
        << (steps_ == 0 ? std::string("initial conditions") : when(steps_ + 1, ""))
        << ": particle " << i << " (ID " << p_.id[i] << ", MaterialID " << p_.mat_id[i]
        << ") needs a time step of " << dt
        << " (gravity: sqrt(2 eta epsilon / |a|), |a| = " << speed(a_grav_[i])
        << ", eta = " << c_.gravity.eta << ", epsilon = " << c_.gravity.epsilon
        << "), below TimeIntegration:dt_min = " << sched_.dt_min;
    throw Error(EOS_EDOM, msg.str());
  }

  static SphSettings settings(const RunConfig &c, const io::ParticleSet &p) {
    SphSettings s = c.sph;
    if (c.h_min_ratio > 0.) s.h_min = c.h_min_ratio * *std::min_element(p.h.begin(), p.h.end());
    return s;
  }

  /* Into [0, L) along the periodic axes; fmod is exact, so a particle far
   * outside the box still lands inside it. */
  void wrap(Vec3 &x) const {
    if (!domain_.periodic) return;
    for (int d = 0; d < domain_.dim; ++d) {
      const double L = domain_.box[d];
      if (x[d] < 0. || x[d] >= L) {
        double r = std::fmod(x[d], L);
        if (r < 0.) r += L;
        x[d] = r < L ? r : 0.;
      }
    }
  }

  std::string when(long step, const char *what) const {
    std::ostringstream w;
    w << "step " << step << what << ", t = " << t_;
    return w.str();
  }

  /* The particles with the largest sound speed and speed: the usual cause
   * when one of them breaks the step or the density loop. */
  std::string extremes() const {
    size_t fast = 0;
    for (size_t i = 1; i < N_; ++i)
      if (speed(p_.v[i]) > speed(p_.v[fast])) fast = i;
    std::ostringstream s;
    s << std::setprecision(6);
    if (f_.c.size() == N_) {
      size_t loud = 0;
      for (size_t i = 1; i < N_; ++i)
        if (f_.c[i] > f_.c[loud]) loud = i;
      s << "the largest sound speed is that of particle " << loud << " (ID " << p_.id[loud]
        << ", MaterialID " << p_.mat_id[loud] << "): c_s = " << f_.c[loud]
        << " at rho = " << f_.rho[loud] << ", u = " << p_.u[loud] << "; ";
    }
    s << "the fastest particle is " << fast << " (ID " << p_.id[fast] << ", MaterialID "
      << p_.mat_id[fast] << "): |v| = " << speed(p_.v[fast]) << " (internal units)";
    return s.str();
  }

  [[noreturn]] void fail_below_dt_min(double dt, size_t i) const {
    const double c = f_.c[i], vs = f_.v_sig[i];
    std::ostringstream msg;
    msg << std::setprecision(6) << "sph: "
        << (steps_ == 0 ? std::string("initial conditions") : when(steps_ + 1, ""))
        << ": particle " << i << " (ID " << p_.id[i] << ", MaterialID " << p_.mat_id[i]
        << ") needs a time step of " << dt << " (2 CFL kernel_gamma h / v_sig, h = " << p_.h[i]
        << ", v_sig = " << vs << "), below TimeIntegration:dt_min = " << sched_.dt_min << ": ";
    if (vs <= 2.5 * c)
      msg << "its own sound speed c_s = " << c << " (rho = " << f_.rho[i] << ", u = " << p_.u[i]
          << ") sets the signal velocity";
    else
      msg << "its signal velocity is " << vs / std::max(c, 1e-300)
          << " times its sound speed c_s = " << c
          << ": a neighbour's sound speed or approach speed sets it (its own |v| = "
          << speed(p_.v[i]) << ")";
    msg << "; " << extremes();
    throw Error(EOS_EDOM, msg.str());
  }

  /* h and rho; a failure gets the time and the particles that usually cause it. */
  void density(const std::vector<Vec3> &v, const std::string &at) {
    try {
      hydro_.density(p_.x, v, p_.m, p_.h, p_.id, f_);
    } catch (const Error &e) {
      std::string what = e.what();
      if (what.rfind("sph: ", 0) == 0) what = what.substr(5);
      throw Error(e.status(), "sph: " + at + ": " + what + "; " + extremes());
    }
  }

  bool snapshot_due() const { return std::fabs(sched_.next(c_.time_end) - t_) <= sched_.t_eps; }

  /* rho, P, s and T of every particle, for snapshots and the final state. */
  void fill_outputs() {
    p_.rho = f_.rho;
    p_.P.resize(N_);
    p_.s.resize(N_);
    p_.T.resize(N_);
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N_))
    for (size_t i = 0; i < N_; ++i) {
      const float rho = (float)f_.rho[i], u = (float)p_.u[i];
      const int mat = p_.mat_id[i];
      p_.P[i] = eos_call<gas_pressure_from_internal_energy>(rho, u, mat);
      /* SWIFT's Entropies: A = P / rho^gamma for the gases, the physical specific
       * entropy in the planetary module (io/hdf5_schema.hpp's units say which). */
      p_.s[i] = eos_call<gas_entropy_from_internal_energy>(rho, u, mat);
      p_.T[i] = eos_call<gas_temperature_from_internal_energy>(rho, u, mat);
    }
    flag_out_of_table(p_, f_.rho, sum_.out_of_table);
    if (c_.gravity.enabled) p_.phi = phi_;
  }

  /* SWIFT's /HydroScheme, /GravityScheme and /Policy of every snapshot
   * (SWIFT's attribute names; swiftsimio's hydro_info and gas_gamma read them). */
  std::vector<io::MetaGroup> run_metadata() const {
    const SphSettings &s = hydro_.settings();
    const Kernel &k = hydro_.kernel();
    const int dim = EOSKIT_HYDRO_DIMENSION;
    /* N_ngb = V_d (gamma eta)^d, V_d the unit ball's volume (SWIFT's definition). */
    constexpr double pi = 3.14159265358979323846;
    const double unit_ball = dim == 1 ? 2. : dim == 2 ? pi : 4. * pi / 3.;
    const double ngb = unit_ball * std::pow(k.gamma() * s.eta, dim);
    std::vector<io::MetaGroup> g;
    g.push_back({io::schema::group::hydro_scheme,
                 {{"Scheme", std::string("eoskit density-energy SPH (SWIFT's planetary "
                                         "Minimal scheme, one global time step)")},
                  {"Kernel function", std::string(k.name())},
                  {"Dimension", dim},
                  {"Kernel eta", s.eta},
                  {"Kernel gamma", k.gamma()},
                  {"Kernel target N_ngb", ngb},
                  {"CFL parameter", s.cfl},
                  {"Smoothing length tolerance", s.h_tolerance},
                  {"Maximal smoothing length [internal units]", s.h_max},
                  {"Max ghost iterations", s.max_h_iterations},
                  {"Alpha viscosity", s.alpha},
                  {"Beta viscosity", s.beta},
                  {"Viscosity Model", std::string("Monaghan (1992) with the Balsara (1995) "
                                                  "switch")},
                  {"Equation of state", std::string(EOSKIT_EOS_NAME)},
                  {"Adiabatic index", double(hydro_gamma_d)}}});
    if (c_.gravity.enabled)
      g.push_back({io::schema::group::gravity_scheme,
                   {{"Scheme", std::string("Barnes-Hut octree, monopole + quadrupole")},
                    {"Opening angle", c_.gravity.theta},
                    {"Time integration eta", c_.gravity.eta},
                    {"Softening style", std::string("Wendland-C2")},
                    {"Maximal physical baryon softening length (Plummer equivalent) "
                     "[internal units]",
                     c_.gravity.epsilon},
                    {"Maximal physical baryon softening length  [internal units]",
                     3. * c_.gravity.epsilon}}});
    /* SWIFT's engine policies: eoskit runs hydro and, with Gravity:, self gravity. */
    io::MetaGroup policy{io::schema::group::policy, {}};
    for (const char *name :
         {"black holes", "block", "cooling", "cosmological integration", "cpu tight", "csds",
          "drift everything", "external gravity", "feedback", "fof search", "hydro", "keep",
          "line of sight", "moving mesh", "moving mesh hydro", "mpi", "no_io", "numa affinity",
          "power spectra", "rand", "reconstruct multi-poles", "rt", "self gravity", "sink",
          "star formation", "stars", "steal", "structure finding", "temperature",
          "time-step limiter", "time-step sync"}) {
      const std::string n(name);
      policy.attributes.push_back(
          {n, (n == "hydro" || (n == "self gravity" && c_.gravity.enabled)) ? 1 : 0});
    }
    g.push_back(std::move(policy));
    return g;
  }

  void write_snapshot() {
    const double w0 = omp_get_wtime();
    fill_outputs();
    char num[32];
    std::snprintf(num, sizeof num, "_%04d.hdf5", snap_number_);
    const std::filesystem::path dir(c_.snapshot_dir.empty() ? "." : c_.snapshot_dir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw Error(EOS_EFILE, "sph: cannot create the snapshot folder '" + dir.string() +
                                 "': " + ec.message());
    const std::string path = (dir / (c_.snapshot_basename + num)).string();
    header_.time = t_;
    if (writer_) writer_(path, p_, header_);
    if (!c_.quiet) progress_ << "[sph] snapshot " << path << " at t = " << t_ << "\n";
    ++snap_number_;
    ++sched_.index;
    sum_.snapshot_seconds += omp_get_wtime() - w0;
  }

  void print_progress(double dt) {
    const double now = omp_get_wtime();
    if (c_.quiet || now - last_print_ < c_.progress_interval) return;
    last_print_ = now;
    const double elapsed = now - loop0_;
    const double eta =
        elapsed * (c_.time_end - t_) / std::max(t_ - c_.time_begin, sched_.t_eps);
    /* The particle that sets dt, and its signal velocity: a long ETA has a name. */
    char line[320];
    std::snprintf(line, sizeof line,
                  "[sph] step %ld  t = %.6g  dt = %.3g (particle %zu, ID %lld: %s %.3g)  "
                  "N = %zu  %.3g updates/s  ETA %s\n",
                  steps_, t_, dt, limiter_, p_.id[limiter_], limiter_gravity_ ? "|a_grav|" : "v_sig",
                  limiter_gravity_ ? speed(a_grav_[limiter_]) : f_.v_sig[limiter_], N_,
                  (double)N_ * (double)steps_ / elapsed, format_seconds(eta).c_str());
    progress_ << line << std::flush;
  }

  const double wall0_ = omp_get_wtime();
  io::ParticleSet &p_;
  io::SimHeader &header_;
  const RunConfig &c_;
  std::ostream &progress_;
  const SnapshotWriter &writer_;
  const size_t N_;
  Schedule sched_;
  const Domain domain_;
  Hydro hydro_;
  HydroFields f_;
  std::vector<Vec3> v_pred_;
  std::vector<double> u_pred_;
  const gravity::Settings gravity_;
  std::vector<Vec3> a_grav_;   /* gravity part of f_.a (for its time step) */
  std::vector<double> phi_;    /* specific potentials */
  bool limiter_gravity_ = false; /* the gravity criterion set the last dt */
  StatisticsFile stats_;
  long long stats_index_ = 0;  /* the next statistics line is at time_first + index delta */
  double last_checkpoint_ = omp_get_wtime(); /* wall time of the last checkpoint */
  RunSummary sum_;
  double t_ = 0.;
  long steps_ = 0;
  size_t limiter_ = 0; /* the particle that set the last dt */
  int snap_number_ = 0;
  double loop0_ = 0., last_print_ = 0., snap_in_loop0_ = 0.;
  double eos_seconds_ = 0., ngb_sum_ = 0., iter_sum_ = 0.;
};

}  // namespace

void flag_out_of_table(io::ParticleSet &p, const std::vector<double> &rho,
                       OutOfTableCounts &counts) {
  const size_t N = p.size();
  p.table_flags.resize(N);
  for (size_t i = 0; i < N; ++i) {
    p.table_flags[i] = out_of_table((float)rho[i], (float)p.u[i], p.mat_id[i]);
    counts.add(p.mat_id[i], p.table_flags[i]);
  }
}

RunSummary run(io::ParticleSet &p, io::SimHeader &header, const RunConfig &config,
               std::ostream &progress, const SnapshotWriter &writer) {
  Run r(p, header, config, progress, writer);
  if (config.resume_from.empty())
    r.start();
  else
    r.resume();
  while (!r.done()) {
    const double dt = r.next_timestep();
    r.kick_and_drift(dt);
    r.forces();
    r.finish_step(dt);
    r.checkpoint_if_due();
  }
  return r.finish();
}

void print_summary(std::ostream &out, const RunSummary &s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "SPH run summary\n"
                "  particles           : %zu\n"
                "  steps               : %ld (to t = %.6g)\n"
                "  wall time           : %s (%d thread%s)\n"
                "  particle-updates/s  : %.3g\n"
                "  energy conservation : |dE/E| = %.3g (kinetic + internal%s)\n"
                "  EoS time            : %.2f%% of the step (%.3g s)\n"
                "  snapshots           : %d (%.3g s)\n"
                "  neighbours          : %.1f per particle, %.2f h iterations per step\n",
                s.particles, s.steps, s.time_end, format_seconds(s.wall_seconds).c_str(),
                s.threads, s.threads == 1 ? "" : "s", s.updates_per_second, s.energy_error,
                s.gravity ? " + potential" : "",
                100. * s.eos_fraction, s.eos_seconds, s.snapshots_written, s.snapshot_seconds,
                s.mean_neighbours, s.mean_h_iterations);
  out << buf;
  if (s.resumed_at_step >= 0 || s.checkpoints_written > 0)
    out << "  restarts            : " << s.checkpoints_written << " checkpoint"
        << (s.checkpoints_written == 1 ? "" : "s") << " written"
        << (s.resumed_at_step >= 0 ? "; continued from step " + std::to_string(s.resumed_at_step)
                                   : std::string())
        << (s.stopped ? "; stopped by the stop file" : "") << "\n";
  const std::string outside = s.out_of_table.report("    ");
  out << "  outside the tables  : "
      << (outside.empty() ? "none of " + std::to_string(s.out_of_table.states()) +
                                " particle states (at every snapshot and at the end)\n"
                          : "particle states at every snapshot and at the end (" +
                                std::to_string(s.out_of_table.states()) + " counted):\n" +
                                outside);
}

}  // namespace eoskit::sph
