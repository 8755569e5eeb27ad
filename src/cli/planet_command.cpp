/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planet: YAML file -> profiles (TSV, PNG), particles, impact ICs. */
#include "planet_command.hpp"

#include <ostream>

#include "eos/error.hpp"
#include "eoskit_config.h"

#if defined(EOS_PLANETARY)

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include <omp.h>

#include "eos.h"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "io/ic_reader.hpp"
#include "io/snapshot_writer.hpp"
#include "planet/config.hpp"
#include "planet/impact.hpp"
#include "planet/particles.hpp"
#include "planet/profile.hpp"

namespace eoskit::cli {

namespace {

namespace pl = eoskit::planet;

std::string g6(double x) {
  std::ostringstream o;
  o << std::setprecision(6) << x;
  return o.str();
}

struct EosGuard {
  ~EosGuard() {
    if (eos_is_initialised()) eos_clean();
  }
};

std::string out_path(const std::string &dir, const std::string &name) {
  if (dir.empty() || std::filesystem::path(name).is_absolute()) return name;
  return (std::filesystem::path(dir) / name).string();
}

/* The one summary line of a body. */
std::string summary(const std::string &name, const pl::Profile &p) {
  std::ostringstream o;
  o << std::setprecision(7) << name << ": M = " << p.mass << " kg, R = " << p.radius << " m";
  for (size_t k = 0; k + 1 < p.layer_radius.size(); ++k)
    o << ", R_" << k + 1 << " = " << p.layer_radius[k] << " m";
  o << ", P_c = " << p.P_c << " Pa, T_c = " << p.T_c << " K, rho_c = " << p.rho_c << " kg/m^3";
  return o.str();
}

void write_profile(const std::string &path, const pl::BodyConfig &b, const pl::Profile &p,
                   const std::string &source) {
  std::ofstream o(path);
  if (!o) throw Error(EOS_EFILE, path + ": cannot write the profile");
  o << std::setprecision(12);
  o << "# eoskit planet profile: " << b.name << " (" << source << ")\n";
  o << "# M = " << p.mass << " kg, R = " << p.radius << " m, I/(M R^2) = " << p.moment_of_inertia
    << "\n";
  for (size_t k = 0; k < p.layer_radius.size(); ++k)
    o << "# layer " << k + 1 << ": outer radius " << p.layer_radius[k] << " m, mass "
      << p.layer_mass[k] << " kg, " << b.spec.layers[k].relation->describe() << "\n";
  o << "# solved for " << p.solved_for << ": tolerance " << b.spec.tolerance << ", "
    << p.integrations << " integrations, " << p.steps << " steps\n";
  o << "# columns: r [m], m (enclosed) [kg], rho [kg/m^3], P [Pa], T [K], u [J/kg], "
       "s [J/K/kg], MaterialID; a layer boundary has two rows\n";
  o << "r\tm\trho\tP\tT\tu\ts\tmat_id\n";
  for (size_t i = 0; i < p.r.size(); ++i)
    o << p.r[i] << '\t' << p.m[i] << '\t' << p.rho[i] << '\t' << p.P[i] << '\t' << p.T[i]
      << '\t' << p.u[i] << '\t' << p.s[i] << '\t' << p.mat_id[i] << '\n';
  if (!o) throw Error(EOS_EFILE, path + ": cannot write the profile");
}

/* The plotting script: $EOSKIT_PLOT_SCRIPT, the installed one, else the
 * source tree's (an uninstalled build). */
std::string plot_script() {
  if (const char *e = std::getenv("EOSKIT_PLOT_SCRIPT"); e && *e) return e;
  const std::string installed = std::string(EOSKIT_PKGDATADIR) + "/plot_planet.py";
  if (std::filesystem::exists(installed)) return installed;
  return std::string(EOSKIT_SRCDIR) + "/src/planet/plot_planet.py";
}

std::string python() {
  if (const char *e = std::getenv("EOSKIT_PYTHON"); e && *e) return e;
  return EOSKIT_PYTHON_DEFAULT;
}

/* Runs the plot script; throws naming what is missing. */
void plot(const std::string &profile, const std::string &png, const std::string &title) {
  const std::string py = python(), script = plot_script();
  std::vector<std::string> args = {py, script, profile, png, "--title", title};
  std::vector<char *> argv;
  for (auto &a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error(EOS_FAILURE, png + ": cannot start " + py + " for the plot");
  if (pid == 0) {
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) break;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) return;
  std::string why;
  if (code == 127)
    why = "cannot run " + py + " (set EOSKIT_PYTHON to a Python 3 with matplotlib)";
  else if (code == 3)
    why = py + " has no matplotlib: apt-get install python3-matplotlib (or set EOSKIT_PYTHON)";
  else
    why = py + " " + script + " failed (exit status " + std::to_string(code) + ")";
  throw Error(EOS_FAILURE, png + ": the plot was not made: " + why +
                               "; the profile and particles are written, set plot: none to "
                               "skip the plot");
}

/* SI particles -> an IC set in internal units, shifted by `shift`. */
void append(io::ParticleSet &set, const pl::Particles &p, const std::array<double, 3> &shift,
            const std::array<double, 3> &vel, long long first_id, const UnitSystem &U) {
  const double fL = U.from_si(eos_quantity_length), fV = U.from_si(eos_quantity_velocity),
               fM = U.from_si(eos_quantity_mass), fU = U.from_si(eos_quantity_specific_energy),
               fR = U.from_si(eos_quantity_density), fP = U.from_si(eos_quantity_pressure),
               fT = U.from_si(eos_quantity_temperature),
               fS = U.from_si(eos_quantity_specific_entropy);
  for (size_t i = 0; i < p.size(); ++i) {
    set.x.push_back({(p.x[i][0] + shift[0]) * fL, (p.x[i][1] + shift[1]) * fL,
                     (p.x[i][2] + shift[2]) * fL});
    set.v.push_back({vel[0] * fV, vel[1] * fV, vel[2] * fV});
    set.m.push_back(p.m[i] * fM);
    set.h.push_back(p.h[i] * fL);
    set.u.push_back(p.u[i] * fU);
    set.rho.push_back(p.rho[i] * fR);
    set.P.push_back(p.P[i] * fP);
    set.T.push_back(p.T[i] * fT);
    set.s.push_back(p.s[i] * fS);
    set.id.push_back(first_id + (long long)i);
    set.mat_id.push_back(p.mat_id[i]);
  }
}

void print_density_error(std::ostream &out, const std::string &what,
                         const std::vector<pl::DensityError> &d, double seconds) {
  out << what << ": SPH density against the profile, |rho_SPH / rho - 1| (" << g6(seconds)
      << " s):\n";
  for (const auto &e : d)
    out << "  layer " << e.layer + 1 << " (MaterialID " << e.mat_id << "): all " << e.count
        << ": median " << g6(e.median) << ", p95 " << g6(e.p95) << "; interior "
        << e.interior_count << ": median " << g6(e.interior_median) << ", p95 "
        << g6(e.interior_p95) << ", bias " << g6(e.interior_bias) << "\n";
}

}  // namespace

int run_planet(const std::string &file, const PlanetCliOptions &opt, std::ostream &out,
               std::ostream &err) {
  int status = 0;
  try {
    if (opt.threads < 0) throw Error(EOS_EINVAL, "--threads must be >= 0");
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    pl::PlanetFile f = pl::read_planet_file(file);
    if (opt.particles >= 0) f.particles.number = (size_t)opt.particles;
    if (!opt.check_particles.empty() && f.impact)
      throw Error(EOS_EINVAL, "--check-particles compares one planet's particles with its "
                              "profile: give a planet file, not an impact file");
    if (!opt.output_dir.empty()) std::filesystem::create_directories(opt.output_dir);
    const std::string tables = opt.tables.empty() ? f.table_directory : opt.tables;
    EosGuard guard;
    pl::init_eos(f, file, tables);
    pl::bind_relations(f);
    const Parameters params = Parameters::from_file(file);
    const UnitSystem units = UnitSystem::from_parameters(params);

    std::vector<pl::Profile> profiles;
    std::vector<std::string> plot_failures;
    for (const auto &b : f.bodies) {
      profiles.push_back(pl::make_profile(b.spec));
      const pl::Profile &p = profiles.back();
      out << summary(b.name, p) << "\n";
      out << "  solved for " << p.solved_for << " in " << p.integrations << " integrations ("
          << p.steps << " steps, tolerance " << b.spec.tolerance << "), " << g6(p.seconds)
          << " s; I/(M R^2) = " << g6(p.moment_of_inertia) << "\n";
      const std::string tsv = out_path(opt.output_dir, b.profile_file);
      write_profile(tsv, b, p, file);
      out << "  profile: " << tsv << " (" << p.r.size() << " rows)\n";
      if (!b.plot_file.empty() && !opt.no_plot) {
        const std::string png = out_path(opt.output_dir, b.plot_file);
        try {
          plot(tsv, png, b.name);
          out << "  plot: " << png << "\n";
        } catch (const Error &e) {
          plot_failures.push_back(e.what());
        }
      }
    }

    if (!opt.check_particles.empty()) {
      io::SimHeader h;
      const io::ParticleSet ic = io::read_initial_conditions(opt.check_particles, units, h, true);
      const double fL = units.to_si(eos_quantity_length), fM = units.to_si(eos_quantity_mass);
      std::array<double, 3> c{};
      double mt = 0.;
      for (size_t i = 0; i < ic.size(); ++i) {
        for (int d = 0; d < 3; ++d) c[d] += ic.m[i] * ic.x[i][d];
        mt += ic.m[i];
      }
      std::vector<std::array<double, 3>> x(ic.size());
      std::vector<double> m(ic.size()), hh(ic.size());
      for (size_t i = 0; i < ic.size(); ++i) {
        for (int d = 0; d < 3; ++d) x[i][d] = (ic.x[i][d] - c[d] / mt) * fL;
        m[i] = ic.m[i] * fM;
        hh[i] = ic.h[i] * fL;
      }
      double secs = 0.;
      const auto d = pl::density_error(profiles[0], x, m, hh, f.particles.eta, &secs);
      print_density_error(out, opt.check_particles + " (" + std::to_string(ic.size()) +
                                   " particles)", d, secs);
    }

    if (f.particles.number > 0) {
      const size_t N = f.particles.number;
      io::ParticleSet set;
      io::SimHeader header;
      header.dimension = 3;
      header.periodic = false;
      double extent = profiles[0].radius;
      std::vector<std::array<double, 3>> pos(f.bodies.size(), {0., 0., 0.}),
          vel(f.bodies.size(), {0., 0., 0.});
      std::vector<size_t> counts;
      if (!f.impact) {
        counts.push_back(N);
      } else {
        const pl::Profile &t = profiles[0], &i = profiles[1];
        pl::ImpactGeometry g;
        g.M_t = t.mass;
        g.M_i = i.mass;
        g.R_t = t.radius;
        g.R_i = i.radius;
        g.b = f.geometry.b;
        const double r_c = g.R_t + g.R_i, mu = pl::newton_G * (g.M_t + g.M_i);
        const double v_esc = std::sqrt(2. * mu / r_c);
        const std::string &su = f.geometry.speed_unit;
        const double v = f.geometry.speed * (su.rfind("v_esc", 0) == 0 ? v_esc : 1.);
        g.v_contact = su.find("@inf") != std::string::npos ? pl::contact_speed_from_infinity(g, v)
                                                           : v;
        g.separation = f.geometry.separation * (f.geometry.separation_unit == "R_contact" ? r_c : 1.);
        const pl::ImpactOrbit o = pl::impact_orbit(g);
        const double Mtot = g.M_t + g.M_i;
        for (int d = 0; d < 3; ++d) {
          pos[0][d] = -g.M_i / Mtot * o.position[d];
          pos[1][d] = g.M_t / Mtot * o.position[d];
          vel[0][d] = -g.M_i / Mtot * o.velocity[d];
          vel[1][d] = g.M_t / Mtot * o.velocity[d];
        }
        extent = std::max(extent, g.separation + g.R_t + g.R_i);
        const size_t Nt = (size_t)std::llround((double)N * g.M_t / Mtot);
        if (Nt < 1 || Nt >= N)
          throw Error(EOS_EINVAL, file + ": Impact:number = " + std::to_string(N) +
                                      " leaves a body without particles");
        counts = {Nt, N - Nt};
        out << std::setprecision(6) << "impact: b = " << g.b << " (angle "
            << std::asin(g.b) * 180. / pl::pi << " deg), v_contact = " << g.v_contact
            << " m/s = " << g.v_contact / v_esc << " v_esc (v_esc = " << v_esc
            << " m/s), separation " << g.separation << " m = " << g.separation / r_c
            << " (R_t + R_i), time to contact " << o.time_to_contact << " s\n";
        out << std::setprecision(10) << "  impactor relative to the target: x = ("
            << o.position[0] << ", " << o.position[1] << ", " << o.position[2] << ") m, v = ("
            << o.velocity[0] << ", " << o.velocity[1] << ", " << o.velocity[2]
            << ") m/s, time to contact " << o.time_to_contact
            << " s; the ICs are in the centre-of-mass frame\n"
            << std::setprecision(6);
      }
      const double box = f.particles.box_size > 0. ? f.particles.box_size : 100. * extent;
      header.box = {box * units.from_si(eos_quantity_length), box * units.from_si(eos_quantity_length),
                    box * units.from_si(eos_quantity_length)};
      long long next_id = 1;
      for (size_t k = 0; k < f.bodies.size(); ++k) {
        pl::ParticleOptions po;
        po.number = counts[k];
        po.seed = f.particles.seed + k;
        po.eta = f.particles.eta;
        const pl::Particles p = pl::place_particles(profiles[k], po);
        out << "  " << f.bodies[k].name << ": " << p.size() << " particles of "
            << g6(p.m[0]) << " kg in " << p.num_shells << " shells, placed in "
            << g6(p.seconds) << " s; IDs " << next_id << " to "
            << next_id + (long long)p.size() - 1 << "\n";
        if (opt.check) {
          double secs = 0.;
          const auto d = pl::density_error(profiles[k], p.x, p.m, p.h, po.eta, &secs);
          print_density_error(out, "  " + f.bodies[k].name, d, secs);
        }
        const std::array<double, 3> shift = {pos[k][0] + 0.5 * box, pos[k][1] + 0.5 * box,
                                             pos[k][2] + 0.5 * box};
        append(set, p, shift, vel[k], next_id, units);
        next_id += (long long)p.size();
      }
      const std::string ic = out_path(opt.output_dir, f.particles.file);
      io::write_initial_conditions(ic, set, header, units, params);
      out << "  initial conditions: " << ic << " (" << set.size() << " particles, box "
          << g6(box) << " m, bodies centred at box/2)\n";
    }
    for (const auto &msg : plot_failures) {
      err << "eoskit planet: " << msg << "\n";
      status = 1;
    }
    return status;
  } catch (const std::exception &e) {
    err << "eoskit planet: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace eoskit::cli

#else /* not the planetary build */

namespace eoskit::cli {

int run_planet(const std::string &, const PlanetCliOptions &, std::ostream &,
               std::ostream &err) {
  err << "eoskit planet: planets need the planetary equation of state (MaterialIDs); this "
         "eoskit is configured with --with-equation-of-state=" EOSKIT_EOS_NAME
         ": reconfigure with --with-equation-of-state=planetary\n";
  return 1;
}

}  // namespace eoskit::cli

#endif
