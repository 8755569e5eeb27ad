/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Correctness of the speed paths (planetary build):
 *  - the O(1) SESAME index maps give exactly the cell of the direct method
 *    (SWIFT's three binary searches), so P and c_s are bit-for-bit those of
 *    the direct reference (SESAME_*_direct), on synthetic tables built to be
 *    hard for the maps (crowded knots, duplicate knots, huge outlier gaps,
 *    points exactly on knots, NaN, 0, denormals, +-inf) and on every
 *    mirrored table (skipped only when its tables are absent; tests/tables.sh);
 *  - the batch API (batch.h) equals the scalar functions bit-for-bit, for
 *    one material and for mixed, unsorted MaterialIDs, including unloaded
 *    and out-of-range IDs (NaN, as the scalar functions), every chunk
 *    boundary and n = 0;
 *  - the fast Tillotson inverses give the roots of the sampling methods
 *    they replaced (kept as *_scan_d) over a dense sample of every preset. */
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "equation_of_state/planetary/batch.h"
#include "test_util.hpp"

namespace {

using eoskit::test::table_dir;
using eoskit::test::TempDir;

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/* The same float, or, where the compiler may contract a * b + c into an
 * FMA (-march=native on x86), within rel: two inlined copies of one kernel
 * can then round differently, and exp() and extrapolation amplify that.
 * The default build (no FMA) is held to the bit. */
bool same_value(float a, float b, double rel = 1e-5) {
  if (same_bits(a, b)) return true;
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  return std::isfinite(a) && std::isfinite(b) &&
         std::fabs((double)a - b) <= rel * std::fabs((double)b);
#else
  (void)rel;
  return false;
#endif
}

/* A SESAME-style table that is hard for the maps: densities crowded in one
 * decade, the placeholder rho[0] = T[0] = 0 (SWIFT's 1e-5 rule), rows whose
 * u is flat at low T (u = u_cold + c_v T with u_cold >> c_v T: crowded log u
 * knots), exact duplicates (u falling with T, forced monotone), u <= 0 and
 * P <= 0 entries (SWIFT's tiny floors, a far outlier at the row start),
 * and c <= 0 markers (the c_tiny path). */
std::string hard_sesame_text() {
  std::vector<double> rho = {0}, T = {0};
  for (int i = 0; i < 30; ++i) rho.push_back(std::pow(10., -2 + 2. * i / 29));
  for (int i = 1; i < 25; ++i) rho.push_back(1.0 + 0.01 * i); /* crowded */
  for (int i = 1; i < 20; ++i) rho.push_back(1.3 * std::pow(10., 4. * i / 19));
  for (int j = 0; j < 60; ++j) T.push_back(std::pow(10., 0.5 + 5. * j / 59));
  return eoskit::test::sesame_table_text(
      "hard synthetic table", 20240101, rho, T, [&](size_t i, size_t j) {
        const double r = rho[i], t = T[j];
        const double u_cold = 1e6 * r * r;
        double u = u_cold + 1e3 * t, P = 0.4 * r * u - 2e5 * (r < 0.05), c = std::sqrt(u),
               s = std::log(t + 1);
        if (j % 7 == 3) u *= 0.999;           /* falls with T: forced monotone, duplicates */
        if (j == 1 && i % 5 == 0) u = -1;     /* u <= 0: SWIFT's u_tiny */
        if (j % 11 == 5 && i % 3 == 0) c = 0; /* c <= 0 marker */
        if (i == 0 || j == 0) u = P = c = s = 0;
        return std::array<double, 4>{u, P, c, s};
      });
}

/* The parameter file is a temporary file: never written into the table
 * folder (the mirror, or a user's examples/EoSTables). */
int init_with(const std::vector<int> &ids, const std::string &dir, const std::string &yaml) {
  const eoskit::test::TempFile params(yaml);
  eos_init_options o{};
  o.parameter_file = params.c_str();
  o.table_directory = dir.empty() ? nullptr : dir.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
  return eos_init_with_options(&o);
}

/* Every interesting log value of one axis: the knots, their float
 * neighbours, cell midpoints, points beyond both ends. */
std::vector<float> probe_points(const float *a, int n) {
  std::vector<float> v;
  for (int k = 0; k < n; ++k) {
    v.push_back(a[k]);
    v.push_back(std::nextafter(a[k], -FLT_MAX));
    v.push_back(std::nextafter(a[k], FLT_MAX));
    if (k + 1 < n) {
      v.push_back(0.5f * (a[k] + a[k + 1]));
      v.push_back(a[k] + 0.01f * (a[k + 1] - a[k]));
    }
  }
  v.push_back(a[0] - 3.f);
  v.push_back(a[n - 1] + 3.f);
  return v;
}

void expect_same_cell(const SESAME_params &m, float lr, float lu) {
  struct sesame_cell a, b;
  sesame_locate(&m, lr, lu, &a);
  sesame_locate_direct(&m, lr, lu, &b);
  ASSERT_EQ(a.i_rho, b.i_rho) << lr << " " << lu;
  ASSERT_EQ(a.j1, b.j1) << lr << " " << lu;
  ASSERT_EQ(a.j2, b.j2) << lr << " " << lu;
  ASSERT_EQ(a.o1, b.o1);
  ASSERT_EQ(a.o2, b.o2);
  ASSERT_TRUE(same_bits(a.w, b.w) && same_bits(a.f1, b.f1) && same_bits(a.f2, b.f2));
}

/* The O(1) path (density map, branch-free row searches) against the direct
 * method on one loaded SESAME-style material. */
void check_sesame_material(int id, long *n_checked) {
  const eos_material *mat = eos_planetary_material(id);
  ASSERT_EQ(mat->family, eos_family_SESAME) << id;
  const SESAME_params &m = mat->p.SESAME;
  ASSERT_NE(m.idx_rho, nullptr) << id << ": no index maps were built";
  ASSERT_NE(m.log_c, nullptr);
  /* sesame_find_map (density) and sesame_find_branchless (rows) ==
   * sesame_find on every probe of every axis. */
  const std::vector<float> pr = probe_points(m.log_rho, m.num_rho);
  for (float x : pr)
    ASSERT_EQ(sesame_find_map(x, m.log_rho, m.num_rho, m.idx_rho, m.idx_n_rho, m.idx_rho_x0,
                              m.idx_rho_inv),
              sesame_find(x, m.log_rho, m.num_rho))
        << id << " log rho " << x;
  const float specials[] = {NAN, INFINITY, -INFINITY, FLT_MAX, -FLT_MAX, 0.f};
  for (int i = 0; i < m.num_rho; ++i) {
    const float *row = m.log_u + (size_t)i * m.num_T;
    std::vector<float> pu = probe_points(row, m.num_T);
    pu.insert(pu.end(), std::begin(specials), std::end(specials));
    for (float x : pu) {
      ASSERT_EQ(sesame_find_branchless(x, row, m.num_T), sesame_find(x, row, m.num_T))
          << id << " row " << i << " log u " << x;
      ++*n_checked;
    }
  }
  /* Cells, P and c_s on random states (in the table and 1 e-fold beyond). */
  std::mt19937 g(id);
  std::uniform_real_distribution<float> U(0, 1);
  for (int k = 0; k < 20000; ++k) {
    const int i = g() % (m.num_rho - 1), j = g() % (m.num_T - 1);
    const float *row = m.log_u + (size_t)i * m.num_T;
    float lr = m.log_rho[i] + U(g) * (m.log_rho[i + 1] - m.log_rho[i]);
    float lu = row[j] + U(g) * (row[j + 1] - row[j]);
    if (k % 10 == 0) lr += 2.f * U(g) - 1.f;
    if (k % 10 == 1) lu += 2.f * U(g) - 1.f;
    if (k % 10 == 2) lu = row[j]; /* exactly on a knot */
    expect_same_cell(m, lr, lu);
    const float rho = std::exp(lr), u = std::exp(lu);
    ASSERT_TRUE(same_value(SESAME_pressure_from_internal_energy(rho, u, &m),
                          SESAME_pressure_from_internal_energy_direct(rho, u, &m)))
        << id << " rho=" << rho << " u=" << u;
    ASSERT_TRUE(same_value(SESAME_soundspeed_from_internal_energy(rho, u, &m),
                          SESAME_soundspeed_from_internal_energy_direct(rho, u, &m)))
        << id << " rho=" << rho << " u=" << u;
    ++*n_checked;
  }
  /* Extreme inputs. */
  const float xs[] = {0.f, -1.f, 1e-45f, FLT_MIN, 1e-20f, 1.f, 1e20f, FLT_MAX, INFINITY, NAN};
  for (float a : xs)
    for (float b : xs) {
      const float P_fast = SESAME_pressure_from_internal_energy(a, b, &m);
      const float P_direct = SESAME_pressure_from_internal_energy_direct(a, b, &m);
      const float c_fast = SESAME_soundspeed_from_internal_energy(a, b, &m);
      const float c_direct = SESAME_soundspeed_from_internal_energy_direct(a, b, &m);
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
      /* Far beyond the table the edge cell's fractions reach 1e5 or more
       * and multiply any FMA rounding difference: only the policy. */
      if (std::isnan(a) || std::isnan(b)) {
        ASSERT_TRUE(std::isnan(P_fast) && std::isnan(P_direct) && std::isnan(c_fast) &&
                    std::isnan(c_direct))
            << a << " " << b;
        continue;
      }
      ASSERT_TRUE(std::isfinite(P_fast) && std::isfinite(P_direct) && P_fast >= 0.f)
          << a << " " << b;
      ASSERT_TRUE(std::isfinite(c_fast) && c_fast > 0.f && c_direct > 0.f) << a << " " << b;
#else
      ASSERT_TRUE(same_bits(P_fast, P_direct)) << a << " " << b;
      ASSERT_TRUE(same_bits(c_fast, c_direct)) << a << " " << b;
#endif
    }
}

/* Writes the hard table into d and inits material 900 from it, with the
 * EoS keys in extra (e.g. "  table_resample_cells_per_octave: 8\n"). */
int init_hard_table(const TempDir &d, const std::string &extra = "") {
  std::ofstream(d.file("hard.txt")) << hard_sesame_text();
  return init_with({900}, "",
                   "EoS:\n  planetary_custom_0_table_file: " + d.file("hard.txt") + "\n" + extra);
}

class SpeedPaths : public eoskit::test::CleanEos {};

TEST_F(SpeedPaths, SesameIndexMapsEqualDirectOnAHardTable) {
  TempDir d;
  ASSERT_EQ(init_hard_table(d), EOS_SUCCESS) << eos_last_error_message();
  long n = 0;
  check_sesame_material(900, &n);
  std::printf("[ maps   ] hard synthetic table: %ld lookups identical to the direct method\n", n);
}

TEST_F(SpeedPaths, SesameIndexMapsEqualDirectOnMirroredTables) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt", "SESAME_basalt_7530.txt", "SESAME_water_7154.txt",
                     "SS08_water.txt", "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt");
  const std::vector<int> ids = {300, 301, 302, 303, 305, 306, 307};
  TempDir d;
  ASSERT_EQ(init_with(ids, table_dir(), "EoS:\n  planetary_use_SESAME_iron: 1\n"), EOS_SUCCESS)
      << eos_last_error_message();
  for (int id : ids) {
    long n = 0;
    check_sesame_material(id, &n);
    std::printf("[ maps   ] material %d: %ld lookups identical to the direct method\n", id, n);
  }
}

/* The batch API against the scalar functions. */
template <class Scalar, class Batch, class Block>
void expect_batch_equals_scalar(const char *what, const std::vector<float> &rho,
                                const std::vector<float> &u, const std::vector<int> &ids,
                                Scalar scalar, Batch batch, Block block) {
  const size_t n = rho.size();
  std::vector<float> out(n, -7.f);
  batch(n, rho.data(), u.data(), ids.data(), out.data());
  for (size_t k = 0; k < n; ++k) {
    const float want = scalar(rho[k], u[k], (enum eos_planetary_material_id)ids[k]);
    ASSERT_TRUE(same_bits(out[k], want) || (std::isnan(out[k]) && std::isnan(want)))
        << what << " particle " << k << " id " << ids[k] << ": " << out[k] << " vs " << want;
  }
  /* The per-block form, on runs of one material. */
  for (int id : {0, 101, 104, 201, 300}) {
    std::vector<float> o2(n);
    block(n, rho.data(), u.data(), (enum eos_planetary_material_id)id, o2.data());
    for (size_t k = 0; k < n; k += 7)
      ASSERT_TRUE(same_bits(o2[k], scalar(rho[k], u[k], (enum eos_planetary_material_id)id)))
          << what << " block " << id << " particle " << k;
  }
  /* n = 0 writes nothing. */
  float sentinel = 3.f;
  batch(0, rho.data(), u.data(), ids.data(), &sentinel);
  ASSERT_EQ(sentinel, 3.f);
}

/* Batch against scalar for the materials `ids`, tables from `tables`. */
void check_batch_equals_scalar(const std::vector<int> &ids, const std::string &tables) {
  ASSERT_EQ(init_with(ids, tables, "EoS:\n  planetary_use_idg_def: 1\n"), EOS_SUCCESS)
      << eos_last_error_message();
  std::vector<int> pool = ids;
  pool.push_back(202);   /* known but not loaded: NaN */
  pool.push_back(-5);    /* out of range: NaN */
  pool.push_back(12345); /* out of range: NaN */
  std::mt19937 g(3);
  std::uniform_real_distribution<float> U(0, 1);
  /* Sizes around the chunk boundaries; the first part sorted into runs of
   * one material (the in-place path), the rest random (the grouping path). */
  for (size_t n : {(size_t)1, (size_t)EOS_BATCH_CHUNK - 1, (size_t)EOS_BATCH_CHUNK,
                   (size_t)EOS_BATCH_CHUNK + 1, (size_t)5 * EOS_BATCH_CHUNK + 77}) {
    std::vector<float> rho(n), u(n);
    std::vector<int> mat(n);
    for (size_t k = 0; k < n; ++k) {
      mat[k] = k < n / 3 ? ids[(k / EOS_BATCH_CHUNK) % ids.size()] : pool[g() % pool.size()];
      rho[k] = std::exp(-3.f + 14.f * U(g));
      u[k] = std::exp(8.f + 14.f * U(g));
      if (k % 97 == 0) u[k] = 0.f;
      if (k % 101 == 0) rho[k] = -1.f;
    }
    expect_batch_equals_scalar("P", rho, u, mat, gas_pressure_from_internal_energy,
                               eos_batch_pressure_from_internal_energy,
                               eos_batch_pressure_from_internal_energy_block);
    expect_batch_equals_scalar("c_s", rho, u, mat, gas_soundspeed_from_internal_energy,
                               eos_batch_soundspeed_from_internal_energy,
                               eos_batch_soundspeed_from_internal_energy_block);
    expect_batch_equals_scalar("T", rho, u, mat, gas_temperature_from_internal_energy,
                               eos_batch_temperature_from_internal_energy,
                               eos_batch_temperature_from_internal_energy_block);
    expect_batch_equals_scalar("s", rho, u, mat, gas_entropy_from_internal_energy,
                               eos_batch_entropy_from_internal_energy,
                               eos_batch_entropy_from_internal_energy_block);
  }
}

TEST_F(SpeedPaths, BatchEqualsScalar) { check_batch_equals_scalar({0, 100, 101, 102, 103, 104}, ""); }

/* eos_expf, the exponential of Tillotson's P in the scalar kernel and the
 * batch alike: within half a float ulp (plus its 2.3e-13 relative) of exp
 * in double on a sample of every 61st float of [-104, 89], subnormal
 * results included; the clamped ends and NaN as libm's expf. */
TEST(VectorMath, ExpfIsWithinHalfAnUlp) {
  long n = 0, vs_libm = 0;
  double worst = 0;
  for (int sign = 0; sign < 2; ++sign) {
    const float end = sign ? -104.f : 89.f;
    uint32_t last;
    std::memcpy(&last, &end, sizeof last);
    for (uint32_t b = sign ? 0x80000000u : 0u; b <= last; b += 61) {
      float x;
      std::memcpy(&x, &b, sizeof x);
      const float y = eos_expf(x);
      const double ref = std::exp((double)x);
      const float r = (float)ref;
      ++n;
      vs_libm += !same_bits(y, std::exp(x));
      if (std::isinf(r)) {
        ASSERT_TRUE(std::isinf(y) || y == FLT_MAX) << x;
        continue;
      }
      /* One ulp at r: the spacing of floats there (2^-149 for subnormals). */
      const double ulp = (double)std::nextafter(std::fabs(r), INFINITY) - std::fabs(r);
      const double err = std::fabs((double)y - ref) / ulp;
      worst = std::max(worst, err);
      ASSERT_LE(err, 0.5 + 1e-5) << "x = " << x << ": " << y << " against " << ref;
    }
  }
  std::printf("[ expf   ] %ld floats: worst %.6f ulp; %ld differ from this libm's expf\n", n,
              worst, vs_libm);
  EXPECT_GT(n, 30000000L);
  EXPECT_TRUE(std::isnan(eos_expf(NAN)));
  EXPECT_EQ(eos_expf(INFINITY), INFINITY);
  EXPECT_EQ(eos_expf(-INFINITY), 0.f);
  EXPECT_EQ(eos_expf(89.f), INFINITY);
  EXPECT_EQ(eos_expf(-104.f), 0.f);
  EXPECT_EQ(eos_expf(0.f), 1.f);
  EXPECT_EQ(eos_expf(-0.f), 1.f);
  EXPECT_TRUE(std::isfinite(eos_expf(88.72283f)));
  EXPECT_GT(eos_expf(-103.9f), 0.f); /* subnormal */
}

/* Tillotson's P through the batch (its own vectorised lane plus the scalar
 * kernel for NaN and overflow) against the scalar kernel, to the bit, in
 * every branch of every preset: condensed, cold, expanded hot, the hybrid
 * blend, the water/ice taper (eta_zero < eta < eta_min) and below eta_zero,
 * the P_min floor, the seams themselves and a float either side, u <= 0,
 * rho <= 0, NaN, inf, and lengths that leave every remainder of a vector. */
TEST_F(SpeedPaths, TillotsonBatchPressureIsTheScalarKernelInEveryBranch) {
  const std::vector<int> ids = {100, 101, 102, 103, 104};
  ASSERT_EQ(init_with(ids, "", ""), EOS_SUCCESS) << eos_last_error_message();
  long branch[5] = {0, 0, 0, 0, 0}; /* cold, hot, hybrid, taper, below eta_zero */
  for (int id : ids) {
    const Til_params &m = eos_planetary_material(id)->p.Til;
    std::vector<float> etas = {1e-30f, 1e-6f, 1e-3f, 0.05f, 0.3f, 0.5f, 0.8f, 0.95f, 1.f,
                               1.05f, 1.5f, 3.f, 10.f, 1e3f, m.eta_zero, m.eta_min};
    for (float e : {1.f, m.eta_zero, m.eta_min}) {
      etas.push_back(std::nextafter(e, 0.f));
      etas.push_back(std::nextafter(e, 2.f));
    }
    for (int k = 0; k < 40; ++k) etas.push_back(m.eta_zero + (1.2f - m.eta_zero) * k / 40.f);
    std::vector<float> us = {0.f, -1.f, 1e-20f, 1e-3f * m.u_iv, 0.5f * m.u_iv, m.u_iv,
                             0.5f * (m.u_iv + m.u_cv), m.u_cv, 2.f * m.u_cv, 100.f * m.u_cv,
                             1e30f, FLT_MAX};
    for (float u : {m.u_iv, m.u_cv}) {
      us.push_back(std::nextafter(u, 0.f));
      us.push_back(std::nextafter(u, INFINITY));
    }
    for (int k = 1; k < 20; ++k) us.push_back(m.u_iv + (m.u_cv - m.u_iv) * k / 20.f);
    std::vector<float> rho, u;
    for (float e : etas)
      for (float x : us) {
        rho.push_back(e * m.rho_0);
        u.push_back(x);
        const float eta = rho.back() / m.rho_0, uu = x > 0.f ? x : 0.f;
        const bool cold = 1.f < eta || uu < m.u_iv, hot = !cold && eta < 1.f && m.u_cv < uu;
        ++branch[cold ? 0 : hot ? 1 : 2];
        if (!hot && eta >= m.eta_zero && eta < m.eta_min) ++branch[3];
        if (!hot && eta < m.eta_zero) ++branch[4];
      }
    for (float bad : {0.f, -1.f, NAN, INFINITY, -INFINITY, FLT_MIN, FLT_MAX}) {
      rho.push_back(bad);
      u.push_back(m.u_cv);
      rho.push_back(m.rho_0);
      u.push_back(bad);
    }
    /* Every start and length modulo 16 and a run longer than a block. */
    std::vector<float> out(rho.size());
    for (size_t start = 0; start < 16; ++start)
      for (size_t len : {(size_t)1, (size_t)7, (size_t)15, (size_t)17, rho.size() - start}) {
        if (start + len > rho.size()) continue;
        std::fill(out.begin(), out.end(), -7.f);
        eos_batch_pressure_from_internal_energy_block(
            len, rho.data() + start, u.data() + start, (enum eos_planetary_material_id)id,
            out.data() + start);
        for (size_t k = start; k < start + len; ++k) {
          const float want = Til_pressure_from_internal_energy(rho[k], u[k], &m);
          ASSERT_TRUE(same_bits(out[k], want) || (std::isnan(out[k]) && std::isnan(want)))
              << "material " << id << " rho " << rho[k] << " u " << u[k] << ": batch "
              << out[k] << ", scalar " << want;
        }
        ASSERT_EQ(start ? out[start - 1] : -7.f, -7.f) << "wrote before its range";
      }
    ASSERT_GT(rho.size(), (size_t)1024);
  }
  for (int b = 0; b < 5; ++b) EXPECT_GT(branch[b], 0) << "branch " << b << " not reached";
}

TEST_F(SpeedPaths, BatchEqualsScalarWithTables) {
  EOSKIT_NEED_TABLES("HM80_ice.txt", "SESAME_iron_2140.txt", "SS08_water.txt", "CD21_HHe.txt");
  check_batch_equals_scalar({0, 100, 101, 102, 103, 104, 201, 300, 303, 307}, table_dir());
}

/* ---- The optional resampled mode (EoS:table_resample_cells_per_octave) ---- */

std::string resample_yaml(int cpo) {
  return "EoS:\n  table_resample_cells_per_octave: " + std::to_string(cpo) + "\n";
}

float bits_to_float(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

/* A random state in a random cell of the table (rho_i, row i's u knots;
 * not the first T column). */
void random_table_state(const SESAME_params &m, std::mt19937 &g, float &rho, float &u) {
  std::uniform_real_distribution<float> U(0, 1);
  const int i = g() % (m.num_rho - 1), j = 1 + g() % (m.num_T - 2);
  const float *row = m.log_u + (size_t)i * m.num_T;
  const float w = U(g), f = U(g);
  rho = std::exp(m.log_rho[i] + w * (m.log_rho[i + 1] - m.log_rho[i]));
  u = std::exp(row[j] + f * (row[j + 1] - row[j]));
}

/* Median relative error of resampled P against the exact kernel over random
 * in-table states in the cells the grid interpolates (the others take the
 * exact path); also checks the invariants of the mode on the way. */
double check_resampled(int id, const SESAME_params &m) {
  SESAME_params ex = m;
  ex.rs_P = nullptr;
  EXPECT_NE(m.rs_P, nullptr) << id;
  /* Nodes: the grid holds the exact values. */
  for (uint32_t i = 0; i < (m.rs_rho_nb >> m.rs_shift); i += 7)
    for (int j = 0; j < m.rs_nu - 1; j += 5) {
      const float rho = bits_to_float(m.rs_rho_b0 + (i << m.rs_shift));
      const float u = bits_to_float(m.rs_u_b0 + ((uint32_t)j << m.rs_shift));
      EXPECT_TRUE(same_value(SESAME_pressure_from_internal_energy(rho, u, &m),
                            SESAME_pressure_from_internal_energy(rho, u, &ex)))
          << id << " node " << i << "," << j;
      EXPECT_TRUE(same_value(SESAME_temperature_from_internal_energy(rho, u, &m),
                            SESAME_temperature_from_internal_energy(rho, u, &ex)));
    }
  /* Outside the grid (and for bad inputs) the exact path, bit for bit. */
  const float lo_rho = bits_to_float(m.rs_rho_b0), lo_u = bits_to_float(m.rs_u_b0);
  const float outs[][2] = {{0.5f * lo_rho, 10.f * lo_u}, {2.f * lo_rho, 0.5f * lo_u},
                           {1e30f, 10.f * lo_u},         {2.f * lo_rho, 1e35f},
                           {-1.f, 10.f * lo_u},          {2.f * lo_rho, NAN},
                           {INFINITY, 10.f * lo_u},      {1e-45f, 1e-45f}};
  for (const auto &o : outs) {
    EXPECT_TRUE(same_value(SESAME_pressure_from_internal_energy(o[0], o[1], &m),
                          SESAME_pressure_from_internal_energy(o[0], o[1], &ex)))
        << id << " " << o[0] << " " << o[1];
    EXPECT_TRUE(same_value(SESAME_soundspeed_from_internal_energy(o[0], o[1], &m),
                          SESAME_soundspeed_from_internal_energy(o[0], o[1], &ex)));
  }
  /* In the grid: finite, c_s > 0, and the error of the interpolation. */
  std::mt19937 g(id);
  std::vector<double> err;
  for (int k = 0; k < 20000; ++k) {
    float rho, u;
    random_table_state(m, g, rho, u);
    const float P = SESAME_pressure_from_internal_energy(rho, u, &m);
    const float c = SESAME_soundspeed_from_internal_energy(rho, u, &m);
    EXPECT_TRUE(std::isfinite(P) && P >= 0.f) << id << " rho=" << rho << " u=" << u;
    EXPECT_TRUE(std::isfinite(c) && c > 0.f) << id << " rho=" << rho << " u=" << u;
    EXPECT_TRUE(std::isfinite(SESAME_temperature_from_internal_energy(rho, u, &m)));
    EXPECT_TRUE(std::isfinite(SESAME_entropy_from_internal_energy(rho, u, &m)));
    const float P_ex = SESAME_pressure_from_internal_energy(rho, u, &ex);
    int cell;
    float t_rho, t_u;
    const bool interpolated = sesame_rs_cell(&m, rho, u, &cell, &t_rho, &t_u) &&
                              !(m.rs_exact[cell] & SESAME_RS_EXACT_P);
    if (interpolated && P_ex > 0.f) err.push_back(std::fabs(P - P_ex) / P_ex);
  }
  std::sort(err.begin(), err.end());
  return err.empty() ? 1. : err[err.size() / 2];
}

/* p99 and max of the relative error of resampled P, c_s and T against the
 * exact kernels, over random states in the table's cells. */
struct Tails {
  double p99 = 0, max = 0;
};
Tails resampled_tails(int id, const SESAME_params &m) {
  SESAME_params ex = m;
  ex.rs_P = nullptr;
  std::mt19937 g(7 * id);
  std::vector<double> err;
  for (int k = 0; k < 30000; ++k) {
    float rho, u;
    random_table_state(m, g, rho, u);
    auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
    err.push_back(std::max({rel(SESAME_pressure_from_internal_energy(rho, u, &m),
                                SESAME_pressure_from_internal_energy(rho, u, &ex)),
                            rel(SESAME_soundspeed_from_internal_energy(rho, u, &m),
                                SESAME_soundspeed_from_internal_energy(rho, u, &ex)),
                            rel(SESAME_temperature_from_internal_energy(rho, u, &m),
                                SESAME_temperature_from_internal_energy(rho, u, &ex))}));
  }
  std::sort(err.begin(), err.end());
  return {err[err.size() * 99 / 100], err.back()};
}

/* Where the table is not smooth at the chosen resolution, the cells use
 * the exact path: the tails are bounded, not only the median.  Before, the
 * hard table had p99 2.9e4 and SS08 (303) p99 1.0 at 4 cells per octave;
 * the real tables keep a max below 0.05 (it was 1), the hard table, whose
 * T rows are flatter than float resolution, only its p99. */
void expect_resampled_tails_bounded(int id, const std::string &dir) {
  TempDir d;
  for (int cpo : {4, 8}) {
    eos_clean();
    const int rc = id == 900 ? init_hard_table(d, "  table_resample_cells_per_octave: " +
                                                      std::to_string(cpo) + "\n")
                             : init_with({id}, dir, resample_yaml(cpo));
    ASSERT_EQ(rc, EOS_SUCCESS) << eos_last_error_message();
    const Tails t = resampled_tails(id, eos_planetary_material(id)->p.SESAME);
    std::printf("[ resamp ] material %d, %d cells per octave: P, c_s, T worst of three: "
                "p99 %.2e, max %.2e\n",
                id, cpo, t.p99, t.max);
    EXPECT_LT(t.p99, 1e-2) << id << " at " << cpo;
    if (id != 900) {
      EXPECT_LT(t.max, 0.05) << id << " at " << cpo;
    }
  }
}

TEST_F(SpeedPaths, ResampledModeBoundsItsWorstCase) { expect_resampled_tails_bounded(900, ""); }

TEST_F(SpeedPaths, ResampledModeBoundsItsWorstCaseOnRealTables) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt", "SS08_water.txt", "CD21_HHe.txt");
  for (int id : {300, 303, 307}) expect_resampled_tails_bounded(id, table_dir());
}

/* The SESAME batch in the resampled mode (its own vectorised lane with
 * gathers, registered in families.def) against the scalar kernels, to the
 * bit: states inside the grid, in its exact cells, on its edges, outside
 * it, and u, rho <= 0, subnormal, inf and NaN, with lengths that leave every
 * vector remainder and cross a block. */
void expect_resampled_batch_is_scalar(int id) {
  const SESAME_params &m = eos_planetary_material(id)->p.SESAME;
  ASSERT_NE(m.rs_P, nullptr);
  std::mt19937 g(5);
  std::uniform_real_distribution<float> U(0, 1);
  auto from_bits = [](uint32_t b) {
    float x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  };
  std::vector<float> rho, u;
  long inside = 0, exact = 0;
  for (int k = 0; k < 5000; ++k) {
    /* Float bits uniform over the grid's box and a margin either side. */
    const double fr = -0.05 + 1.1 * U(g), fu = -0.05 + 1.1 * U(g);
    rho.push_back(from_bits((uint32_t)((double)m.rs_rho_b0 + fr * m.rs_rho_nb)));
    u.push_back(from_bits((uint32_t)((double)m.rs_u_b0 + fu * m.rs_u_nb)));
    int cell;
    float tr, tu;
    if (sesame_rs_cell(&m, rho.back(), u.back(), &cell, &tr, &tu)) {
      ++inside;
      exact += m.rs_exact[cell] != 0;
    }
  }
  for (uint32_t b : {m.rs_rho_b0, m.rs_rho_b0 - 1, m.rs_rho_b0 + m.rs_rho_nb - 1,
                     m.rs_rho_b0 + m.rs_rho_nb})
    for (uint32_t c : {m.rs_u_b0, m.rs_u_b0 - 1, m.rs_u_b0 + m.rs_u_nb - 1, m.rs_u_b0 + m.rs_u_nb}) {
      rho.push_back(from_bits(b));
      u.push_back(from_bits(c));
    }
  for (float bad : {0.f, -1.f, 1e-40f, NAN, INFINITY, -INFINITY}) {
    rho.push_back(bad);
    u.push_back(u[0]);
    rho.push_back(rho[0]);
    u.push_back(bad);
  }
  EXPECT_GT(inside, 4000) << id;
  EXPECT_LT(inside, (long)rho.size()) << id;
  std::printf("[ resamp ] material %d batch: %zu states, %ld in the grid (%ld in exact cells)\n",
              id, rho.size(), inside, exact);
  struct Fn {
    const char *name;
    float (*scalar)(float, float, enum eos_planetary_material_id);
    void (*block)(size_t, const float *, const float *, enum eos_planetary_material_id, float *);
  };
  const Fn fns[] = {
      {"P", gas_pressure_from_internal_energy, eos_batch_pressure_from_internal_energy_block},
      {"c_s", gas_soundspeed_from_internal_energy, eos_batch_soundspeed_from_internal_energy_block},
      {"T", gas_temperature_from_internal_energy, eos_batch_temperature_from_internal_energy_block},
      {"s", gas_entropy_from_internal_energy, eos_batch_entropy_from_internal_energy_block}};
  std::vector<float> out(rho.size());
  for (const Fn &f : fns)
    for (size_t start : {(size_t)0, (size_t)3, (size_t)13})
      for (size_t len : {(size_t)1, (size_t)9, (size_t)1025, rho.size() - start}) {
        f.block(len, rho.data() + start, u.data() + start, (enum eos_planetary_material_id)id,
                out.data() + start);
        for (size_t k = start; k < start + len; ++k) {
          const float want = f.scalar(rho[k], u[k], (enum eos_planetary_material_id)id);
          ASSERT_TRUE(same_bits(out[k], want) || (std::isnan(out[k]) && std::isnan(want)))
              << f.name << " material " << id << " rho " << rho[k] << " u " << u[k]
              << ": batch " << out[k] << ", scalar " << want;
        }
      }
}

TEST_F(SpeedPaths, ResampledBatchIsTheScalarKernel) {
  TempDir d;
  ASSERT_EQ(init_hard_table(d, "  table_resample_cells_per_octave: 8\n"), EOS_SUCCESS)
      << eos_last_error_message();
  expect_resampled_batch_is_scalar(900);
}

TEST_F(SpeedPaths, ResampledBatchIsTheScalarKernelOnRealTables) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt", "SS08_water.txt", "CD21_HHe.txt");
  ASSERT_EQ(init_with({300, 303, 307}, table_dir(), resample_yaml(16)), EOS_SUCCESS)
      << eos_last_error_message();
  for (int id : {300, 303, 307}) expect_resampled_batch_is_scalar(id);
}

TEST_F(SpeedPaths, ResampledModeIsOffByDefault) {
  TempDir d;
  ASSERT_EQ(init_hard_table(d), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_EQ(eos_planetary_material(900)->p.SESAME.rs_P, nullptr);
}

TEST_F(SpeedPaths, ResampledModeOnAHardTable) {
  TempDir d;
  for (int cpo : {1, 8, 16}) {
    eos_clean();
    ASSERT_EQ(init_hard_table(d, "  table_resample_cells_per_octave: " + std::to_string(cpo) +
                                     "\n"),
              EOS_SUCCESS)
        << eos_last_error_message();
    const double med = check_resampled(900, eos_planetary_material(900)->p.SESAME);
    std::printf("[ resamp ] hard table, %d cells per octave: median |dP|/P %.2e\n", cpo, med);
  }
}

TEST_F(SpeedPaths, ResampledModeErrorFallsWithResolution) {
  EOSKIT_NEED_TABLES("SESAME_basalt_7530.txt", "CD21_HHe.txt");
  for (int id : {301, 307}) {
    double prev = 1.;
    for (int cpo : {4, 16}) {
      eos_clean();
      ASSERT_EQ(init_with({id}, table_dir(), resample_yaml(cpo)), EOS_SUCCESS)
          << eos_last_error_message();
      const double med = check_resampled(id, eos_planetary_material(id)->p.SESAME);
      std::printf("[ resamp ] material %d, %d cells per octave: median |dP|/P %.2e\n", id, cpo,
                  med);
      EXPECT_LT(med, cpo == 4 ? 1e-2 : 1e-3) << id << " at " << cpo;
      EXPECT_LT(med, prev) << id << ": finer grid, larger error";
      prev = med;
    }
  }
}

TEST_F(SpeedPaths, ResampledModeRejectsBadSettings) {
  TempDir d;
  for (const char *bad : {"3", "-4", "512", "x"}) {
    eos_clean();
    ASSERT_EQ(init_hard_table(d, "  table_resample_cells_per_octave: " + std::string(bad) + "\n"),
              EOS_EINVAL)
        << bad;
    const std::string msg = eos_last_error_message();
    EXPECT_NE(msg.find("table_resample_cells_per_octave"), std::string::npos) << msg;
    EXPECT_NE(msg.find("power of 2"), std::string::npos) << msg;
  }
}

TEST_F(SpeedPaths, ResampledModeRefusesTooFineAGridForAWideTable) {
  EOSKIT_NEED_TABLES("SESAME_basalt_7530.txt");
  /* Too fine for a wide table: a clear error naming the material. */
  ASSERT_EQ(init_with({301}, table_dir(), resample_yaml(256)), EOS_EINVAL);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find("301"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fewer cells per octave"), std::string::npos) << msg;
}

}  // namespace

/* The fast Tillotson inverses against the sampling methods they replace
 * (til_density_from_pressure_and_*_scan_d, kept as the reference): the same
 * root to 1e-9 in rho, over a dense sample of every preset material --
 * densities from rho_min to rho_max and beyond, every region (cold, hybrid,
 * hot, the water/ice taper), pressures at and below the P_min floor, above
 * P(rho_max), references on either side of multiple roots. */
TEST_F(SpeedPaths, TillotsonFastInversesEqualTheSamplingMethods) {
  ASSERT_EQ(init_with({100, 101, 102, 103, 104}, "", ""), EOS_SUCCESS) << eos_last_error_message();
  for (int id : {100, 101, 102, 103, 104}) {
    const Til_params &p = eos_planetary_material(id)->p.Til;
    const double lr0 = std::log((double)p.rho_min) - 0.3, lr1 = std::log((double)p.rho_max) + 0.3;
    long n_PT = 0, n_Pu = 0, same_PT = 0, same_Pu = 0;
    double worst_PT = 0, worst_Pu = 0;
    auto rel = [](double a, double b) {
      return a == b ? 0. : std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300);
    };
    std::mt19937 g(id);
    std::uniform_real_distribution<double> U(0, 1);
    for (int i = 0; i <= 400; ++i) {
      const double rho = std::exp(lr0 + (lr1 - lr0) * i / 400);
      for (double T : {0., 1., 30., 300., 1e3, 3e3, 1e4, 3e4, 1e5, 1e6}) {
        const double u = til_u_cold_d(&p, rho) + p.C_V * T;
        for (double f : {1., 0.5, 1.5, 1e-3, -1.})
          for (double P : {til_P_d(&p, rho, u, nullptr, nullptr) * f, (double)p.P_min,
                           (double)p.P_min * (1 - 1e-7) - 1.}) {
            const double a = til_density_from_pressure_and_temperature_d(&p, P, T);
            const double b = til_density_from_pressure_and_temperature_scan_d(&p, P, T);
            ASSERT_LE(rel(a, b), 1e-9) << id << " rho(P,T): P=" << P << " T=" << T;
            worst_PT = std::fmax(worst_PT, rel(a, b));
            same_PT += (float)a == (float)b;
            ++n_PT;
          }
      }
      for (int j = 0; j < 12; ++j) {
        const double u = j == 0 ? 0. : p.u_iv * std::exp(std::log(1e-3) + std::log(3e5) * U(g));
        const double P = til_P_d(&p, rho, u, nullptr, nullptr) * (j % 5 == 4 ? 0.7 : 1.);
        for (double f : {1., 0.9, 0.999, 1.001, 1.1, 0.5, 2., 10., 0.1})
          for (double rr : {rho * f, std::exp(lr0 + (lr1 - lr0) * U(g))}) {
            const double a = til_density_from_pressure_and_internal_energy_d(&p, P, u, rr, -1.);
            const double b =
                til_density_from_pressure_and_internal_energy_scan_d(&p, P, u, rr, -1.);
            ASSERT_LE(rel(a, b), 1e-9)
                << id << " rho(P,u): P=" << P << " u=" << u << " rho_ref=" << rr;
            worst_Pu = std::fmax(worst_Pu, rel(a, b));
            same_Pu += (float)a == (float)b;
            ++n_Pu;
          }
      }
    }
    std::printf("[ inverse ] %d rho(P,T): %ld states, %ld equal in float, max rel. diff %.1e; "
                "rho(P,u): %ld states, %ld equal in float, max rel. diff %.1e\n",
                id, n_PT, same_PT, worst_PT, n_Pu, same_Pu, worst_Pu);
  }
}
