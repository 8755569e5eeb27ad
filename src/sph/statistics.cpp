/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: SWIFT's global statistics file (see statistics.hpp). */
#include "statistics.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "eos/error.hpp"

namespace eoskit::sph {

StatisticsConfig statistics_from_parameters(const Parameters &params) {
  StatisticsConfig c;
  if (!params.has_section("Statistics")) return c;
  c.enabled = true;
  c.delta_time = params.get_positive("Statistics:delta_time", "a positive time in internal units");
  c.time_first = params.get_double("Statistics:time_first", c.time_first,
                                   "a time in internal units");
  c.file_name = params.get_string("Statistics:energy_file_name", c.file_name, "a file name");
  if (c.file_name.empty()) params.invalid("Statistics:energy_file_name", "empty", "a file name");
  return c;
}

Statistics compute_statistics(const io::ParticleSet &p, const std::vector<double> &phi) {
  Statistics s;
  for (size_t i = 0; i < p.size(); ++i) {
    const double m = p.m[i];
    const auto &x = p.x[i];
    const auto &v = p.v[i];
    s.mass += m;
    s.e_kin += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    s.e_int += m * p.u[i];
    if (!phi.empty()) s.e_pot += 0.5 * m * phi[i];
    for (int d = 0; d < 3; ++d) {
      s.com[d] += m * x[d];
      s.mom[d] += m * v[d];
    }
    s.ang_mom[0] += m * (x[1] * v[2] - x[2] * v[1]);
    s.ang_mom[1] += m * (x[2] * v[0] - x[0] * v[2]);
    s.ang_mom[2] += m * (x[0] * v[1] - x[1] * v[0]);
  }
  if (s.mass > 0.)
    for (double &c : s.com) c /= s.mass;
  return s;
}

StatisticsFile::StatisticsFile(const std::string &path, const UnitSystem &units) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_)
    throw Error(EOS_EFILE, "sph: cannot create the statistics file '" + path +
                               "': " + std::strerror(errno));
  const eos_unit_system &u = units.base();
  const double t = u.UnitLength_in_cgs / u.UnitVelocity_in_cgs;
  const double erg = u.UnitMass_in_cgs * u.UnitVelocity_in_cgs * u.UnitVelocity_in_cgs;
  std::fprintf(f_,
               "# Global statistics file (eoskit sph; SWIFT's columns that apply)\n"
               "######################################################\n"
               "# The quantities are all given in internal units!\n"
               "#\n"
               "# (0)  Simulation step\n#      Unit = dimensionless\n"
               "# (1)  Time since start of the simulation\n#      Unit = %e s\n"
               "# (2)  Total mass in the simulation\n#      Unit = %e gram\n"
               "# (3)  Total kinetic energy\n#      Unit = %e erg\n"
               "# (4)  Total internal (thermal) energy of the gas\n#      Unit = %e erg\n"
               "# (5)  Total potential energy (softened self-gravity; 0 without)\n"
               "#      Unit = %e erg\n"
               "# (6)  Total energy (3) + (4) + (5)\n#      Unit = %e erg\n"
               "# (7)  Centre of mass (x coordinate)\n#      Unit = %e cm\n"
               "# (8)  Centre of mass (y coordinate)\n#      Unit = %e cm\n"
               "# (9)  Centre of mass (z coordinate)\n#      Unit = %e cm\n"
               "# (10) Momentum (x coordinate)\n#      Unit = %e gram * cm * s**-1\n"
               "# (11) Momentum (y coordinate)\n#      Unit = %e gram * cm * s**-1\n"
               "# (12) Momentum (z coordinate)\n#      Unit = %e gram * cm * s**-1\n"
               "# (13) Angular momentum about the origin (x coordinate)\n"
               "#      Unit = %e gram * cm**2 * s**-1\n"
               "# (14) Angular momentum about the origin (y coordinate)\n"
               "#      Unit = %e gram * cm**2 * s**-1\n"
               "# (15) Angular momentum about the origin (z coordinate)\n"
               "#      Unit = %e gram * cm**2 * s**-1\n"
               "#\n"
               "# %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s\n",
               t, u.UnitMass_in_cgs, erg, erg, erg, erg, u.UnitLength_in_cgs,
               u.UnitLength_in_cgs, u.UnitLength_in_cgs, u.UnitMass_in_cgs * u.UnitVelocity_in_cgs,
               u.UnitMass_in_cgs * u.UnitVelocity_in_cgs, u.UnitMass_in_cgs * u.UnitVelocity_in_cgs,
               u.UnitMass_in_cgs * u.UnitVelocity_in_cgs * u.UnitLength_in_cgs,
               u.UnitMass_in_cgs * u.UnitVelocity_in_cgs * u.UnitLength_in_cgs,
               u.UnitMass_in_cgs * u.UnitVelocity_in_cgs * u.UnitLength_in_cgs, "(0)", "(1)",
               "(2)", "(3)", "(4)", "(5)", "(6)", "(7)", "(8)", "(9)", "(10)", "(11)", "(12)",
               "(13)", "(14)", "(15)");
  std::fprintf(f_,
               "# %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s %14s\n",
               "Step", "Time", "Mass", "E kin", "E int", "E pot", "E tot", "CoM x", "CoM y",
               "CoM z", "Mom. x", "Mom. y", "Mom. z", "Ang. mom. x", "Ang. mom. y",
               "Ang. mom. z");
  std::fflush(f_);
}

StatisticsFile StatisticsFile::reopen(const std::string &path, long after_step,
                                      const UnitSystem &units) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return StatisticsFile(path, units);
  std::ifstream in(path);
  std::string kept, line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] != '#') {
      long step = 0;
      std::istringstream(line) >> step;
      if (step > after_step) break;
    }
    kept += line + "\n";
  }
  in.close();
  /* Through a temporary file, so that a kill now loses no line. */
  const std::string tmp = path + ".tmp";
  std::FILE *t = std::fopen(tmp.c_str(), "w");
  const bool ok = t && std::fputs(kept.c_str(), t) >= 0;
  if (t && std::fclose(t) != 0) t = nullptr;
  if (!ok || !t || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(EOS_EFILE, "sph: cannot rewrite the statistics file '" + path + "': " + why);
  }
  StatisticsFile f;
  f.path_ = path;
  f.f_ = std::fopen(path.c_str(), "a");
  if (!f.f_)
    throw Error(EOS_EFILE, "sph: cannot append to the statistics file '" + path +
                               "': " + std::strerror(errno));
  return f;
}

StatisticsFile::StatisticsFile(StatisticsFile &&o) noexcept : f_(o.f_), path_(std::move(o.path_)) {
  o.f_ = nullptr;
}

StatisticsFile &StatisticsFile::operator=(StatisticsFile &&o) noexcept {
  if (this != &o) {
    if (f_) std::fclose(f_);
    f_ = o.f_;
    path_ = std::move(o.path_);
    o.f_ = nullptr;
  }
  return *this;
}

StatisticsFile::~StatisticsFile() {
  if (f_) std::fclose(f_);
}

void StatisticsFile::write(long step, double time, const Statistics &s) {
  /* %.17g: the columns read back to the doubles the run had. */
  std::fprintf(f_,
               "  %14ld %14.17g %14.17g %14.17g %14.17g %14.17g %14.17g %14.17g %14.17g %14.17g "
               "%14.17g %14.17g %14.17g %14.17g %14.17g %14.17g\n",
               step, time, s.mass, s.e_kin, s.e_int, s.e_pot, s.e_kin + s.e_int + s.e_pot,
               s.com[0], s.com[1], s.com[2], s.mom[0], s.mom[1], s.mom[2], s.ang_mom[0],
               s.ang_mom[1], s.ang_mom[2]);
  if (std::fflush(f_) != 0 || std::ferror(f_))
    throw Error(EOS_EFILE, "sph: cannot write the statistics file '" + path_ +
                               "': " + std::strerror(errno));
}

}  // namespace eoskit::sph
