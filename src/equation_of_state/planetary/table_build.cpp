/* eoskit: builders of the two planetary table families (HM80 and
 * SESAME-style): read (tables::read_*_table), detect defects
 * (tables::inspect_*), repair with one documented policy per defect, apply
 * SWIFT's preparation, convert to internal units and precompute what the
 * kernels of hm80.h / sesame.h need.  See doc/table_families.md. */
#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "builders.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "equation_of_state.h"
#include "registry.hpp"
#include "swift_soundspeed.hpp"
#include "tables/cache_schema.hpp"
#include "tables/table_cache.hpp"
#include "tables/table_reader.hpp"

namespace eoskit::planetary {

namespace {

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

/* Cells of the density map per table knot: the lookup is one step in a
 * cell with at most one knot, a binary search over the cell's knots
 * otherwise.  More cells mean fewer crowded cells but larger maps, which
 * random lookups then miss in the cache; 4 was the fastest measured.  (The
 * rows use sesame_find_branchless: their knots crowd too much for maps.) */
constexpr int kIndexCellsPerKnot = 4;

/* The map of a non-decreasing array a[n] (n >= 2) for sesame_find_map:
 * n_map uniform cells spanning [a[1], a[n-2]] (the end knots are often far
 * outliers, e.g. SWIFT's u_tiny floor); map[k] (k <= n_map) is the
 * bracketing index at the lower edge of cell k, clamped to [0, n-2]. */
void build_index_map(const float *a, int n, int n_map, float &x0, float &inv,
                     unsigned short *map) {
  const float lo = n > 3 ? a[1] : a[0], hi = n > 3 ? a[n - 2] : a[n - 1];
  x0 = lo;
  inv = (hi > lo) ? (float)((double)n_map / ((double)hi - (double)lo)) : 0.f;
  if (!std::isfinite(inv)) inv = 0.f;
  int i = 0;
  for (int k = 0; k <= n_map; ++k) {
    const double edge = inv > 0 ? (double)lo + (double)k / (double)inv : (double)lo;
    while (i + 1 < n - 1 && (double)a[i + 1] <= edge) ++i;
    map[k] = (unsigned short)i;
  }
}

/* Fills the density map and log c of a prepared SESAME table. */
void build_sesame_index(SesameStorage &st, SESAME_params &out) {
  const int nr = out.num_rho, nT = out.num_T;
  st.log_c.resize((size_t)nr * nT);
  for (size_t k = 0; k < st.log_c.size(); ++k)
    st.log_c[k] = st.c[k] > 0 ? logf(st.c[k]) : -HUGE_VALF;
  out.log_c = st.log_c.data();
  if (nr > 65535 || nT > 65535 || nr < 2 || nT < 2) return; /* binary search */
  const int n_rho = kIndexCellsPerKnot * nr;
  st.idx_rho.resize(n_rho + 1);
  build_index_map(st.log_rho.data(), nr, n_rho, out.idx_rho_x0, out.idx_rho_inv,
                  st.idx_rho.data());
  out.idx_n_rho = n_rho;
  out.idx_rho = st.idx_rho.data();
}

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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/* An entry is "isolated" when it differs from both positive neighbours along
 * the row by more than tables::kIsolatedJumpFactor (the reader's rule). */
bool isolated_jump(double prev, double here, double next) {
  if (!(prev > 0) || !(next > 0) || !(here > 0)) return false;
  const double k = tables::kIsolatedJumpFactor;
  return (here > prev * k && here > next * k) || (here * k < prev && here * k < next);
}

/* Replaces the entries flagged bad in one row of n values by interpolation
 * between the nearest good neighbours (in log when both are positive and
 * use_log), at abscissae x; one-sided: copies the nearest good value.
 * Returns the number replaced (a row with no good entry is left alone). */
long fill_row(double *v, const char *bad, const double *x, int n, bool use_log) {
  long fixed = 0;
  for (int j = 0; j < n; ++j) {
    if (!bad[j]) continue;
    int lo = j - 1, hi = j + 1;
    while (lo >= 0 && bad[lo]) --lo;
    while (hi < n && bad[hi]) ++hi;
    if (lo < 0 && hi >= n) continue;
    double val;
    if (lo < 0) {
      val = v[hi];
    } else if (hi >= n) {
      val = v[lo];
    } else {
      const double t = (x[hi] != x[lo]) ? (x[j] - x[lo]) / (x[hi] - x[lo]) : 0.5;
      if (use_log && v[lo] > 0 && v[hi] > 0)
        val = std::exp(std::log(v[lo]) + t * (std::log(v[hi]) - std::log(v[lo])));
      else
        val = v[lo] + t * (v[hi] - v[lo]);
    }
    v[j] = val;
    ++fixed;
  }
  return fixed;
}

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

void report(const BuildContext &ctx, const std::string &path, const tables::TableDefects &d,
            const RepairLog &log, double t_read, double t_total) {
  if (!ctx.verbose) return;
  std::fprintf(stderr, "eoskit: material %d (%s): table %s read in %.1f ms, built in %.1f ms\n",
               ctx.entry.id, ctx.entry.name, path.c_str(), 1e3 * t_read, 1e3 * t_total);
  std::fprintf(stderr, "eoskit:   defects found: %s\n", d.summary().c_str());
  std::fprintf(stderr, "eoskit:   repairs applied: %s\n", log.str().c_str());
}

}  // namespace

/* ------------------------------------------------------------------------ */
/* SESAME-style                                                              */
/* ------------------------------------------------------------------------ */

static std::unique_ptr<SesameStorage> sesame_from_text(const BuildContext &ctx,
                                                        const std::string &path,
                                                        SESAME_params &out) {
  const auto t0 = std::chrono::steady_clock::now();
  tables::SesameTable t =
      read_named<tables::SesameTable>(ctx, path, tables::read_sesame_table);
  const double t_read = seconds_since(t0);
  const tables::TableDefects defects = tables::inspect_sesame_table(t);
  const int nr = t.num_rho, nT = t.num_T;
  const size_t N = (size_t)nr * nT;
  RepairLog log;

  /* 1. Non-finite entries and implausible pressures: interpolated along T
   *    from the nearest good neighbours of the same row. */
  {
    std::vector<char> bad(nT);
    long n_u = 0, n_P = 0, n_c = 0, n_s = 0;
    for (int i = 0; i < nr; ++i) {
      const size_t r = (size_t)i * nT;
      auto fix = [&](std::vector<double> &col, bool use_log, bool pressure) {
        for (int j = 0; j < nT; ++j) {
          const double v = col[r + j];
          bool b = !std::isfinite(v);
          if (pressure && !b) {
            b = v > tables::kImplausiblePressure;
            if (!b && j > 0 && j + 1 < nT)
              b = isolated_jump(col[r + j - 1], v, col[r + j + 1]);
          }
          bad[j] = b;
        }
        return fill_row(col.data() + r, bad.data(),
                        t.T.data(), nT, use_log);
      };
      n_u += fix(t.u, true, false);
      n_P += fix(t.P, true, true);
      n_c += fix(t.c, true, false);
      n_s += fix(t.s, false, false);
    }
    log.add("non-finite u interpolated", n_u);
    log.add("non-finite/implausible P interpolated", n_P);
    log.add("non-finite c interpolated", n_c);
    log.add("non-finite s interpolated", n_s);
  }

  /* 2. SWIFT's preparation, in float as SWIFT does it. */
  std::vector<float> rho(nr), T(nT), u(N), P(N), c(N);
  for (int i = 0; i < nr; ++i) rho[i] = (float)t.rho[i];
  for (int j = 0; j < nT; ++j) T[j] = (float)t.T[j];
  long n_c_big = 0;
  for (size_t k = 0; k < N; ++k) {
    u[k] = (float)t.u[k];
    P[k] = (float)t.P[k];
    /* A sound speed beyond the float range (CMS19 H has 1.6e40 m/s) would
     * be +inf, and log c with it: clamped, so every prepared value is
     * finite (the HDF5 cache rejects non-finite arrays). */
    c[k] = (float)std::min(t.c[k], (double)FLT_MAX);
    n_c_big += t.c[k] > (double)FLT_MAX;
  }
  log.add("c beyond the float range clamped to FLT_MAX", n_c_big);
  if (rho[0] == 0) rho[0] = (float)(rho[1] * 1e-5);
  if (T[0] == 0) T[0] = (float)(T[1] * 1e-5);
  float u_tiny = FLT_MAX, P_tiny = FLT_MAX, c_tiny = FLT_MAX;
  long n_u_mono = 0;
  for (int i = 0; i < nr; ++i) {
    for (int j = nT - 1; j > 0; --j) {
      const size_t k = (size_t)i * nT + j;
      if (u[k] < u[k - 1]) {
        u[k - 1] = u[k];
        ++n_u_mono;
      }
      if (u[k] < u_tiny && u[k] > 0) u_tiny = u[k];
      if (P[k] < P_tiny && P[k] > 0) P_tiny = P[k];
      if (c[k] < c_tiny && c[k] > 0) c_tiny = c[k];
    }
  }
  log.add("u lowered to force monotone u(T) (SWIFT)", n_u_mono);
  const bool no_positive_P = P_tiny == FLT_MAX, no_positive_c = c_tiny == FLT_MAX;
  u_tiny *= 1e-3f;
  P_tiny *= 1e-3f;
  c_tiny *= 1e-3f;
  long n_u_floor = 0, n_P_floor = 0;
  for (size_t k = 0; k < N; ++k) {
    if (u[k] <= 0) {
      u[k] = u_tiny;
      ++n_u_floor;
    }
    if (P[k] <= 0) {
      P[k] = no_positive_P ? 1e-3f : P_tiny;
      ++n_P_floor;
    }
  }
  log.add("u <= 0 set to 1e-3 x smallest positive (SWIFT)", n_u_floor);
  log.add("P <= 0 set to 1e-3 x smallest positive (SWIFT)", n_P_floor);

  /* 3. Entropy.  A column with no information (all entries equal, e.g. the
   *    all-zero column of SESAME 2140) is derived: s = 0 at the lowest T
   *    (third law) and ds = du/T at constant rho on the monotone u rows.
   *    Otherwise the table's s, forced non-decreasing along T the way SWIFT
   *    forces u (scan from high T down). */
  std::vector<double> s(N);
  {
    const auto mm = std::minmax_element(t.s.begin(), t.s.end());
    const bool undefined = *mm.first == *mm.second;
    if (undefined) {
      for (int i = 0; i < nr; ++i) {
        const size_t r = (size_t)i * nT;
        s[r] = 0;
        for (int j = 1; j < nT; ++j) {
          const double Ta = t.T[j - 1], Tb = t.T[j];
          const double du = std::max(0.0, (double)u[r + j] - (double)u[r + j - 1]);
          const double inv_T = (Ta > 0) ? std::log(Tb / Ta) / (Tb - Ta) : 2.0 / Tb;
          s[r + j] = s[r + j - 1] + du * inv_T;
        }
      }
      log.add("s column without information: derived from ds = du/T, entries", (long)N);
    } else {
      long n_s_mono = 0;
      for (size_t k = 0; k < N; ++k) s[k] = t.s[k];
      for (int i = 0; i < nr; ++i)
        for (int j = nT - 1; j > 0; --j) {
          const size_t k = (size_t)i * nT + j;
          if (s[k] < s[k - 1]) {
            s[k - 1] = s[k];
            ++n_s_mono;
          }
        }
      log.add("s lowered to force monotone s(T)", n_s_mono);
    }
  }

  /* 4. Internal units (SWIFT adds logf of the factor to the logs). */
  const UnitSystem &U = ctx.units;
  const float dlog_rho = (float)std::log(U.from_si(eos_quantity_density));
  const float dlog_T = (float)std::log(U.from_si(eos_quantity_temperature));
  const float dlog_u = (float)std::log(U.from_si(eos_quantity_specific_energy));
  const double fP = U.from_si(eos_quantity_pressure), fc = U.from_si(eos_quantity_velocity);
  const double fs = U.from_si(eos_quantity_specific_entropy);

  auto st = std::make_unique<SesameStorage>();
  st->log_rho.resize(nr);
  st->log_T.resize(nT);
  st->log_u.resize(N);
  st->P.resize(N);
  st->log_P.resize(N);
  st->c.resize(N);
  st->s.resize(N);
  for (int i = 0; i < nr; ++i) st->log_rho[i] = logf(rho[i]) + dlog_rho;
  for (int j = 0; j < nT; ++j) st->log_T[j] = logf(T[j]) + dlog_T;
  for (size_t k = 0; k < N; ++k) {
    st->log_u[k] = logf(u[k]) + dlog_u;
    st->P[k] = (float)(P[k] * fP);
    st->log_P[k] = logf(st->P[k]);
    st->c[k] = (float)std::min((double)c[k] * fc, (double)FLT_MAX);
    st->s[k] = (float)(s[k] * fs);
  }
  for (int i = 1; i < nr; ++i)
    if (!(st->log_rho[i] > st->log_rho[i - 1]))
      throw Error(EOS_EPARSE, path + ": densities " + std::to_string(i - 1) + " and " +
                                  std::to_string(i) + " are equal in single precision");

  out = SESAME_params{};
  out.num_rho = nr;
  out.num_T = nT;
  out.log_rho = st->log_rho.data();
  out.log_T = st->log_T.data();
  out.log_u = st->log_u.data();
  out.P = st->P.data();
  out.log_P = st->log_P.data();
  out.c = st->c.data();
  out.s = st->s.data();
  out.P_tiny = (float)((no_positive_P ? 1e-3f : P_tiny) * fP);
  out.c_tiny = (float)((no_positive_c ? 1e-3 : (double)c_tiny) * fc);
  if (!(out.c_tiny > 0)) out.c_tiny = FLT_MIN;
  const auto umm = std::minmax_element(st->log_u.begin(), st->log_u.end());
  out.log_u_lo = std::max(*umm.first - 10.f, SESAME_LOG_MIN);
  out.log_u_hi = std::min(*umm.second + 10.f, SESAME_LOG_MAX);
  out.log_rho_lo = st->log_rho.front();
  out.log_rho_hi = st->log_rho.back();
  build_sesame_index(*st, out);
  report(ctx, path, defects, log, t_read, seconds_since(t0));
  return st;
}

/* ------------------------------------------------------------------------ */
/* HM80                                                                      */
/* ------------------------------------------------------------------------ */

static std::unique_ptr<Hm80Storage> hm80_from_text(const BuildContext &ctx,
                                                   const std::string &path, HM80_params &out) {
  const auto t0 = std::chrono::steady_clock::now();
  tables::Hm80Table t = read_named<tables::Hm80Table>(ctx, path, tables::read_hm80_table);
  const double t_read = seconds_since(t0);
  const tables::TableDefects defects = tables::inspect_hm80_table(t);
  const int nr = t.num_rho, nu = t.num_u;
  const size_t N = (size_t)nr * nu;
  RepairLog log;
  std::vector<double> ju(nu);
  for (int j = 0; j < nu; ++j) ju[j] = j; /* uniform in log u */

  /* 1. P: non-finite, P <= 0, implausible or isolated entries interpolated
   *    (in log) along u from the nearest good neighbours.  P falling with u
   *    (HM80_HHe) is kept: it is SWIFT's P. */
  {
    std::vector<char> bad(nu);
    long n = 0;
    for (int i = 0; i < nr; ++i) {
      double *row = t.P.data() + (size_t)i * nu;
      for (int j = 0; j < nu; ++j) {
        const double v = row[j];
        bad[j] = !std::isfinite(v) || v <= 0 || v > tables::kImplausiblePressure ||
                 (j > 0 && j + 1 < nu && isolated_jump(row[j - 1], v, row[j + 1]));
      }
      n += fill_row(row, bad.data(), ju.data(), nu, true);
    }
    log.add("bad P interpolated", n);
    for (double v : t.P)
      if (!(v > 0) || !std::isfinite(v))
        throw Error(EOS_EPARSE, path + ": a whole density row has no usable pressure");
  }

  /* 2. T: entries T <= 0 ("no data") or non-finite are filled in log T along
   *    u: interpolated between good neighbours, extrapolated linearly from
   *    the two nearest good entries at the row ends with d ln T / d ln u
   *    clamped to [0, 1] (T at most proportional to u), copied from
   *    the nearest row for rows without data; then T is forced non-decreasing
   *    in u (scan from high u down). */
  std::vector<double> lT(N);
  /* Largest extrapolation slope d ln T / d j: one grid step in ln u, i.e.
   * T at most proportional to u (constant c_v) beyond the data. */
  const double out_du = (t.log_u_max - t.log_u_min) / (nu - 1);
  {
    long n_fill = 0, n_mono = 0, n_rows = 0;
    std::vector<char> row_ok(nr, 0);
    for (int i = 0; i < nr; ++i) {
      const size_t r = (size_t)i * nu;
      std::vector<int> good;
      for (int j = 0; j < nu; ++j)
        if (std::isfinite(t.T[r + j]) && t.T[r + j] > 0) good.push_back(j);
      if (good.empty()) continue;
      row_ok[i] = 1;
      for (int j = 0; j < nu; ++j) {
        if (std::isfinite(t.T[r + j]) && t.T[r + j] > 0) {
          lT[r + j] = std::log(t.T[r + j]);
          continue;
        }
        ++n_fill;
        const auto it = std::lower_bound(good.begin(), good.end(), j);
        auto lg = [&](int jj) { return std::log(t.T[r + jj]); };
        if (it != good.begin() && it != good.end()) {
          const int a = *(it - 1), b = *it;
          lT[r + j] = lg(a) + (lg(b) - lg(a)) * (j - a) / double(b - a);
        } else if (good.size() == 1) {
          lT[r + j] = lg(good[0]);
        } else if (it == good.begin()) { /* below the first good entry */
          const int a = good[0], b = good[1];
          const double slope = std::clamp((lg(b) - lg(a)) / (b - a), 0.0, (double)out_du);
          lT[r + j] = lg(a) - slope * (a - j);
        } else { /* above the last good entry */
          const int a = good[good.size() - 2], b = good.back();
          const double slope = std::clamp((lg(b) - lg(a)) / (b - a), 0.0, (double)out_du);
          lT[r + j] = lg(b) + slope * (j - b);
        }
      }
    }
    for (int i = 0; i < nr; ++i) {
      if (row_ok[i]) continue;
      int src = -1;
      for (int d = 1; d < nr && src < 0; ++d) {
        if (i - d >= 0 && row_ok[i - d]) src = i - d;
        else if (i + d < nr && row_ok[i + d]) src = i + d;
      }
      if (src < 0) throw Error(EOS_EPARSE, path + ": no positive temperature in the T block");
      std::copy(lT.begin() + (size_t)src * nu, lT.begin() + (size_t)(src + 1) * nu,
                lT.begin() + (size_t)i * nu);
      ++n_rows;
      n_fill += nu;
    }
    for (int i = 0; i < nr; ++i)
      for (int j = nu - 1; j > 0; --j) {
        const size_t k = (size_t)i * nu + j;
        if (lT[k] < lT[k - 1]) {
          lT[k - 1] = lT[k];
          ++n_mono;
        }
      }
    log.add("T <= 0 or non-finite filled (log-linear along u)", n_fill);
    log.add("rows without T copied from the nearest row", n_rows);
    log.add("T lowered to force monotone T(u)", n_mono);
  }

  /* 3. SWIFT's grid and log P, in float; internal units. */
  const UnitSystem &U = ctx.units;
  const float dlog_rho = (float)std::log(U.from_si(eos_quantity_density));
  const float dlog_u = (float)std::log(U.from_si(eos_quantity_specific_energy));
  const float dlog_P = (float)std::log(U.from_si(eos_quantity_pressure));
  const float dlog_T = (float)std::log(U.from_si(eos_quantity_temperature));
  const float lr_min = (float)t.log_rho_min, lr_max = (float)t.log_rho_max;
  const float lu_min = (float)t.log_u_min, lu_max = (float)t.log_u_max;

  auto st = std::make_unique<Hm80Storage>();
  st->log_P.resize(N);
  st->log_T.resize(N);
  for (size_t k = 0; k < N; ++k) {
    st->log_P[k] = logf((float)t.P[k]) + dlog_P;
    st->log_T[k] = (float)lT[k] + dlog_T;
  }
  out = HM80_params{};
  out.num_rho = nr;
  out.num_u = nu;
  out.log_rho_step = (lr_max - lr_min) / (nr - 1);
  out.log_u_step = (lu_max - lu_min) / (nu - 1);
  out.inv_log_rho_step = 1.f / out.log_rho_step;
  out.inv_log_u_step = 1.f / out.log_u_step;
  out.log_rho_min = lr_min + dlog_rho;
  out.log_u_min = lu_min + dlog_u;
  /* hm80_locate scales log inputs clamped to +-1e4 into cell indices, which
   * must stay far inside the int range. */
  if ((1e4f + std::fabs(out.log_rho_min)) * out.inv_log_rho_step > 1e9f ||
      (1e4f + std::fabs(out.log_u_min)) * out.inv_log_u_step > 1e9f)
    throw Error(EOS_EPARSE, path + ": grid steps too fine (log rho step " +
                                std::to_string(out.log_rho_step) + ", log u step " +
                                std::to_string(out.log_u_step) + "; at least 1e-5 expected)");
  out.log_P = st->log_P.data();
  out.log_T = st->log_T.data();
  out.log_u_lo = std::max(out.log_u_min - 10.f, HM80_LOG_MIN);
  out.log_u_hi = std::min(lu_max + dlog_u + 10.f, HM80_LOG_MAX);
  out.log_rho_lo = out.log_rho_min;
  out.log_rho_hi = lr_max + dlog_rho;
  {
    double m = HUGE_VAL;
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nu; ++j)
        m = std::min(m, 0.5 * (st->log_P[(size_t)i * nu + j] -
                               (out.log_rho_min + i * out.log_rho_step)));
    out.c_min = (float)std::max(1e-3 * std::exp(m), (double)FLT_MIN);
  }

  /* 4. Isentropes du/dln(rho) = P/rho, RK4 with 8 steps per grid row, from
   *    the lowest-density row.  Start points: the grid u values of row 0 and
   *    below them (same spacing) until the isentrope arrives below u_min at
   *    the highest density, or no longer moves there (converged onto the
   *    cold curve), or 2 num_u extra start points.  Labels: s = 0 at
   *    (rho_min, u_min), ds = du/T along row 0 (Simpson in log u). */
  {
    const int sub = 8;
    const float rho0 = std::exp(out.log_rho_min);
    /* The density-only parts of the RK4 stages (x, x + h/2, x + h of every
     * substep), the same for all isentropes: ln rho as the kernel computes
     * it and e^-x.  P is then exactly HM80_pressure_from_internal_energy. */
    const double h = (double)out.log_rho_step / sub;
    struct Stage {
      float rho, log_rho;
      double exp_mx;
    };
    std::vector<Stage> stage(3 * (size_t)(nr - 1) * sub);
    for (int i = 0; i + 1 < nr; ++i) {
      const double x0 = out.log_rho_min + (double)i * out.log_rho_step;
      for (int k = 0; k < sub; ++k) {
        const double x = x0 + k * h, xs[3] = {x, x + h / 2, x + h};
        for (int q = 0; q < 3; ++q) {
          Stage &g = stage[3 * ((size_t)i * sub + k) + q];
          g.rho = (float)std::exp(xs[q]);
          g.log_rho = hm80_log_input(g.rho);
          g.exp_mx = std::exp(-xs[q]);
        }
      }
    }
    auto integrate = [&](double log_u0, std::vector<float> &row) {
      row.resize(nr);
      double uu = std::exp(log_u0);
      row[0] = (float)log_u0;
      for (int i = 0; i + 1 < nr; ++i) {
        for (int k = 0; k < sub; ++k) {
          const Stage *g = &stage[3 * ((size_t)i * sub + k)];
          auto f = [&](const Stage &st, double v) {
            const float uf = (float)v;
            const float P = (uf > 0.f && st.rho > 0.f)
                                ? hm80_exp(hm80_log_P(&out, st.log_rho, hm80_log_input(uf)))
                                : 0.f;
            return (double)P * st.exp_mx;
          };
          const double k1 = f(g[0], uu), k2 = f(g[1], uu + h / 2 * k1);
          const double k3 = f(g[1], uu + h / 2 * k2), k4 = f(g[2], uu + h * k3);
          uu += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        row[i + 1] = (float)std::log(std::min(uu, (double)FLT_MAX));
      }
    };
    std::vector<std::vector<float>> below, above(nu);
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < nu; ++k) integrate(out.log_u_min + (double)k * out.log_u_step, above[k]);
    for (int k = 1; k <= 2 * nu; ++k) {
      const double lu0 = out.log_u_min - (double)k * out.log_u_step;
      if (lu0 < out.log_u_lo) break;
      std::vector<float> row;
      integrate(lu0, row);
      /* Done when it arrives below u_min at rho_max, or when the isentropes
       * have converged there (the cold curve: lower starts add nothing). */
      const float prev_top = below.empty() ? above[0][nr - 1] : below.back()[nr - 1];
      const bool done = row[nr - 1] <= out.log_u_min ||
                        row[nr - 1] > prev_top - 0.01f * out.log_u_step;
      below.push_back(std::move(row));
      if (done) break;
    }
    const int ns = (int)(below.size() + above.size());
    st->isen_log_u.resize((size_t)ns * nr);
    std::vector<double> start(ns);
    int j = 0;
    for (auto it = below.rbegin(); it != below.rend(); ++it, ++j) {
      std::copy(it->begin(), it->end(), st->isen_log_u.begin() + (size_t)j * nr);
      start[j] = (*it)[0];
    }
    for (auto &row : above) {
      std::copy(row.begin(), row.end(), st->isen_log_u.begin() + (size_t)j * nr);
      start[j] = row[0];
      ++j;
    }
    const int j0 = (int)below.size(); /* s = 0 here */
    auto u_over_T = [&](double lu) {
      const double T = HM80_temperature_from_internal_energy(rho0, (float)std::exp(lu), &out);
      return std::exp(lu) / std::max(T, 1e-300);
    };
    std::vector<double> s(ns, 0.0);
    for (int k = j0 + 1; k < ns; ++k) {
      const double a = start[k - 1], b = start[k];
      s[k] = s[k - 1] + (b - a) / 6 * (u_over_T(a) + 4 * u_over_T(0.5 * (a + b)) + u_over_T(b));
    }
    for (int k = j0 - 1; k >= 0; --k) {
      const double a = start[k], b = start[k + 1];
      s[k] = s[k + 1] - (b - a) / 6 * (u_over_T(a) + 4 * u_over_T(0.5 * (a + b)) + u_over_T(b));
    }
    st->isen_s.resize(ns);
    long n_label = 0, n_cross = 0;
    for (int k = 0; k < ns; ++k) {
      float v = (float)s[k];
      if (k > 0 && !(v > st->isen_s[k - 1])) {
        v = std::nextafter(st->isen_s[k - 1], FLT_MAX);
        ++n_label;
      }
      st->isen_s[k] = v;
    }
    for (int k = 1; k < ns; ++k)
      for (int i = 0; i < nr; ++i) {
        float &v = st->isen_log_u[(size_t)k * nr + i];
        const float prev = st->isen_log_u[(size_t)(k - 1) * nr + i];
        if (!(v > prev)) {
          v = std::nextafter(prev, FLT_MAX);
          ++n_cross;
        }
      }
    log.add("isentrope labels made strictly increasing", n_label);
    log.add("isentrope crossings separated", n_cross);
    out.num_s = ns;
    out.isen_log_u = st->isen_log_u.data();
    out.isen_s = st->isen_s.data();
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit:   %d isentropes (%d below u_min at rho_min)\n", ns, j0);
  }
  report(ctx, path, defects, log, t_read, seconds_since(t0));
  return st;
}

/* ------------------------------------------------------------------------ */
/* The HDF5 cache (tables/table_cache.hpp): try to load, else build from     */
/* the text and store.                                                       */
/* ------------------------------------------------------------------------ */

namespace {

namespace C = tables::cache;
namespace CS = tables::cache_schema;

std::vector<C::Array> cache_arrays(SesameStorage &st) {
  namespace N = CS::sesame;
  return {C::array(N::log_rho, st.log_rho), C::array(N::log_T, st.log_T),
          C::array(N::log_u, st.log_u),     C::array(N::P, st.P),
          C::array(N::log_P, st.log_P),     C::array(N::c, st.c),
          C::array(N::s, st.s),             C::array(N::log_c, st.log_c, true),
          C::array(N::idx_rho, st.idx_rho)};
}
std::vector<C::Array> cache_arrays(Hm80Storage &st) {
  namespace N = CS::hm80;
  return {C::array(N::log_P, st.log_P), C::array(N::log_T, st.log_T),
          C::array(N::isen_log_u, st.isen_log_u), C::array(N::isen_s, st.isen_s)};
}

template <class T>
const T *ptr(const std::vector<T> &v) {
  return v.empty() ? nullptr : v.data();
}

void attach(SESAME_params &p, const SesameStorage &st) {
  p.log_rho = ptr(st.log_rho);
  p.log_T = ptr(st.log_T);
  p.log_u = ptr(st.log_u);
  p.P = ptr(st.P);
  p.log_P = ptr(st.log_P);
  p.c = ptr(st.c);
  p.s = ptr(st.s);
  p.log_c = ptr(st.log_c);
  p.idx_rho = ptr(st.idx_rho);
}
void attach(HM80_params &p, const Hm80Storage &st) {
  p.log_P = ptr(st.log_P);
  p.log_T = ptr(st.log_T);
  p.isen_log_u = ptr(st.isen_log_u);
  p.isen_s = ptr(st.isen_s);
}
void detach(SESAME_params &p) { attach(p, SesameStorage{}); }
void detach(HM80_params &p) { attach(p, Hm80Storage{}); }

bool increasing(const float *a, size_t n, bool strict) {
  for (size_t i = 1; i < n; ++i)
    if (strict ? !(a[i] > a[i - 1]) : !(a[i] >= a[i - 1])) return false;
  return true;
}

/* What a loaded SESAME entry must satisfy besides its checksums. */
bool valid(const SESAME_params &p, const SesameStorage &st, std::string &why) {
  const int nr = p.num_rho, nT = p.num_T;
  if (nr < 2 || nT < 2) return why = "table too small", false;
  const size_t N = (size_t)nr * nT;
  if (st.log_rho.size() != (size_t)nr || st.log_T.size() != (size_t)nT ||
      st.log_u.size() != N || st.P.size() != N || st.log_P.size() != N || st.c.size() != N ||
      st.s.size() != N || st.log_c.size() != N)
    return why = "array sizes do not match num_rho x num_T", false;
  if (!increasing(st.log_rho.data(), nr, true) || !increasing(st.log_T.data(), nT, false))
    return why = "density or temperature axis not increasing", false;
  for (int i = 0; i < nr; ++i)
    if (!increasing(st.log_u.data() + (size_t)i * nT, nT, false))
      return why = "u not monotone along T", false;
  for (size_t k = 0; k < N; ++k)
    if (!(st.P[k] > 0)) return why = "P not positive", false;
  if (st.idx_rho.empty()) {
    if (p.idx_n_rho) return why = "index map inconsistent", false;
    return true;
  }
  if (p.idx_n_rho < 1 || st.idx_rho.size() != (size_t)p.idx_n_rho + 1)
    return why = "index map size does not match", false;
  for (unsigned short v : st.idx_rho)
    if (v > nr - 2) return why = "density index map out of range", false;
  return true;
}

bool valid(const HM80_params &p, const Hm80Storage &st, std::string &why) {
  const int nr = p.num_rho, nu = p.num_u, ns = p.num_s;
  if (nr < 2 || nu < 2 || ns < 1) return why = "table too small", false;
  if (st.log_P.size() != (size_t)nr * nu || st.log_T.size() != (size_t)nr * nu ||
      st.isen_log_u.size() != (size_t)ns * nr || st.isen_s.size() != (size_t)ns)
    return why = "array sizes do not match num_rho, num_u, num_s", false;
  if (!(p.log_rho_step > 0) || !(p.log_u_step > 0) || !std::isfinite(p.log_rho_step) ||
      !std::isfinite(p.log_u_step))
    return why = "grid steps not positive", false;
  if (!increasing(st.isen_s.data(), ns, true)) return why = "isentrope labels not increasing", false;
  for (int i = 0; i < nr; ++i)
    for (size_t j = 0; j < (size_t)nu - 1; ++j)
      if (st.log_T[(size_t)i * nu + j + 1] < st.log_T[(size_t)i * nu + j])
        return why = "T not monotone along u", false;
  return true;
}

/* Load from the cache, else build from the text (and store). */
template <class Storage, class Params, class FromText>
std::unique_ptr<MaterialStorage> cached_build(const BuildContext &ctx, const char *family,
                                              Params &out, FromText from_text) {
  const std::string path = locate_table(ctx);
  if (ctx.cache_directory.empty()) return from_text(ctx, path, out);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string file = C::cache_file(ctx.cache_directory, ctx.entry.id);
  const std::string digest = C::file_digest(path);
  std::string why;
  if (digest.empty()) {
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: material %d (%s): cannot read %s for its cache key\n",
                   ctx.entry.id, ctx.entry.name, path.c_str());
    return from_text(ctx, path, out);
  }
  const std::string key = C::make_key(family, ctx.entry.id, sizeof(Params), ctx.units) +
                          ";version_date=" + std::to_string(ctx.entry.version_date) +
                          ";source=" + digest;
  {
    auto st = std::make_unique<Storage>();
    Params p{};
    if (C::load(file, key, &p, sizeof p, cache_arrays(*st), why) && valid(p, *st, why)) {
      attach(p, *st);
      out = p;
      if (ctx.verbose)
        std::fprintf(stderr, "eoskit: material %d (%s): loaded from cache %s in %.2f ms\n",
                     ctx.entry.id, ctx.entry.name, file.c_str(), 1e3 * seconds_since(t0));
      return st;
    }
  }
  if (ctx.verbose)
    std::fprintf(stderr, "eoskit: material %d (%s): cache not used (%s): building from %s\n",
                 ctx.entry.id, ctx.entry.name, why.c_str(), path.c_str());
  auto st = from_text(ctx, path, out);
  Params bare = out;
  detach(bare);
  if (!C::store(file, key, &bare, sizeof bare, cache_arrays(*st), why)) {
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: material %d (%s): cache not written: %s\n", ctx.entry.id,
                   ctx.entry.name, why.c_str());
  } else if (ctx.verbose) {
    std::fprintf(stderr, "eoskit: material %d (%s): cache written to %s\n", ctx.entry.id,
                 ctx.entry.name, file.c_str());
  }
  return st;
}

}  // namespace

namespace {

uint32_t float_bits(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
float bits_float(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace

/* Nodes uniform in the float bits of rho and u over the table's density
 * axis and u from the lowest second knot of any row (first knots are often
 * SWIFT's u_tiny floor) to the highest last knot.  Node values are the
 * exact kernels' (O(1) path), so the grid adds only its own interpolation
 * error (doc/benchmarks.md).  Values, not logs, are interpolated: within a
 * cell the fractions are linear in rho and u, and P and T are close to
 * linear in u there (the medians were 6x smaller than with logs). */
bool resample_sesame(SESAME_params &m, int cpo, SesameResampled &out) {
  const int nr = m.num_rho, nT = m.num_T;
  int log2_cpo = 0;
  while ((1 << log2_cpo) < cpo) ++log2_cpo;
  const int shift = 23 - log2_cpo;
  const uint32_t mask = (uint32_t(1) << shift) - 1;
  m.rs_P = m.rs_c = m.rs_T = m.rs_s = nullptr;
  float u_lo = FLT_MAX, u_hi = 0.f;
  for (int i = 0; i < nr; ++i) {
    const float *row = m.log_u + (size_t)i * nT;
    u_lo = std::min(u_lo, std::exp(row[std::min(1, nT - 1)]));
    u_hi = std::max(u_hi, std::exp(row[nT - 1]));
  }
  const float lo[2] = {std::max(std::exp(m.log_rho[0]), FLT_MIN), std::max(u_lo, FLT_MIN)};
  const float hi[2] = {std::min(std::exp(m.log_rho[nr - 1]), 0.5f * FLT_MAX),
                       std::min(u_hi, 0.5f * FLT_MAX)};
  uint32_t b0[2], cells[2];
  for (int a = 0; a < 2; ++a) {
    b0[a] = float_bits(lo[a]) & ~mask;
    cells[a] = hi[a] > lo[a] ? (float_bits(hi[a]) - b0[a]) >> shift : 0;
  }
  out.n_rho = cells[0] + 1;
  out.n_u = cells[1] + 1;
  if (cells[0] < 1 || cells[1] < 1) return true; /* degenerate: the exact path only */
  if (out.n_rho * out.n_u > kResampleMaxNodes) return false;
  const size_t n_u = out.n_u, N = out.n_rho * n_u;
  out.P.resize(N);
  out.c.resize(N);
  out.T.resize(N);
  out.s.resize(N);
  const SESAME_params exact = m; /* rs_P is NULL: the exact kernels */
#pragma omp parallel for schedule(static)
  for (long i = 0; i < (long)out.n_rho; ++i) {
    const float rho = bits_float(b0[0] + (uint32_t(i) << shift));
    for (size_t j = 0; j < n_u; ++j) {
      const float u = bits_float(b0[1] + (uint32_t(j) << shift));
      const size_t k = (size_t)i * n_u + j;
      out.P[k] = SESAME_pressure_from_internal_energy(rho, u, &exact);
      out.c[k] = SESAME_soundspeed_from_internal_energy(rho, u, &exact);
      out.T[k] = SESAME_temperature_from_internal_energy(rho, u, &exact);
      out.s[k] = SESAME_entropy_from_internal_energy(rho, u, &exact);
    }
  }
  m.rs_rho_b0 = b0[0];
  m.rs_u_b0 = b0[1];
  m.rs_rho_nb = cells[0] << shift;
  m.rs_u_nb = cells[1] << shift;
  m.rs_shift = shift;
  m.rs_nu = (int)n_u;
  m.rs_inv = 1.f / (float)(uint32_t(1) << shift);
  m.rs_P = out.P.data();
  m.rs_c = out.c.data();
  m.rs_T = out.T.data();
  m.rs_s = out.s.data();
  return true;
}

std::unique_ptr<MaterialStorage> build_sesame(const BuildContext &ctx, SESAME_params &out) {
  auto st = cached_build<SesameStorage>(ctx, "SESAME", out, sesame_from_text);
  const char *expected = "0 (off) or a power of 2 from 1 to 256";
  const long cpo = ctx.params.get_int("EoS:table_resample_cells_per_octave", 0, expected);
  if (cpo < 0 || cpo > 256 || (cpo & (cpo - 1)) != 0)
    ctx.params.invalid("EoS:table_resample_cells_per_octave", "not allowed", expected);
  if (cpo > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    SesameResampled &rs = static_cast<SesameStorage &>(*st).resampled;
    if (!resample_sesame(out, (int)cpo, rs))
      throw Error(EOS_EINVAL, ctx.params.where("EoS:table_resample_cells_per_octave") +
                                  ": material " + std::to_string(ctx.entry.id) + " (" +
                                  ctx.entry.name + ") would need " + std::to_string(rs.n_rho) +
                                  " x " + std::to_string(rs.n_u) + " resampled nodes (at most " +
                                  std::to_string(kResampleMaxNodes) +
                                  "); use fewer cells per octave");
    if (ctx.verbose)
      std::fprintf(stderr,
                   "eoskit: material %d (%s): resampled grid %zu x %zu nodes (%ld cells per "
                   "octave, %.1f MB) in %.1f ms\n",
                   ctx.entry.id, ctx.entry.name, rs.n_rho, rs.n_u, cpo,
                   16e-6 * rs.n_rho * rs.n_u, 1e3 * seconds_since(t0));
  }
  return st;
}

std::unique_ptr<MaterialStorage> build_hm80(const BuildContext &ctx, HM80_params &out) {
  auto st = cached_build<Hm80Storage>(ctx, "HM80", out, hm80_from_text);
  apply_soundspeed_choice(ctx, out);
  return st;
}

}  // namespace eoskit::planetary
