/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: readers for SWIFT's two planetary text-table formats.
 *
 * HM80 (Hubbard & MacFarlane 1980): P(rho, u) and T(rho, u) on a grid that
 * is uniform in ln(rho) and ln(u).  SESAME-style (SESAME, ANEOS, SS08, CMS19,
 * CD21): u, P, c, s on an explicit (rho, T) grid.
 *
 * The readers only parse and validate: every value is kept exactly as written
 * (SI units, double precision), nothing is repaired, logged or clipped.  A
 * malformed file throws eoskit::Error; physically suspicious but well-formed
 * content (tension, non-monotonic u, inf entries, ...) is left in place and
 * reported by inspect_*(), so that the one place that repairs tables can
 * apply a single documented policy.  See doc/tables.md. */
#ifndef EOSKIT_TABLES_TABLE_READER_HPP
#define EOSKIT_TABLES_TABLE_READER_HPP

#include <string>
#include <vector>

namespace eoskit {
namespace tables {

/* Number of '#' header lines each format starts with. */
constexpr int kHm80HeaderLines = 11;
constexpr int kSesameHeaderLines = 12;

/* A table's header, version_date and grid sizes must lie in its first
 * kProbeBytes, and the whole file may hold at most kMaxBytesPerValue bytes
 * per value the grid sizes call for (the real tables take 15-16): both are
 * checked before the body is read, so that a file that is not this table
 * is refused without reading it. */
constexpr unsigned long kProbeBytes = 1UL << 20;
constexpr unsigned long kMaxBytesPerValue = 64;

/* Largest accepted number of grid points along one axis.  The real tables
 * have at most a few hundred; anything beyond this is a corrupt count. */
constexpr long kMaxAxisPoints = 100000;

/* Thresholds of inspect_*(): a pressure above kImplausiblePressure (Pa) is
 * not physical for any planetary material, and a pressure that differs from
 * both of its T- (or u-) neighbours by more than kIsolatedJumpFactor is a
 * single bad entry, not a phase boundary. */
constexpr double kImplausiblePressure = 1e30;
constexpr double kIsolatedJumpFactor = 1e6;

struct Hm80Table {
  std::string path;
  long version_date = 0;
  int num_rho = 0, num_u = 0;
  /* Natural logs of rho (kg/m^3) and u (J/kg).  The grid includes both
   * endpoints, as in SWIFT's hm80.h: ln rho_i = log_rho_min + i*log_rho_step
   * with log_rho_step = (log_rho_max - log_rho_min) / (num_rho - 1). */
  double log_rho_min = 0, log_rho_max = 0, log_u_min = 0, log_u_max = 0;
  double log_rho_step = 0, log_u_step = 0;
  /* Pressure (Pa) and temperature (K), index [i_rho * num_u + i_u]. */
  std::vector<double> P, T;
};

struct SesameTable {
  std::string path;
  long version_date = 0;
  int num_rho = 0, num_T = 0;
  /* Axes as written, including the rho = 0 / T = 0 placeholder entries that
   * most SESAME-style files start with (SWIFT skips the first entry of each
   * axis when it loads a table; these readers keep everything). */
  std::vector<double> rho, T;  /* kg/m^3, K */
  std::vector<long> rho_line;  /* the 1-based line of each rho (for messages) */
  /* u (J/kg), P (Pa), c (m/s), s (J/K/kg), index [i_rho * num_T + i_T],
   * whatever the order in the file (which is T outer, rho inner). */
  std::vector<double> u, P, c, s;
};

/* One kind of defect: how many entries (or T-steps, or rows) show it and
 * where the first one is, scanning i_rho outer and i_T inner. */
struct Defect {
  long count = 0;
  int i_rho = -1; /* -1 while count == 0 */
  int i_T = -1;   /* i_u for HM80; for step kinds the upper point of the step;
                     -1 for the per-row kind c_independent_of_T */
};

struct TableDefects {
  std::string path;
  std::string format; /* "HM80" or "SESAME" */
  int num_rho = 0;
  int num_T = 0; /* num_u for HM80 */

  /* Both formats. */
  Defect non_finite;       /* NaN or +-inf in any data column */
  Defect P_non_positive;   /* P <= 0 (tension or missing data) */
  Defect P_too_large;      /* P > kImplausiblePressure */
  Defect P_isolated_drop;  /* 0 < P < both neighbours / kIsolatedJumpFactor */
  Defect P_isolated_spike; /* P > both (positive) neighbours * factor */

  /* SESAME-style only; steps are between T[i_T-1] and T[i_T] at fixed rho. */
  Defect u_non_positive;     /* u <= 0 (SWIFT cannot take its log) */
  Defect u_decreasing;       /* u[i_T] < u[i_T-1]: u falls with T */
  Defect u_flat;             /* u[i_T] == u[i_T-1]: u not strictly rising */
  Defect c_non_positive;     /* c <= 0 (often a -1e-7 "no data" marker) */
  Defect c_decreasing;       /* c[i_T] < c[i_T-1] */
  Defect c_independent_of_T; /* rows (count) whose c > 0 is the same at all T */
  Defect s_non_positive;     /* s <= 0 (e.g. an entropy column of zeros) */

  /* HM80 only; steps are between u[i_u-1] and u[i_u] at fixed rho. */
  Defect P_decreasing;    /* P falls with u, against (dP/du)_rho > 0 */
  Defect T_non_positive;  /* T <= 0 (no data) */
  Defect T_decreasing;    /* T falls with u */

  /* One kind of defect with what summary() says of it: the field's name
   * ("P_non_positive"), the description ("P <= 0"), and the count it is a
   * share of (`of` values, entries, steps or rows, named by `unit`). */
  struct Kind {
    const char *name;
    const char *description;
    const Defect *defect;
    long of;
    const char *unit;
  };
  /* The kinds of this table's format, in summary() order (found or not). */
  std::vector<Kind> kinds() const;

  /* True when no defect of any kind was found. */
  bool clean() const;
  /* One line per defect kind found (count, share, first location), or a
   * single "no defects" line; starts with the file name and grid size. */
  std::string summary() const;
};

/* Reads an HM80 table.  expected_version_date 0 accepts any version;
 * otherwise a different version_date throws EOS_EVERSION.  Every other
 * problem throws EOS_EFILE (cannot open/read) or EOS_EPARSE, with the file
 * name, the 1-based line, what was found and what was expected. */
Hm80Table read_hm80_table(const std::string &path, long expected_version_date);

/* Reads a SESAME-style table; same conventions as read_hm80_table.  A NaN or
 * inf in the axes is an error; in the u, P, c, s data it is kept as read and
 * counted by inspect_sesame_table(). */
SesameTable read_sesame_table(const std::string &path,
                              long expected_version_date);

/* Report only: the table is not modified.  Throws EOS_EINVAL if the table's
 * array sizes do not match its dimensions. */
TableDefects inspect_sesame_table(const SesameTable &table);
TableDefects inspect_hm80_table(const Hm80Table &table);

}  // namespace tables
}  // namespace eoskit

#endif /* EOSKIT_TABLES_TABLE_READER_HPP */
