/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the builder of the SESAME-style table family (SESAME, ANEOS,
 * SS08, AQUA, CMS19, CD21, custom tables): read (tables::read_sesame_table),
 * detect defects (tables::inspect_sesame_table), repair with one documented
 * policy per defect, apply SWIFT's preparation, convert to internal units
 * and precompute what the kernels of sesame.h need.  See
 * doc/table_families.md. */
#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "table_build.hpp"

namespace eoskit::planetary {

namespace tab {

namespace {

/* A table that cannot answer is refused at load: throws EOS_EPARSE naming
 * the file, the column and the first density row (rho outer, n_T entries a
 * row) with an entry that ok() rejects. */
template <class Value, class Ok>
void require_rows(const std::string &path, const tables::SesameTable &t, const Value *col,
                  const char *missing, Ok ok) {
  for (int i = 0; i < t.num_rho; ++i)
    for (int j = 0; j < t.num_T; ++j)
      if (!ok(col[(size_t)i * t.num_T + j])) {
        char rho[32];
        std::snprintf(rho, sizeof rho, "%.9g", t.rho[i]);
        throw Error(EOS_EPARSE, path + ": " + missing + " at density rho[" + std::to_string(i) +
                                    "] = " + rho + " kg/m^3 (row " + std::to_string(i + 1) +
                                    " of " + std::to_string(t.num_rho) + ", T index " +
                                    std::to_string(j) +
                                    "): the table cannot answer there; expected at least one "
                                    "finite entry of every column in every density row");
      }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::unique_ptr<SesameStorage> sesame_from_text(const BuildContext &ctx, const std::string &path,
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
  /* What is left had no good entry in its row to be repaired from. */
  require_rows(path, t, t.u.data(), "no finite u (every u of the row is NaN or inf)", finite);
  require_rows(path, t, t.P.data(),
               "no finite P (every P of the row is NaN, inf or above 1e30 Pa)",
               [](double v) { return std::isfinite(v) && v <= tables::kImplausiblePressure; });
  require_rows(path, t, t.c.data(), "no finite c (every c of the row is NaN or inf)", finite);
  require_rows(path, t, t.s.data(), "no finite s (every s of the row is NaN or inf)", finite);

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
  /* SWIFT's floors are 1e-3 of the smallest positive value: without one, u,
   * P and c have no scale (SWIFT would answer NaN or 0). */
  for (const auto &q : {std::make_pair(u_tiny, "u"), std::make_pair(P_tiny, "P"),
                        std::make_pair(c_tiny, "c")})
    if (q.first == FLT_MAX)
      throw Error(EOS_EPARSE, path + ": no positive " + q.second + " anywhere in the table (" +
                                  std::to_string(N) + " entries); expected positive " +
                                  q.second + " at least at some (rho, T) above the first T");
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
      P[k] = P_tiny;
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
    if (!(st->log_rho[i] > st->log_rho[i - 1])) {
      const bool lines = t.rho_line.size() == (size_t)nr;
      auto number_g9 = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.9g", v);
        return std::string(b);
      };
      throw Error(EOS_EPARSE,
                  path + (lines ? ":" + std::to_string(t.rho_line[i]) : std::string()) +
                      ": densities " + std::to_string(i - 1) + " and " + std::to_string(i) +
                      " (" + number_g9(t.rho[i - 1]) + " and " + number_g9(t.rho[i]) +
                      " kg/m^3" +
                      (lines ? ", lines " + std::to_string(t.rho_line[i - 1]) + " and " +
                                   std::to_string(t.rho_line[i])
                             : std::string()) +
                      ") are equal in single precision (expected densities that differ "
                      "in float)");
    }
  /* Every prepared value finite, P > 0, and u / T at the row ends (the
   * slope of s beyond a row) far from overflow: else the internal units or
   * the table's range leave the float range. */
  require_rows(path, t, st->log_u.data(), "u outside the float range", finite);
  require_rows(path, t, st->P.data(), "P outside the float range",
               [](float v) { return v > 0.f && std::isfinite(v); });
  require_rows(path, t, st->log_P.data(), "P outside the float range", finite);
  require_rows(path, t, st->s.data(), "s outside the float range", finite);
  for (float v : st->log_T)
    if (!std::isfinite(v)) throw Error(EOS_EPARSE, path + ": T outside the float range");
  for (int i = 0; i < nr; ++i)
    for (int j : {0, nT - 1})
      if (!(st->log_u[(size_t)i * nT + j] - st->log_T[j] < 60.f))
        throw Error(EOS_EPARSE, path + ": u / T = " +
                                    std::to_string(std::exp((double)st->log_u[(size_t)i * nT + j] -
                                                            st->log_T[j])) +
                                    " (internal units) at the end of density row " +
                                    std::to_string(i) +
                                    " is too large for the entropy beyond the row; expected "
                                    "u / T below 1e26");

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
  out.P_tiny = (float)(P_tiny * fP);
  out.c_tiny = (float)((double)c_tiny * fc);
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

}  // namespace tab

std::unique_ptr<MaterialStorage> build_SESAME(const BuildContext &ctx, SESAME_params &out) {
  auto st = tab::cached_sesame(ctx, out);
  const char *expected = "0 (off) or a power of 2 from 1 to 256";
  const long cpo = ctx.params.get_int("EoS:table_resample_cells_per_octave", 0, expected);
  if (cpo < 0 || cpo > 256 || (cpo & (cpo - 1)) != 0)
    ctx.params.invalid("EoS:table_resample_cells_per_octave", "not allowed", expected);
  if (cpo > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    SesameResampled &rs = static_cast<tab::SesameStorage &>(*st).resampled;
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
                   "octave, %.1f MB) in %.1f ms; %.2f %% of the cells use the exact path\n",
                   ctx.entry.id, ctx.entry.name, rs.n_rho, rs.n_u, cpo,
                   17e-6 * rs.n_rho * rs.n_u, 1e3 * tab::seconds_since(t0),
                   100. * rs.exact_fraction);
  }
  return st;
}

/* Reference state at the centre (in log) of the cell 60 % of the way along
 * each axis; domain and clamps the table's; seams at the table edges, the
 * interior density nodes and the temperature edges (of P(rho, T)).  Every
 * non-NaN input, +-inf included, gives a finite output; NaN gives NaN
 * (doc/table_families.md "Never NaN for a number"). */
MaterialDescription describe_SESAME(const SESAME_params &t, const UnitSystem &) {
  MaterialDescription desc;
  desc.policy.finite_for_every_non_nan_input = true;
  MaterialDomain &d = desc.domain;
  const int nr = t.num_rho, nT = t.num_T;
  {
    const int i = int(0.6 * nr), j = int(0.6 * nT);
    d.rho_ref = std::exp(0.5 * (t.log_rho[i] + t.log_rho[i + 1]));
    d.u_ref = std::exp(0.25 * (t.log_u[i * nT + j] + t.log_u[i * nT + j + 1] +
                               t.log_u[(i + 1) * nT + j] + t.log_u[(i + 1) * nT + j + 1]));
  }
  d.rho_lo = std::exp(double(t.log_rho[0]));
  d.rho_hi = std::exp(double(t.log_rho[nr - 1]));
  double lu_lo = HUGE_VAL, lu_hi = -HUGE_VAL;
  for (int i = 0; i < nr; ++i) {
    lu_lo = std::min(lu_lo, double(t.log_u[i * nT]));
    lu_hi = std::max(lu_hi, double(t.log_u[i * nT + nT - 1]));
  }
  d.u_lo = std::exp(lu_lo);
  d.u_hi = std::exp(lu_hi);
  tab::set_table_domain(d, t);
  double smax = 0;
  for (int i = 0; i < nr * nT; ++i)
    if (std::isfinite(t.s[i])) smax = std::max(smax, std::fabs(double(t.s[i])));
  d.s_scale = smax > 0 ? smax : 1;

  auto row_u = [&](int i, int j) { return float(std::exp(double(t.log_u[i * nT + j]))); };
  std::vector<std::pair<double, float>> re, ue, rn, Te;
  for (double fr : {0.25, 0.5, 0.75}) {
    const int j = int(fr * (nT - 1));
    re.push_back({std::exp(double(t.log_rho[0])), row_u(0, j)});
    re.push_back({std::exp(double(t.log_rho[nr - 1])), row_u(nr - 1, j)});
    for (int i = 1; i < nr - 1; ++i) rn.push_back({std::exp(double(t.log_rho[i])), row_u(i, j)});
    const int i = int(fr * (nr - 1));
    const float r_i = float(std::exp(double(t.log_rho[i])));
    ue.push_back({row_u(i, 0), r_i});
    ue.push_back({row_u(i, nT - 1), r_i});
    Te.push_back({std::exp(double(t.log_T[0])), r_i});
    Te.push_back({std::exp(double(t.log_T[nT - 1])), r_i});
  }
  desc.seams = {{"rho table edges", 0, false, re},
                {"u range ends of a row", 1, false, ue},
                {"rho nodes (interior)", 0, false, rn},
                {"T table edges", 1, true, Te}};
  return desc;
}

}  // namespace eoskit::planetary
