/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the parts the two planetary table-family builders (HM80 and
 * SESAME-style) share (private to the library).
 *   table_repair.cpp       the repair helpers and the verbose report
 *   sesame_build.cpp       SESAME-style: read, repair, SWIFT's preparation
 *   hm80_build.cpp         HM80: read, repair, SWIFT's grid, isentropes
 *   sesame_index.cpp       the O(1) density map and log c of sesame.h
 *   sesame_resample.cpp    the optional resampled grid
 *   table_build_cache.cpp  the HDF5 cache entries of both families
 * See doc/table_families.md. */
#ifndef EOSKIT_PLANETARY_TABLE_BUILD_HPP
#define EOSKIT_PLANETARY_TABLE_BUILD_HPP

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "builders.hpp"
#include "eos/error.hpp"
#include "tables/table_reader.hpp"

namespace eoskit::planetary::tab {

struct SesameStorage : MaterialStorage {
  std::vector<float> log_rho, log_T, log_u, P, log_P, c, s, log_c;
  /* The O(1) index maps of sesame.h. */
  std::vector<unsigned short> idx_rho;
  /* The optional resampled grid (not cached: built after loading). */
  SesameResampled resampled;
};

struct Hm80Storage : MaterialStorage {
  std::vector<float> log_P, log_T, isen_log_u, isen_s;
};

/* Counts of the repairs a build applied, for the verbose report. */
struct RepairLog {
  std::vector<std::pair<std::string, long>> items;
  void add(const std::string &what, long n) {
    if (n > 0) items.emplace_back(what, n);
  }
  std::string str() const {
    if (items.empty()) return "none";
    std::string out;
    for (const auto &it : items)
      out += (out.empty() ? "" : "; ") + it.first + ": " + std::to_string(it.second);
    return out;
  }
};

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/* An entry is "isolated" when it differs from both positive neighbours along
 * the row by more than tables::kIsolatedJumpFactor (the reader's rule). */
bool isolated_jump(double prev, double here, double next);

/* Replaces the entries flagged bad in one row of n values by interpolation
 * between the nearest good neighbours (in log when both are positive and
 * use_log), at abscissae x; one-sided: copies the nearest good value.
 * Returns the number replaced (a row with no good entry is left alone). */
long fill_row(double *v, const char *bad, const double *x, int n, bool use_log);

/* Reads a table; a reader error is rethrown (same status) with the material
 * and the parameter key in front, so that the message names key and path. */
template <class Table, class Reader>
Table read_named(const BuildContext &ctx, const std::string &path, Reader reader) {
  try {
    return reader(path, ctx.entry.version_date);
  } catch (const Error &e) {
    throw Error(e.status(), std::string("material ") + std::to_string(ctx.entry.id) + " (" +
                                ctx.entry.name + "), table key EoS:planetary_" + ctx.entry.key +
                                "_table_file = '" + path + "': " + e.what());
  }
}

/* The verbose report of a build from text (nothing unless ctx.verbose). */
void report(const BuildContext &ctx, const std::string &path, const tables::TableDefects &d,
            const RepairLog &log, double t_read, double t_total);

/* Fills the density map and log c of a prepared SESAME table. */
void build_sesame_index(SesameStorage &st, SESAME_params &out);

/* A prepared table from its text file (no cache). */
std::unique_ptr<SesameStorage> sesame_from_text(const BuildContext &ctx, const std::string &path,
                                                SESAME_params &out);
std::unique_ptr<Hm80Storage> hm80_from_text(const BuildContext &ctx, const std::string &path,
                                            HM80_params &out);

/* The part of a table material's domain both table families share, from
 * its rho and u range (already in d) and its inverse search ranges
 * (log_rho_lo..hi, log_u_lo..hi of the params): table edges = the ranges,
 * clamps = the search ranges, rho(P, u) within a factor 10 of rho_ref. */
template <class Params>
void set_table_domain(MaterialDomain &d, const Params &t) {
  d.has_rho_table = d.has_u_table = true;
  d.trho_lo = d.rho_lo;
  d.trho_hi = d.rho_hi;
  d.tu_lo = d.u_lo;
  d.tu_hi = d.u_hi;
  d.has_rho_clamp = d.has_u_clamp = true;
  d.rho_Pu_factor10 = true;
  d.crho_lo = std::exp(double(t.log_rho_lo));
  d.crho_hi = std::exp(double(t.log_rho_hi));
  d.cu_lo = std::exp(double(t.log_u_lo));
  d.cu_hi = std::exp(double(t.log_u_hi));
}

/* The table of ctx located (locate_table), then loaded from the HDF5 cache
 * when ctx has one and its entry is valid, else built from the text (and
 * stored in the cache). */
std::unique_ptr<MaterialStorage> cached_sesame(const BuildContext &ctx, SESAME_params &out);
std::unique_ptr<MaterialStorage> cached_hm80(const BuildContext &ctx, HM80_params &out);

}  // namespace eoskit::planetary::tab

#endif /* EOSKIT_PLANETARY_TABLE_BUILD_HPP */
