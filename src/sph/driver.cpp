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
  c.dt_min = params.get_positive("TimeIntegration:dt_min",
                                 c.dt_min > 0. ? c.dt_min : 1e-10 * (c.time_end - c.time_begin),
                                 "a positive time in internal units");
  c.dt_max = params.get_positive("TimeIntegration:dt_max",
                                 c.dt_max > 0. ? c.dt_max : c.time_end - c.time_begin,
                                 "a positive time in internal units");
  if (c.dt_min > c.dt_max)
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
  const double wall0 = omp_get_wtime();
  check_sizes(p);
  const size_t N = p.size();
  if (N == 0) throw Error(EOS_EINVAL, "sph: there are no particles to run");
  if (header.dimension != hydro_dimension) {
    std::ostringstream msg;
    msg << "sph: the initial conditions are " << header.dimension
        << "-dimensional but this eoskit was configured with --with-hydro-dimension="
        << hydro_dimension;
    throw Error(EOS_EINVAL, msg.str());
  }
  if (!(config.time_end > config.time_begin))
    throw Error(EOS_EINVAL, "sph: time_end must be after time_begin");

  Domain domain;
  domain.box = header.box;
  domain.periodic = header.periodic;
  domain.dim = hydro_dimension;
  auto wrap = [&](Vec3 &x) {
    if (!domain.periodic) return;
    for (int d = 0; d < domain.dim; ++d) {
      const double L = domain.box[d];
      if (x[d] < 0. || x[d] >= L) {
        x[d] -= L * std::floor(x[d] / L);
        if (x[d] >= L) x[d] = 0.;
      }
    }
  };
  for (Vec3 &x : p.x) wrap(x);

  SphSettings settings = config.sph;
  if (config.h_min_ratio > 0.)
    settings.h_min = config.h_min_ratio * *std::min_element(p.h.begin(), p.h.end());
  Hydro hydro(settings, domain);
  HydroFields f;
  std::vector<Vec3> v_pred(N);
  std::vector<double> u_pred(N);

  const double span = config.time_end - config.time_begin;
  const double dt_min = config.dt_min > 0. ? config.dt_min : 1e-10 * span;
  const double dt_max = config.dt_max > 0. ? config.dt_max : span;
  const double t_eps = 1e-12 * std::max(span, std::fabs(config.time_end));

  RunSummary sum;
  sum.particles = N;
  sum.threads = omp_get_max_threads();

  /* First density and forces (the ICs checked first, so a bad h or x is
   * reported with its particle's state rather than by density()). */
  double t = config.time_begin;
  header.time = t;
  check_finite(p, f, "initial conditions");
  hydro.density(p.x, p.v, p.m, p.h, p.id, f);
  if (header.entropy_ics) {
    for (size_t i = 0; i < N; ++i)
      p.u[i] = EOSKIT_CALL(gas_internal_energy_from_entropy, (float)f.rho[i], (float)p.u[i],
                           p.mat_id[i]);
    header.entropy_ics = false;
  }
  hydro.equation_of_state(p.u, p.mat_id, p.h, f);
  hydro.forces(p.x, p.v, p.m, p.h, f);
  check_finite(p, f, "initial conditions");
  sum.energy_begin = total_energy(p);

  /* Snapshots at time_first + k delta_time. */
  long snap_index = 0;
  int snap_number = 0;
  auto snap_time = [&](long k) { return config.snapshot_first + (double)k * config.snapshot_delta; };
  while (config.write_snapshots && snap_time(snap_index) < t - t_eps) ++snap_index;
  auto next_snapshot = [&]() -> double {
    if (!config.write_snapshots) return INFINITY;
    const double ts = snap_time(snap_index);
    return ts <= config.time_end + t_eps ? ts : INFINITY;
  };
  auto write = [&]() {
    const double w0 = omp_get_wtime();
    p.rho = f.rho;
    p.P.resize(N);
    p.s.resize(N);
    p.T.resize(N);
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N))
    for (size_t i = 0; i < N; ++i) {
      const float rho = (float)f.rho[i], u = (float)p.u[i];
      const int mat = p.mat_id[i];
      p.P[i] = EOSKIT_CALL(gas_pressure_from_internal_energy, rho, u, mat);
      p.s[i] = EOSKIT_CALL(gas_specific_entropy_from_internal_energy, rho, u, mat);
      p.T[i] = EOSKIT_CALL(gas_temperature_from_internal_energy, rho, u, mat);
    }
    flag_out_of_table(p, f.rho, sum.out_of_table);
    char num[32];
    std::snprintf(num, sizeof num, "_%04d.hdf5", snap_number);
    const std::filesystem::path dir(config.snapshot_dir.empty() ? "." : config.snapshot_dir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw Error(EOS_EFILE, "sph: cannot create the snapshot folder '" + dir.string() +
                                 "': " + ec.message());
    const std::string path = (dir / (config.snapshot_basename + num)).string();
    header.time = t;
    if (writer) writer(path, p, header);
    if (!config.quiet) progress << "[sph] snapshot " << path << " at t = " << t << "\n";
    ++snap_number;
    ++snap_index;
    sum.snapshot_seconds += omp_get_wtime() - w0;
  };
  if (std::fabs(next_snapshot() - t) <= t_eps) write();

  const double loop0 = omp_get_wtime();
  double last_print = loop0, eos_seconds = 0., snap_in_loop0 = sum.snapshot_seconds;
  double ngb_sum = 0., iter_sum = 0.;
  bool warned_dt_min = false;
  long steps = 0;
  while (t < config.time_end - t_eps) {
    if (config.max_steps > 0 && steps >= config.max_steps) break;
    size_t limiter = 0;
    const double dt_cfl = hydro.timestep(p.h, f, &limiter);
    double dt = std::min(dt_cfl, dt_max);
    if (dt < dt_min) {
      if (!warned_dt_min && !config.quiet) {
        progress << "[sph] warning: the CFL time step " << dt_cfl << " of particle " << limiter
                 << " (ID " << p.id[limiter] << ") is below TimeIntegration:dt_min = " << dt_min
                 << "; using dt_min\n";
        warned_dt_min = true;
      }
      dt = dt_min;
    }
    const double t_target = std::min(config.time_end, next_snapshot());
    if (t + dt >= t_target - t_eps) dt = t_target - t;
    const double half = 0.5 * dt;

    /* Kick (half), drift, and the predicted v and u at the new time. */
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N))
    for (size_t i = 0; i < N; ++i) {
      for (int d = 0; d < 3; ++d) p.v[i][d] += f.a[i][d] * half;
      const double u0 = p.u[i];
      p.u[i] = std::max(u0 + f.du_dt[i] * half, 0.5 * u0);
      for (int d = 0; d < 3; ++d) p.x[i][d] += p.v[i][d] * dt;
      wrap(p.x[i]);
      const double w = std::clamp(f.h_dt[i] / p.h[i] * dt, -0.5, 0.5);
      p.h[i] *= std::exp(w);
      for (int d = 0; d < 3; ++d) v_pred[i][d] = p.v[i][d] + f.a[i][d] * half;
      u_pred[i] = std::max(p.u[i] + f.du_dt[i] * half, 0.5 * p.u[i]);
    }
    t += dt;
    /* The drifted x, h and half-kicked v, u (rho, P, c_s still of the last step). */
    {
      std::ostringstream where;
      where << "step " << steps + 1 << " (after the drift), t = " << t;
      check_finite(p, f, where.str());
    }

    hydro.density(p.x, v_pred, p.m, p.h, p.id, f);
    eos_seconds += hydro.equation_of_state(u_pred, p.mat_id, p.h, f);
    hydro.forces(p.x, v_pred, p.m, p.h, f);

    /* Second half kick. */
#pragma omp parallel for schedule(static) if (use_threads_for_particles(N))
    for (size_t i = 0; i < N; ++i) {
      for (int d = 0; d < 3; ++d) p.v[i][d] += f.a[i][d] * half;
      const double u0 = p.u[i];
      p.u[i] = std::max(u0 + f.du_dt[i] * half, 0.5 * u0);
    }
    ++steps;
    {
      double ngb = 0.;
      for (size_t i = 0; i < N; ++i) ngb += f.num_ngb[i];
      ngb_sum += ngb / (double)N;
      iter_sum += hydro.mean_h_iterations();
    }
    std::ostringstream where;
    where << "step " << steps << ", t = " << t;
    check_finite(p, f, where.str());

    if (std::fabs(next_snapshot() - t) <= t_eps) write();

    const double now = omp_get_wtime();
    if (!config.quiet && now - last_print >= config.progress_interval) {
      last_print = now;
      const double elapsed = now - loop0;
      const double eta = elapsed * (config.time_end - t) / std::max(t - config.time_begin, t_eps);
      char line[256];
      std::snprintf(line, sizeof line,
                    "[sph] step %ld  t = %.6g  dt = %.3g  N = %zu  %.3g updates/s  ETA %s\n",
                    steps, t, dt, N, (double)N * (double)steps / elapsed,
                    format_seconds(eta).c_str());
      progress << line << std::flush;
    }
  }
  const double wall1 = omp_get_wtime();
  const double step_seconds =
      std::max(wall1 - loop0 - (sum.snapshot_seconds - snap_in_loop0), 1e-12);

  sum.steps = steps;
  sum.time_end = t;
  sum.wall_seconds = wall1 - wall0;
  sum.updates_per_second = steps > 0 ? (double)N * (double)steps / step_seconds : 0.;
  sum.energy_end = total_energy(p);
  sum.energy_error = std::fabs(sum.energy_end - sum.energy_begin) /
                     std::max(std::fabs(sum.energy_begin), 1e-300);
  sum.eos_seconds = eos_seconds;
  sum.eos_fraction = steps > 0 ? eos_seconds / step_seconds : 0.;
  sum.snapshots_written = snap_number;
  sum.mean_neighbours = steps > 0 ? ngb_sum / (double)steps : 0.;
  sum.mean_h_iterations = steps > 0 ? iter_sum / (double)steps : 0.;

  /* Leave the final state complete (rho, P, s, T) for the caller. */
  p.rho = f.rho;
  p.P.resize(N);
  p.s.resize(N);
  p.T.resize(N);
  for (size_t i = 0; i < N; ++i) {
    const float rho = (float)f.rho[i], u = (float)p.u[i];
    p.P[i] = EOSKIT_CALL(gas_pressure_from_internal_energy, rho, u, p.mat_id[i]);
    p.s[i] = EOSKIT_CALL(gas_specific_entropy_from_internal_energy, rho, u, p.mat_id[i]);
    p.T[i] = EOSKIT_CALL(gas_temperature_from_internal_energy, rho, u, p.mat_id[i]);
  }
  flag_out_of_table(p, f.rho, sum.out_of_table);
  header.time = t;
  return sum;
}

void print_summary(std::ostream &out, const RunSummary &s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "SPH run summary\n"
                "  particles           : %zu\n"
                "  steps               : %ld (to t = %.6g)\n"
                "  wall time           : %s (%d thread%s)\n"
                "  particle-updates/s  : %.3g\n"
                "  energy conservation : |dE/E| = %.3g (kinetic + internal)\n"
                "  EoS time            : %.2f%% of the step (%.3g s)\n"
                "  snapshots           : %d (%.3g s)\n"
                "  neighbours          : %.1f per particle, %.2f h iterations per step\n",
                s.particles, s.steps, s.time_end, format_seconds(s.wall_seconds).c_str(),
                s.threads, s.threads == 1 ? "" : "s", s.updates_per_second, s.energy_error,
                100. * s.eos_fraction, s.eos_seconds, s.snapshots_written, s.snapshot_seconds,
                s.mean_neighbours, s.mean_h_iterations);
  out << buf;
  const std::string outside = s.out_of_table.report("    ");
  out << "  outside the tables  : "
      << (outside.empty() ? "none (at every snapshot and at the end)\n"
                          : "particle states at every snapshot and at the end:\n" + outside);
}

}  // namespace eoskit::sph
