/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* The HDF5 cache of prepared planetary materials (src/tables/table_cache.*):
 *  - XXH64 against its published value for empty input;
 *  - round trip: a material loaded from the cache gives bit-identical P, c_s,
 *    T and s to one built afresh, on a grid of states, for a synthetic
 *    SESAME-style table, Tillotson granite, and (from the mirror) SESAME
 *    iron 2140 and HM80 ice; the second start reads the file and does not
 *    rewrite it;
 *  - stale keys: a modified table or other internal units rebuild and rewrite
 *    (results equal a fresh build of the new input); touching a table (same
 *    bytes) keeps the cache: the key is the content;
 *  - corrupt caches (flipped bytes, truncation, garbage, a wrong key in
 *    place) are detected, rebuilt and rewritten, never used;
 *  - a cache folder that is missing or not a folder does not break
 *    initialisation.
 * TableCache.DISABLED_InitTimes (run it with --gtest_also_run_disabled_tests
 * --gtest_filter=*InitTimes) times the 5 Tillotson + 10 mirrored tables from
 * text and from the cache. */
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "tables/cache_schema.hpp"
#include "tables/table_cache.hpp"
#include "test_util.hpp"

namespace {

namespace CS = eoskit::tables::cache_schema;

using eoskit::test::table_dir;
using eoskit::test::TempDir;

bool exists(const std::string &p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

/* Identity of a file's current version: a rewrite (temp file + rename)
 * gives a new inode. */
struct FileId {
  ino_t ino = 0;
  long long mtime_ns = 0;
  bool operator==(const FileId &o) const { return ino == o.ino && mtime_ns == o.mtime_ns; }
};
FileId file_id(const std::string &p) {
  struct stat st;
  FileId id;
  if (stat(p.c_str(), &st) == 0) {
    id.ino = st.st_ino;
    id.mtime_ns = (long long)st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
  }
  return id;
}

/* A small SESAME-style table in SWIFT's format (12 header lines, date,
 * sizes, rho, T, then u P c s for each (T, rho)); `bump` changes one
 * pressure so that the bytes and the result differ. */
std::string synthetic_sesame(double bump = 1.0) {
  std::vector<double> rho = {0}, T = {0};
  for (int i = 0; i < 40; ++i) rho.push_back(std::pow(10., -2 + 6. * i / 39));
  for (int j = 0; j < 30; ++j) T.push_back(std::pow(10., 1 + 5. * j / 29));
  return eoskit::test::sesame_table_text(
      "synthetic cache test table", 20240101, rho, T, [&](size_t i, size_t j) {
        const double r = rho[i], t = T[j];
        double u = 1e5 * r + 2e3 * t, P = 0.5 * r * u, c = std::sqrt(u),
               s = 1e3 * std::log(t + 1);
        if (j == 10 && i == 20) P *= bump;
        if (j % 9 == 4 && i % 4 == 0) c = 0; /* log_c = -inf entries */
        if (i == 0 || j == 0) u = P = c = s = 0;
        return std::array<double, 4>{u, P, c, s};
      });
}

struct InitSetup {
  std::string params_file;   /* YAML */
  std::string table_dir;     /* "" none */
  std::vector<int> ids;
};

int init(const InitSetup &s, const std::string &cache_dir) {
  eos_init_options o{};
  o.parameter_file = s.params_file.c_str();
  o.table_directory = s.table_dir.empty() ? nullptr : s.table_dir.c_str();
  o.material_ids = s.ids.data();
  o.num_material_ids = s.ids.size();
  o.cache_directory = cache_dir.empty() ? nullptr : cache_dir.c_str();
  o.verbose = std::getenv("EOSKIT_CACHE_TEST_VERBOSE") ? 1 : 0;
  return eos_init_with_options(&o);
}

/* P, c_s, T, s on a log grid of states for every material of s (bit
 * patterns), from the currently initialised EoS. */
std::vector<unsigned> sample(const InitSetup &s) {
  std::vector<unsigned> out;
  auto bits = [&](float v) {
    unsigned b;
    std::memcpy(&b, &v, sizeof b);
    out.push_back(b);
  };
  for (int id : s.ids) {
    const auto m = (enum eos_planetary_material_id)id;
    for (int i = 0; i < 24; ++i)
      for (int j = 0; j < 24; ++j) {
        const float rho = (float)std::pow(10., -1.5 + 6. * i / 23);
        const float u = (float)std::pow(10., 2. + 7. * j / 23);
        bits(gas_pressure_from_internal_energy(rho, u, m));
        bits(gas_soundspeed_from_internal_energy(rho, u, m));
        bits(gas_temperature_from_internal_energy(rho, u, m));
        bits(gas_specific_entropy_from_internal_energy(rho, u, m));
      }
  }
  return out;
}

/* A fresh (uncached) build's samples. */
std::vector<unsigned> fresh(const InitSetup &s) {
  EXPECT_EQ(init(s, ""), EOS_SUCCESS) << eos_last_error_message();
  auto v = sample(s);
  eos_clean();
  return v;
}

std::vector<unsigned> cached(const InitSetup &s, const std::string &dir) {
  EXPECT_EQ(init(s, dir), EOS_SUCCESS) << eos_last_error_message();
  auto v = sample(s);
  eos_clean();
  return v;
}

std::string cache_file(const std::string &dir, int id) {
  return dir + "/" + CS::file_prefix + std::to_string(id) + CS::file_suffix;
}

/* A synthetic table (custom_0, ID 900) plus Tillotson granite (101). */
struct SyntheticCase {
  TempDir d;
  TempDir cache;
  InitSetup s;
  SyntheticCase(const std::string &units_yaml = "") {
    std::ofstream(d.file("synthetic.txt")) << synthetic_sesame();
    s.params_file = d.file("params.yml");
    std::ofstream(s.params_file) << units_yaml << "EoS:\n  planetary_custom_0_table_file: "
                                 << d.file("synthetic.txt") << "\n";
    s.ids = {101, 900};
  }
};

std::vector<char> slurp(const std::string &p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const std::string &p, const std::vector<char> &b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(b.data(), (std::streamsize)b.size());
}

}  // namespace

TEST(TableCache, Xxh64KnownValue) {
  EXPECT_EQ(eoskit::tables::cache::xxh64("", 0), 0xEF46DB3751D8E999ULL);
  /* Every length class (tail of 0-31 bytes, one and two 32-byte stripes)
   * gives distinct values and depends on every byte. */
  std::vector<unsigned char> b(80);
  for (size_t i = 0; i < b.size(); ++i) b[i] = (unsigned char)(i * 37 + 1);
  for (size_t n : {1, 4, 7, 8, 31, 32, 33, 64, 79}) {
    const auto h = eoskit::tables::cache::xxh64(b.data(), n);
    b[n - 1] ^= 1;
    EXPECT_NE(h, eoskit::tables::cache::xxh64(b.data(), n)) << n;
    b[n - 1] ^= 1;
  }
}

TEST(TableCache, LoadRejectsWhatStoreWrote) {
  namespace C = eoskit::tables::cache;
  TempDir d;
  const std::string f = d.file("entry.h5");
  struct P {
    int n;
    double x;
  } p{3, 2.5}, q{};
  std::vector<float> a = {1.f, 2.f, -HUGE_VALF};
  std::vector<double> b = {1., 2., 3.};
  std::vector<unsigned short> c = {7, 8};
  std::string why;
  auto arrays = [&](bool minus_inf) {
    return std::vector<C::Array>{C::array("a", a, minus_inf), C::array("b", b), C::array("c", c)};
  };
  ASSERT_TRUE(C::store(f, "k1", &p, sizeof p, arrays(true), why)) << why;
  std::vector<float> a2;
  std::vector<double> b2;
  std::vector<unsigned short> c2;
  const std::vector<C::Array> back = {C::array("a", a2, true), C::array("b", b2),
                                      C::array("c", c2)};
  ASSERT_TRUE(C::load(f, "k1", &q, sizeof q, back, why)) << why;
  EXPECT_EQ(std::memcmp(&p, &q, sizeof p), 0);
  EXPECT_EQ(a2.size(), 3u);
  EXPECT_EQ(b2, b);
  EXPECT_EQ(c2, c);
  EXPECT_FALSE(C::load(f, "k2", &q, sizeof q, back, why)); /* other key */
  EXPECT_NE(why.find("key"), std::string::npos) << why;
  EXPECT_FALSE(C::load(f, "k1", &q, sizeof q - 1, back, why)); /* other struct size */
  /* -inf where it is not allowed; NaN anywhere (checksums are right). */
  const std::vector<C::Array> strict = {C::array("a", a2, false), C::array("b", b2),
                                        C::array("c", c2)};
  EXPECT_FALSE(C::load(f, "k1", &q, sizeof q, strict, why));
  EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
  b[1] = std::nan("");
  ASSERT_TRUE(C::store(f, "k1", &p, sizeof p, arrays(true), why)) << why;
  EXPECT_FALSE(C::load(f, "k1", &q, sizeof q, back, why));
  EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
  /* A missing array, a store into a missing folder. */
  std::vector<double> extra;
  auto more = back;
  more.push_back(C::array("missing", extra));
  EXPECT_FALSE(C::load(f, "k1", &q, sizeof q, more, why));
  EXPECT_FALSE(C::store(d.file("no/such/dir/x.h5"), "k1", &p, sizeof p, arrays(true), why));
  EXPECT_FALSE(exists(d.file("no/such/dir")));
}

TEST(TableCache, RoundTripSyntheticAndTillotson) {
  SyntheticCase c;
  const auto want = fresh(c.s);
  ASSERT_FALSE(exists(cache_file(c.cache.path(), 900)));
  EXPECT_EQ(cached(c.s, c.cache.path()), want); /* miss: builds and stores */
  ASSERT_TRUE(exists(cache_file(c.cache.path(), 900)));
  ASSERT_TRUE(exists(cache_file(c.cache.path(), 101)));
  const FileId a = file_id(cache_file(c.cache.path(), 900));
  const FileId b = file_id(cache_file(c.cache.path(), 101));
  EXPECT_EQ(cached(c.s, c.cache.path()), want); /* hit */
  EXPECT_TRUE(file_id(cache_file(c.cache.path(), 900)) == a) << "a hit must not rewrite";
  EXPECT_TRUE(file_id(cache_file(c.cache.path(), 101)) == b) << "a hit must not rewrite";
  /* No temporary file is left behind. */
  for (const auto &e : std::filesystem::directory_iterator(c.cache.path()))
    EXPECT_EQ(e.path().string().find(CS::temp_infix), std::string::npos) << e.path();
}

/* The cache holds u and du/dy of the isentropes only; the two other
 * columns are recomputed on load and must equal the build's bit for bit,
 * as must the cold curve. */
TEST(TableCache, TillotsonTablesFromCacheAreBitIdentical) {
  SyntheticCase c;
  c.s.ids = {101};
  auto snapshot = [&](const std::string &dir) {
    EXPECT_EQ(init(c.s, dir), EOS_SUCCESS) << eos_last_error_message();
    const Til_params &p = eos_planetary_material(101)->p.Til;
    std::vector<double> v(p.isen, p.isen + 4 * (size_t)p.isen_nx * p.isen_ny);
    v.insert(v.end(), p.cold_u, p.cold_u + p.cold_n);
    v.insert(v.end(), p.cold_uxx_l, p.cold_uxx_l + p.cold_n);
    eos_clean();
    return v;
  };
  const auto built = snapshot("");
  (void)snapshot(c.cache.path()); /* miss: builds and stores */
  const std::string f = cache_file(c.cache.path(), 101);
  ASSERT_TRUE(exists(f));
  const FileId stored = file_id(f);
  const auto loaded = snapshot(c.cache.path());
  EXPECT_TRUE(file_id(f) == stored) << "the second init must be a hit";
  ASSERT_EQ(loaded.size(), built.size());
  EXPECT_EQ(std::memcmp(loaded.data(), built.data(), built.size() * sizeof(double)), 0);
}

TEST(TableCache, RoundTripMirroredTables) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt", "HM80_ice.txt");
  TempDir d, cache;
  InitSetup s;
  s.params_file = d.file("params.yml");
  std::ofstream(s.params_file) << "EoS:\n  planetary_use_SESAME_iron: 1\n";
  s.table_dir = table_dir();
  s.ids = {300, 201};
  const auto want = fresh(s);
  EXPECT_EQ(cached(s, cache.path()), want);
  const FileId a = file_id(cache_file(cache.path(), 300));
  EXPECT_EQ(cached(s, cache.path()), want);
  EXPECT_TRUE(file_id(cache_file(cache.path(), 300)) == a);
}

TEST(TableCache, ModifiedTableRebuilds) {
  SyntheticCase c;
  const auto old_values = cached(c.s, c.cache.path());
  const FileId before = file_id(cache_file(c.cache.path(), 900));
  const FileId til = file_id(cache_file(c.cache.path(), 101));
  std::ofstream(c.d.file("synthetic.txt"), std::ios::trunc) << synthetic_sesame(1.5);
  const auto want = fresh(c.s);
  ASSERT_NE(want, old_values);
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
  EXPECT_FALSE(file_id(cache_file(c.cache.path(), 900)) == before) << "stale entry not rewritten";
  EXPECT_TRUE(file_id(cache_file(c.cache.path(), 101)) == til) << "Tillotson entry still valid";
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
}

TEST(TableCache, TouchedTableKeepsCache) {
  SyntheticCase c;
  const auto want = cached(c.s, c.cache.path());
  const FileId before = file_id(cache_file(c.cache.path(), 900));
  std::filesystem::last_write_time(c.d.file("synthetic.txt"),
                                   std::filesystem::file_time_type::clock::now() +
                                       std::chrono::hours(1));
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
  EXPECT_TRUE(file_id(cache_file(c.cache.path(), 900)) == before);
}

TEST(TableCache, OtherUnitsRebuild) {
  SyntheticCase c;
  cached(c.s, c.cache.path());
  const FileId before = file_id(cache_file(c.cache.path(), 900));
  std::ofstream(c.s.params_file, std::ios::trunc)
      << "InternalUnitSystem:\n  UnitMass_in_cgs: 1e3\n  UnitLength_in_cgs: 1e2\n"
         "  UnitVelocity_in_cgs: 1e5\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n"
      << "EoS:\n  planetary_custom_0_table_file: " << c.d.file("synthetic.txt") << "\n";
  const auto want = fresh(c.s);
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
  EXPECT_FALSE(file_id(cache_file(c.cache.path(), 900)) == before);
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
}

TEST(TableCache, CorruptCacheRebuilds) {
  SyntheticCase c;
  const auto want = fresh(c.s);
  cached(c.s, c.cache.path());
  for (int id : {900, 101}) {
    const std::string f = cache_file(c.cache.path(), id);
    const std::vector<char> good = slurp(f);
    ASSERT_GT(good.size(), 4096u);
    std::vector<std::vector<char>> bad;
    /* One flipped bit at several places (superblock, metadata, data). */
    for (size_t at : {(size_t)8, (size_t)600, good.size() / 3, good.size() / 2,
                      good.size() - 100}) {
      auto b = good;
      b[at] ^= 0x10;
      bad.push_back(b);
    }
    bad.push_back(std::vector<char>(good.begin(), good.begin() + good.size() / 2)); /* truncated */
    bad.push_back(std::vector<char>(good.begin(), good.begin() + 100));
    bad.push_back(std::vector<char>());                                              /* empty */
    bad.push_back(std::vector<char>(5000, 'x'));                                      /* garbage */
    for (size_t k = 0; k < bad.size(); ++k) {
      spit(f, bad[k]);
      const FileId corrupt = file_id(f);
      EXPECT_EQ(cached(c.s, c.cache.path()), want) << "material " << id << ", case " << k;
      EXPECT_FALSE(file_id(f) == corrupt) << "material " << id << ", case " << k
                                          << ": not rewritten";
      EXPECT_EQ(slurp(f).size(), good.size()) << "material " << id << ", case " << k;
    }
  }
}

TEST(TableCache, EntryOfAnotherMaterialIsRejected) {
  SyntheticCase c;
  const auto want = fresh(c.s);
  cached(c.s, c.cache.path());
  /* The granite entry put where the synthetic table's belongs: wrong key. */
  std::filesystem::copy_file(cache_file(c.cache.path(), 101), cache_file(c.cache.path(), 900),
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(cached(c.s, c.cache.path()), want);
}

TEST(TableCache, UnusableCacheFolderStillInitialises) {
  SyntheticCase c;
  const auto want = fresh(c.s);
  EXPECT_EQ(cached(c.s, c.cache.file("does/not/exist")), want);
  std::ofstream(c.cache.file("plain_file")) << "not a folder\n";
  EXPECT_EQ(cached(c.s, c.cache.file("plain_file")), want);
  /* A read-only folder (effective only when not running as root). */
  const std::string ro = c.cache.file("ro");
  std::filesystem::create_directory(ro);
  chmod(ro.c_str(), 0555);
  EXPECT_EQ(cached(c.s, ro), want);
  chmod(ro.c_str(), 0755);
}

TEST(TableCache, ParameterFileNamesTheCacheFolder) {
  SyntheticCase c;
  const auto want = fresh(c.s);
  std::ofstream(c.s.params_file, std::ios::app) << "  table_cache_directory: " << c.cache.path()
                                                << "\n";
  EXPECT_EQ(cached(c.s, ""), want);
  EXPECT_TRUE(exists(cache_file(c.cache.path(), 900)));
}

/* Initialisation of the 5 Tillotson materials and the 10 mirrored tables,
 * from text and from the cache, median of runs. */
TEST(TableCache, DISABLED_InitTimes) {
  EOSKIT_NEED_TABLES("HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt", "SESAME_iron_2140.txt",
                     "SESAME_basalt_7530.txt", "SESAME_water_7154.txt", "SS08_water.txt",
                     "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt");
  TempDir d, cache;
  InitSetup til, tab;
  til.params_file = tab.params_file = d.file("params.yml");
  std::ofstream(d.file("params.yml")) << "EoS:\n  planetary_use_Til_iron: 1\n";
  til.ids = {100, 101, 102, 103, 104};
  tab.ids = {200, 201, 202, 300, 301, 302, 303, 305, 306, 307};
  til.table_dir = tab.table_dir = table_dir();
  const int runs = std::getenv("EOSKIT_CACHE_BENCH_RUNS") ? std::atoi(std::getenv("EOSKIT_CACHE_BENCH_RUNS")) : 5;
  auto time_ms = [&](const InitSetup &s, const std::string &dir) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(init(s, dir), EOS_SUCCESS) << eos_last_error_message();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    eos_clean();
    return ms;
  };
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  time_ms(til, cache.path()); /* fill the cache */
  time_ms(tab, cache.path());
  std::vector<double> til_text, tab_text, til_c, tab_c, all_c;
  for (int r = 0; r < runs; ++r) {
    til_text.push_back(time_ms(til, ""));
    tab_text.push_back(time_ms(tab, ""));
    til_c.push_back(time_ms(til, cache.path()));
    tab_c.push_back(time_ms(tab, cache.path()));
  }
  InitSetup all = til;
  all.ids.insert(all.ids.end(), tab.ids.begin(), tab.ids.end());
  for (int r = 0; r < runs; ++r) all_c.push_back(time_ms(all, cache.path()));
  long long bytes = 0;
  for (const auto &e : std::filesystem::directory_iterator(cache.path())) bytes += e.file_size();
  std::printf("init times, median of %d runs (ms):\n", runs);
  std::printf("  5 Tillotson       from text %8.1f   from cache %6.2f\n", median(til_text), median(til_c));
  std::printf("  10 mirrored tables from text %8.1f   from cache %6.2f\n", median(tab_text), median(tab_c));
  std::printf("  all 15            from text %8.1f   from cache %6.2f (one init of all 15)\n",
              median(til_text) + median(tab_text), median(all_c));
  std::printf("  cache files: %.1f MB\n", bytes / 1e6);
}
