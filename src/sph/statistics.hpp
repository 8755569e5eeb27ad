/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: SWIFT's global statistics file (Statistics:, statistics.txt).
 *
 * One line every Statistics:delta_time from Statistics:time_first (written
 * at the first step that reaches each time, as SWIFT does, and at step 0
 * when due), in internal units, with the columns of SWIFT's
 * src/statistics.c that apply to a hydro + self-gravity run (no cosmology,
 * one particle type): step, time, mass, kinetic, internal, potential and
 * total energy, centre of mass, momentum, angular momentum about the origin
 *   E_kin = sum m v^2 / 2,  E_int = sum m u,  E_pot = sum m phi / 2,
 *   P = sum m v,  L = sum m x cross v. */
#ifndef EOSKIT_SPH_STATISTICS_HPP
#define EOSKIT_SPH_STATISTICS_HPP

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "io/particles.hpp"

namespace eoskit::sph {

struct StatisticsConfig {
  bool enabled = false;              /* the section is present */
  double time_first = 0.;            /* Statistics:time_first (SWIFT's default 0) */
  double delta_time = 0.;            /* Statistics:delta_time (required) */
  std::string file_name = "statistics"; /* Statistics:energy_file_name (+ ".txt") */
};

/* Reads Statistics: (absent: no file). */
StatisticsConfig statistics_from_parameters(const Parameters &params);

struct Statistics {
  double mass = 0., e_kin = 0., e_int = 0., e_pot = 0.;
  std::array<double, 3> com{}, mom{}, ang_mom{};
};

/* The sums above over the particles; phi empty: E_pot = 0. */
Statistics compute_statistics(const io::ParticleSet &p, const std::vector<double> &phi);

/* The file: the header at open (truncating), one line per write. */
class StatisticsFile {
 public:
  StatisticsFile() = default;
  /* Throws EOS_EFILE naming the path when it cannot be created. */
  StatisticsFile(const std::string &path, const UnitSystem &units);
  /* A restarted run's file: the lines of steps after `after_step` (written
   * after the checkpoint) are dropped, then lines are appended.  A missing
   * file is created with its header. */
  static StatisticsFile reopen(const std::string &path, long after_step, const UnitSystem &units);
  StatisticsFile(StatisticsFile &&o) noexcept;
  StatisticsFile &operator=(StatisticsFile &&o) noexcept;
  ~StatisticsFile();
  bool is_open() const { return f_ != nullptr; }
  void write(long step, double time, const Statistics &s);
  const std::string &path() const { return path_; }

 private:
  std::FILE *f_ = nullptr;
  std::string path_;
};

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_STATISTICS_HPP */
