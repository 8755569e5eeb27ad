/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: building a Tillotson material (MaterialIDs 100-104, 190-199).
 *
 * Sets SWIFT's parameters (by ID, or from a custom parameter file in SWIFT's
 * format), validates them, converts them to internal units and tabulates
 * what the kernels of tillotson.h read, outward from rho_0 in double: the
 * cold curve with GSL's adaptive rk8pd (Prince-Dormand 8(9)), and the
 * isentropes all together as one vector ODE with fixed 5th-order
 * Dormand-Prince steps, cells with a kink or a large error estimate redone
 * with step-size control.  See doc/tillotson.md.
 *
 * This file: build_Til() and its HDF5 cache entry; the parts are in
 * tillotson_params.cpp, tillotson_cold_curve.cpp and tillotson_isentropes.cpp
 * (tillotson_build.hpp). */
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gsl/gsl_version.h>

#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "registry.hpp"
#include "swift_soundspeed.hpp"
#include "tables/cache_schema.hpp"
#include "tillotson_build.hpp"

namespace eoskit::planetary {

namespace {

using namespace til;

/* The HDF5 cache (tables/table_cache.hpp) of the cold curve and of u and
 * du/dy of the isentropes, [2 k] and [2 k + 1] for node k (half the bytes
 * of the table; the two other columns are recomputed on load).  A load
 * reads them into the front of the table itself and spreads them out. */
std::vector<tables::cache::Array> cache_arrays(TilStorage &st,
                                               tables::cache::big_vector<double> &u_uy) {
  namespace N = tables::cache_schema::til;
  using tables::cache::array;
  return {array(N::cold_u, st.cold_u), array(N::cold_ux, st.cold_ux),
          array(N::cold_uxx_r, st.cold_uxx_r), array(N::cold_uxx_l, st.cold_uxx_l),
          array(N::isen_u_uy, u_uy)};
}
void pack_u_uy(const TilStorage &st, tables::cache::big_vector<double> &u_uy) {
  const size_t n = st.isen.size() / 4;
  u_uy.resize(2 * n);
  for (size_t k = 0; k < n; ++k) {
    u_uy[2 * k] = st.isen[4 * k];
    u_uy[2 * k + 1] = st.isen[4 * k + 2];
  }
}
/* In place, from the last node down: node k's entries are read before
 * anything at or above 2 k is written. */
void unpack_u_uy(const Til_params &m, TilStorage &st) {
  const size_t n = st.isen.size() / 2;
  st.isen.resize(4 * n);
  double *v = st.isen.data();
  for (size_t k = n; k-- > 0;) {
    const double u = v[2 * k], uy = v[2 * k + 1];
    v[4 * k] = u;
    v[4 * k + 2] = uy;
  }
  fill_node_derivatives(m, v);
}

void attach(Til_params &m, const TilStorage &st) {
  m.cold_u = st.cold_u.empty() ? nullptr : st.cold_u.data();
  m.cold_ux = st.cold_ux.empty() ? nullptr : st.cold_ux.data();
  m.cold_uxx_r = st.cold_uxx_r.empty() ? nullptr : st.cold_uxx_r.data();
  m.cold_uxx_l = st.cold_uxx_l.empty() ? nullptr : st.cold_uxx_l.data();
  m.isen = st.isen.empty() ? nullptr : st.isen.data();
}

/* The key's source part: every SI parameter (hex float), the grids, the
 * integration tolerances, the floors and GSL's version. */
std::string cache_key(const RegistryEntry &e, const TilSI &p, const UnitSystem &u) {
  std::string k = tables::cache::make_key("Til", e.id, sizeof(Til_params), u) + ";params=";
  char b[160];
  for (int i = 0; i < n_par; ++i) {
    std::snprintf(b, sizeof b, "%s%a", i ? "," : "", p[i]);
    k += b;
  }
  std::snprintf(b, sizeof b, ";grid=%d,%d,%d,%a,%a", cold_n, isen_nx_min, isen_ny,
                isen_T0_min_K, isen_T0_max_K);
  k += b;
  std::snprintf(b, sizeof b, ";ode=%a,%a;isen=dp5,%a,%a;floor=%a", ode_eps_rel,
                ode_eps_abs_per_u0, isen_step_tol, isen_redo_tol, c_s_floor_fraction);
  k += b;
  return k + ";gsl=" + GSL_VERSION;
}

/* What a loaded entry must satisfy besides its checksums: it is the
 * material built from these parameters (m0: scalars set before the
 * integration), with consistent grids. */
bool valid(const Til_params &m, const Til_params &m0, const TilStorage &st, size_t n_u_uy,
           std::string &why) {
  /* The 18 float parameters rho_0 ... rho_max are adjacent members. */
  const size_t par_bytes = offsetof(Til_params, mat_id) - offsetof(Til_params, rho_0);
  if (m.mat_id != m0.mat_id || std::memcmp(&m.rho_0, &m0.rho_0, par_bytes) != 0 ||
      std::memcmp(&m.c_s_min, &m0.c_s_min, sizeof m.c_s_min) != 0 ||
      std::memcmp(&m.log_T_ref, &m0.log_T_ref, sizeof m.log_T_ref) != 0)
    return why = "parameters differ from the key", false;
  if (m.cold_n < 2 || m.isen_nx < 2 || m.isen_ny != isen_ny)
    return why = "grid sizes out of range", false;
  const size_t nc = (size_t)m.cold_n;
  if (st.cold_u.size() != nc || st.cold_ux.size() != nc || st.cold_uxx_r.size() != nc ||
      st.cold_uxx_l.size() != nc || n_u_uy != 2 * (size_t)m.isen_nx * m.isen_ny)
    return why = "array sizes do not match the grids", false;
  const double g[] = {m.cold_x0, m.cold_dx, m.cold_inv_dx, m.isen_x0, m.isen_dx,
                      m.isen_inv_dx, m.isen_y0, m.isen_dy, m.isen_inv_dy};
  for (double v : g)
    if (!std::isfinite(v)) return why = "grid origin or spacing not finite", false;
  if (!(m.cold_dx > 0) || !(m.isen_dx > 0) || !(m.isen_dy > 0))
    return why = "grid spacing not positive", false;
  /* rho_0 must be a node (the kink of the isentropes there). */
  const double q0 = (std::log((double)m.rho_0) - m.isen_x0) / m.isen_dx;
  if (!(q0 > -0.5 && q0 < m.isen_nx - 0.5) || std::fabs(q0 - std::round(q0)) > 1e-6)
    return why = "rho_0 is not a node of the isentrope grid", false;
  return true;
}

std::string resolve(const std::string &file, const std::string &dir) {
  if (file.empty() || file[0] == '/' || dir.empty()) return file;
  if (std::ifstream(file)) return file;
  const std::string alt = dir + "/" + file;
  return std::ifstream(alt) ? alt : file;
}

std::unique_ptr<MaterialStorage> build_tillotson_material(const BuildContext &ctx,
                                                          Til_params &out) {
  const RegistryEntry &e = ctx.entry;
  TilSI p{};
  Origin origin;
  if (e.kind == MaterialKind::custom) {
    const std::string key = file_key(e);
    const std::string file = resolve(
        ctx.params.get_string(key, "the path of a custom Tillotson parameter file (SWIFT's format)"),
        ctx.table_directory);
    p = read_custom(file, key, origin);
  } else if (!preset(e.id, p)) {
    throw Error(EOS_EMATERIAL, "material " + std::to_string(e.id) + " (" + e.name +
                                   ") has no built-in Tillotson parameters");
  }
  validate(p, origin);

  const UnitSystem &u = ctx.units;
  const double rho_si = u.to_si(eos_quantity_density);
  const double P_si = u.to_si(eos_quantity_pressure);
  const double e_si = u.to_si(eos_quantity_specific_energy);
  const double s_si = u.to_si(eos_quantity_specific_entropy);
  const double K_internal = 1. / u.to_si(eos_quantity_temperature);
  Til_params m{};
  m.mat_id = e.id;
  m.rho_0 = (float)(p[p_rho_0] / rho_si);
  m.a = (float)p[p_a];
  m.b = (float)p[p_b];
  m.A = (float)(p[p_A] / P_si);
  m.B = (float)(p[p_B] / P_si);
  m.u_0 = (float)(p[p_u_0] / e_si);
  m.u_iv = (float)(p[p_u_iv] / e_si);
  m.u_cv = (float)(p[p_u_cv] / e_si);
  m.alpha = (float)p[p_alpha];
  m.beta = (float)p[p_beta];
  m.eta_min = (float)p[p_eta_min];
  m.eta_zero = (float)p[p_eta_zero];
  m.P_min = (float)(p[p_P_min] / P_si);
  m.C_V = (float)(p[p_C_V] / s_si);
  m.rho_cold_min = (float)(p[p_rho_cold_min] / rho_si);
  m.rho_cold_max = (float)(p[p_rho_cold_max] / rho_si);
  m.rho_min = (float)(p[p_rho_min] / rho_si);
  m.rho_max = (float)(p[p_rho_max] / rho_si);
  m.c_s_min = c_s_floor_fraction * std::sqrt((double)m.A / (double)m.rho_0);
  m.log_T_ref = std::log(K_internal);
  {
    /* The unit conversion must not push a parameter out of float range. */
    const float conv[] = {m.rho_0, m.A, m.u_0, m.u_cv, m.C_V, m.rho_min, m.rho_max,
                          m.rho_cold_min, m.rho_cold_max};
    for (float v : conv)
      if (!(std::isfinite(v) && v > 0.f))
        throw Error(EOS_EINVAL, std::string("Tillotson material ") + std::to_string(e.id) +
                                    ": a parameter leaves the float range in the internal "
                                    "units (" + ctx.units.describe() + ")");
  }

  std::string cache_file, key, why;
  if (!ctx.cache_directory.empty()) {
    const auto t_load = std::chrono::steady_clock::now();
    cache_file = tables::cache::cache_file(ctx.cache_directory, e.id);
    key = cache_key(e, p, u);
    auto st = std::make_unique<TilStorage>();
    Til_params c{};
    /* Room for the whole table, so that spreading u, du/dy out reallocates
     * nothing (a table of another size is rejected by valid()). */
    const Grid g = aligned_grid(std::log((double)m.rho_min), std::log((double)m.rho_max),
                                std::log((double)m.rho_0), isen_nx_min);
    st->isen.reserve(4 * (size_t)g.n * isen_ny);
    if (tables::cache::load(cache_file, key, &c, sizeof c, cache_arrays(*st, st->isen), why) &&
        valid(c, m, *st, st->isen.size(), why)) {
      unpack_u_uy(c, *st);
      attach(c, *st);
      out = c;
      if (ctx.verbose)
        std::fprintf(stderr, "eoskit: Tillotson %d (%s): loaded from cache %s in %.2f ms\n", e.id,
                     e.name, cache_file.c_str(),
                     std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                               t_load)
                         .count());
      return st;
    }
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: Tillotson %d (%s): cache not used (%s): integrating\n", e.id,
                   e.name, why.c_str());
  }

  auto st = std::make_unique<TilStorage>();
  GslHandlerOff gsl_off;
  const auto t_cold_start = std::chrono::steady_clock::now();
  build_cold_curve(e, m, *st);
  const auto t_cold = std::chrono::steady_clock::now();
  build_isentropes(e, m, *st, K_internal);
  const auto t_end = std::chrono::steady_clock::now();
  if (ctx.verbose)
    std::fprintf(stderr,
                 "eoskit: Tillotson %d (%s): cold curve %d nodes in %.3f ms, isentropes %dx%d "
                 "in %.1f ms\n",
                 e.id, e.name, m.cold_n,
                 std::chrono::duration<double, std::milli>(t_cold - t_cold_start).count(), m.isen_nx,
                 isen_ny, std::chrono::duration<double, std::milli>(t_end - t_cold).count());
  m.build_ms_cold_curve = std::chrono::duration<double, std::milli>(t_cold - t_cold_start).count();
  m.build_ms_isentropes = std::chrono::duration<double, std::milli>(t_end - t_cold).count();
  out = m;
  if (!cache_file.empty()) {
    Til_params bare = m;
    attach(bare, TilStorage{});
    tables::cache::big_vector<double> u_uy;
    pack_u_uy(*st, u_uy);
    const bool stored =
        tables::cache::store(cache_file, key, &bare, sizeof bare, cache_arrays(*st, u_uy), why);
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: Tillotson %d (%s): %s%s\n", e.id, e.name,
                   stored ? "cache written to " : "cache not written: ",
                   stored ? cache_file.c_str() : why.c_str());
  }
  return st;
}

}  // namespace

std::unique_ptr<MaterialStorage> build_Til(const BuildContext &ctx, Til_params &out) {
  auto st = build_tillotson_material(ctx, out);
  apply_soundspeed_choice(ctx, out);
  return st;
}

/* Reference state 1.2 rho_0, u_iv / 2 (compressed, cold: every inverse
 * unique); domain rho_min..rho_max, 1e-4 u_iv..1e2 u_cv; seams at every
 * branch boundary of P(rho, u) and at the table edges.  Finite inputs give
 * finite outputs (doc/tillotson.md "Finite output"). */
MaterialDescription describe_Til(const Til_params &t, const UnitSystem &) {
  MaterialDescription desc;
  MaterialDomain &d = desc.domain;
  d.rho_ref = 1.2 * t.rho_0;
  d.u_ref = 0.5 * t.u_iv;
  d.rho_lo = t.rho_min;
  d.rho_hi = t.rho_max;
  d.u_lo = 1e-4 * t.u_iv;
  d.u_hi = 1e2 * t.u_cv;
  d.has_rho_table = true;
  d.trho_lo = t.rho_min;
  d.trho_hi = t.rho_max;
  d.has_rho_clamp = true;
  d.crho_lo = t.rho_min;
  d.crho_hi = t.rho_max;
  d.s_scale = t.C_V;

  const double r0 = t.rho_0;
  auto at_etas = [&](double u) {
    std::vector<std::pair<double, float>> v;
    for (double eta : {0.3, 0.5, 0.8, 0.95, 0.99}) v.push_back({u, float(eta * r0)});
    return v;
  };
  auto at_us = [&](double rho) {
    std::vector<std::pair<double, float>> v;
    for (double u : {0., 0.1 * t.u_iv, 0.5 * t.u_iv, 2. * t.u_cv}) v.push_back({rho, float(u)});
    return v;
  };
  std::vector<Seam> &seams = desc.seams;
  seams.push_back({"u = u_iv (cold -> hybrid)", 1, false, at_etas(t.u_iv)});
  seams.push_back({"u = u_cv (hybrid -> hot)", 1, false, at_etas(t.u_cv)});
  std::vector<std::pair<double, float>> eta1;
  for (double u : {0.1 * t.u_iv, 0.5 * t.u_iv, 0.5 * (t.u_iv + t.u_cv), 2. * t.u_cv, 10. * t.u_cv})
    eta1.push_back({r0, float(u)});
  seams.push_back({"rho = rho_0 (expanded -> compressed)", 0, false, eta1});
  if (t.eta_zero < t.eta_min) {
    seams.push_back({"eta = eta_min (taper)", 0, false, at_us(t.eta_min * r0)});
    if (t.eta_zero > 0) seams.push_back({"eta = eta_zero (taper)", 0, false, at_us(t.eta_zero * r0)});
  }
  seams.push_back({"rho = rho_min (table edge)", 0, false, at_us(t.rho_min)});
  seams.push_back({"rho = rho_max (table edge)", 0, false, at_us(t.rho_max)});
  if (t.rho_cold_min != t.rho_min)
    seams.push_back({"rho = rho_cold_min (cold curve edge)", 0, false, at_us(t.rho_cold_min)});
  if (t.rho_cold_max != t.rho_max)
    seams.push_back({"rho = rho_cold_max (cold curve edge)", 0, false, at_us(t.rho_cold_max)});
  return desc;
}

}  // namespace eoskit::planetary
