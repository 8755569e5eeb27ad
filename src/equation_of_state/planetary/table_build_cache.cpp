/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the HDF5 cache entries (tables/table_cache.hpp) of the two table
 * families: try to load, else build from the text and store. */
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tables/cache_schema.hpp"
#include "tables/table_cache.hpp"
#include "table_build.hpp"

namespace eoskit::planetary::tab {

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

std::unique_ptr<MaterialStorage> cached_sesame(const BuildContext &ctx, SESAME_params &out) {
  return cached_build<SesameStorage>(ctx, "SESAME", out, sesame_from_text);
}

std::unique_ptr<MaterialStorage> cached_hm80(const BuildContext &ctx, HM80_params &out) {
  return cached_build<Hm80Storage>(ctx, "HM80", out, hm80_from_text);
}

}  // namespace eoskit::planetary::tab
