/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the builder of the HM80 table family (Hubbard & MacFarlane 1980:
 * HM80_HHe, HM80_ice, HM80_rock): read (tables::read_hm80_table), detect
 * defects (tables::inspect_hm80_table), repair with one documented policy
 * per defect, SWIFT's grid and log P in internal units, and the isentropes
 * that s(rho, u) and u(rho, s) of hm80.h read.  See doc/table_families.md. */
#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "eos/units.hpp"
#include "swift_soundspeed.hpp"
#include "table_build.hpp"

namespace eoskit::planetary {

namespace tab {

std::unique_ptr<Hm80Storage> hm80_from_text(const BuildContext &ctx, const std::string &path,
                                            HM80_params &out) {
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
  /* The grid must lie in the normal float range (ln x in [-87.3, 88.7]),
   * where the kernels' exp and log are exact inverses. */
  {
    const struct {
      const char *name;
      double lo, hi;
    } axes[] = {{"density", lr_min + (double)dlog_rho, lr_max + (double)dlog_rho},
                {"internal energy", lu_min + (double)dlog_u, lu_max + (double)dlog_u}};
    for (const auto &a : axes)
      if (!(a.lo >= HM80_LOG_MIN && a.hi <= HM80_LOG_MAX)) {
        char b[160];
        std::snprintf(b, sizeof b, "e^%.9g .. e^%.9g", a.lo, a.hi);
        throw Error(EOS_EPARSE, path + ": the " + a.name + " grid " + b +
                                    " (internal units) leaves the float range; expected natural "
                                    "logs in [" + std::to_string(HM80_LOG_MIN) + ", " +
                                    std::to_string(HM80_LOG_MAX) + "]");
      }
    for (size_t k = 0; k < N; ++k)
      if (!std::isfinite(st->log_P[k]) || !std::isfinite(st->log_T[k]))
        throw Error(EOS_EPARSE, path + ": P or T outside the float range at density row " +
                                    std::to_string(k / nu) + ", u index " +
                                    std::to_string(k % nu) + " (internal units)");
  }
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
    for (size_t k = 0; k < st->isen_log_u.size(); ++k)
      if (!std::isfinite(st->isen_log_u[k]) || !std::isfinite(st->isen_s[k / nr]))
        throw Error(EOS_EPARSE, path + ": the isentrope from log u = " +
                                    std::to_string(start[k / nr]) +
                                    " at the lowest density leaves the float range; the table "
                                    "cannot give s(rho, u)");
    out.num_s = ns;
    out.isen_log_u = st->isen_log_u.data();
    out.isen_s = st->isen_s.data();
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit:   %d isentropes (%d below u_min at rho_min)\n", ns, j0);
  }
  report(ctx, path, defects, log, t_read, seconds_since(t0));
  return st;
}

}  // namespace tab

std::unique_ptr<MaterialStorage> build_HM80(const BuildContext &ctx, HM80_params &out) {
  auto st = tab::cached_hm80(ctx, out);
  apply_soundspeed_choice(ctx, out);
  return st;
}

/* Reference state inside the cell 60 % of the way along each axis; domain
 * and clamps the table's; seams at the table edges and interior nodes.
 * Every non-NaN input, +-inf included, gives a finite output; NaN gives
 * NaN (doc/table_families.md "Never NaN for a number"). */
MaterialDescription describe_HM80(const HM80_params &t, const UnitSystem &) {
  MaterialDescription desc;
  desc.policy.finite_for_every_non_nan_input = true;
  MaterialDomain &d = desc.domain;
  d.rho_ref = std::exp(t.log_rho_min + (int(0.6 * t.num_rho) + 0.5) * t.log_rho_step);
  d.u_ref = std::exp(t.log_u_min + (int(0.6 * t.num_u) + 0.5) * t.log_u_step);
  d.rho_lo = std::exp(double(t.log_rho_min));
  d.rho_hi = std::exp(double(t.log_rho_min) + double(t.log_rho_step) * (t.num_rho - 1));
  d.u_lo = std::exp(double(t.log_u_min));
  d.u_hi = std::exp(double(t.log_u_min) + double(t.log_u_step) * (t.num_u - 1));
  tab::set_table_domain(d, t);
  d.s_scale = std::max(std::fabs(double(t.isen_s[0])), std::fabs(double(t.isen_s[t.num_s - 1])));

  auto lr = [&](int i) { return std::exp(double(t.log_rho_min) + i * double(t.log_rho_step)); };
  auto lu = [&](int j) { return std::exp(double(t.log_u_min) + j * double(t.log_u_step)); };
  std::vector<std::pair<double, float>> re, ue, rn, un;
  for (double fr : {0.1, 0.5, 0.9}) {
    const int j = int(fr * (t.num_u - 1));
    const float u_mid = float(std::sqrt(lu(j) * lu(j + 1)));
    re.push_back({lr(0), u_mid});
    re.push_back({lr(t.num_rho - 1), u_mid});
    const int i = int(fr * (t.num_rho - 1));
    const float r_mid = float(std::sqrt(lr(i) * lr(i + 1)));
    ue.push_back({lu(0), r_mid});
    ue.push_back({lu(t.num_u - 1), r_mid});
    for (int ii = 1; ii < t.num_rho - 1; ++ii) rn.push_back({lr(ii), u_mid});
    for (int jj = 1; jj < t.num_u - 1; ++jj) un.push_back({lu(jj), r_mid});
  }
  desc.seams = {{"rho table edges", 0, false, re},
                {"u table edges", 1, false, ue},
                {"rho nodes (interior)", 0, false, rn},
                {"u nodes (interior)", 1, false, un}};
  return desc;
}

}  // namespace eoskit::planetary
