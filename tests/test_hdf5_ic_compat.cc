/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: HDF5 files as other tools write them and snapshot writing
 * under stress -- WoMa's layout (hard-linked spellings, BoxSize [0, 0, 0]),
 * two spellings with equal or different data, a /Parameters group of many
 * keys, and SIGTERM during a snapshot write.  Files are made here with the
 * HDF5 C API. */
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "io/ic_reader.hpp"
#include "io/snapshot_writer.hpp"
#include "sph_test_util.hpp"

using eoskit::Error;
using eoskit::Parameters;
using eoskit::UnitSystem;
using eoskit::io::ParticleSet;
using eoskit::io::SimHeader;
using eoskit::test::TempDir;

/* H5Aexists of this program counts its calls and forwards to HDF5's, so a
 * test can see whether the IC reader still calls it (HDF5 1.10 faults in it
 * on a corrupt file: fuzz/findings/). */
namespace {
long h5aexists_calls = 0;
}
extern "C" htri_t H5Aexists(hid_t obj, const char *name) {
  ++h5aexists_calls;
  using Fn = htri_t (*)(hid_t, const char *);
  static const Fn next = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "H5Aexists"));
  return next(obj, name);
}

namespace {

void attr(hid_t obj, const char *name, hid_t type, const void *data, hsize_t n) {
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Awrite(a, type, data), 0) << name;
  H5Aclose(a);
  H5Sclose(space);
}

void dataset(hid_t g, const char *name, hid_t file_type, hid_t mem_type, const void *data,
             hsize_t n, hsize_t columns) {
  const hsize_t dims[2] = {n, columns};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t d = H5Dcreate2(g, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0) << name;
  H5Dclose(d);
  H5Sclose(space);
}

/* A cloud of n particles centred on the origin, written as WoMa's
 * save_particle_data writes a planet (woma/misc/io.py): /Header with
 * BoxSize [0, 0, 0] and one-element arrays, /RuntimePars, /Units in SI,
 * double Coordinates, float fields, uint64 ParticleIDs, int32 MaterialIDs,
 * and SmoothingLength, InternalEnergy, Density as hard links to the plural
 * datasets.  `alias`: how the singular names are made ("link", "copy" of
 * the data, or "differ": a copy with one value changed). */
void write_woma_like(const std::string &path, size_t n, const std::string &alias) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t hd = H5Gcreate2(f, "/Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double box[3] = {0., 0., 0.}, time[1] = {0.}, mass_table[6] = {};
  const long long num[6] = {(long long)n, 0, 0, 0, 0, 0}, zeros[6] = {};
  const long long one[1] = {1}, flag[1] = {0}, dim[1] = {EOSKIT_HYDRO_DIMENSION};
  attr(hd, "BoxSize", H5T_NATIVE_DOUBLE, box, 3);
  attr(hd, "NumPart_Total", H5T_NATIVE_LLONG, num, 6);
  attr(hd, "NumPart_Total_HighWord", H5T_NATIVE_LLONG, zeros, 6);
  attr(hd, "NumPart_ThisFile", H5T_NATIVE_LLONG, num, 6);
  attr(hd, "Time", H5T_NATIVE_DOUBLE, time, 1);
  attr(hd, "NumFilesPerSnapshot", H5T_NATIVE_LLONG, one, 1);
  attr(hd, "MassTable", H5T_NATIVE_DOUBLE, mass_table, 6);
  attr(hd, "Flag_Entropy_ICs", H5T_NATIVE_LLONG, flag, 1);
  attr(hd, "Dimension", H5T_NATIVE_LLONG, dim, 1);
  H5Gclose(hd);
  const hid_t rp = H5Gcreate2(f, "/RuntimePars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attr(rp, "PeriodicBoundariesOn", H5T_NATIVE_LLONG, flag, 1);
  H5Gclose(rp);
  const hid_t un = H5Gcreate2(f, "/Units", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double cgs[5] = {1000., 100., 1., 1., 1.}; /* SI, as WoMa's default */
  const char *names[5] = {"Unit mass in cgs (U_M)", "Unit length in cgs (U_L)",
                          "Unit time in cgs (U_t)", "Unit current in cgs (U_I)",
                          "Unit temperature in cgs (U_T)"};
  for (int k = 0; k < 5; ++k) attr(un, names[k], H5T_NATIVE_DOUBLE, &cgs[k], 1);
  H5Gclose(un);

  std::vector<double> x(3 * n);
  std::vector<float> v(3 * n, 0.f), m(n), h(n), u(n), rho(n), P(n);
  std::vector<unsigned long long> id(n);
  std::vector<int> mat(n, 0);
  const int side = (int)std::ceil(std::pow((double)n, 1. / EOSKIT_HYDRO_DIMENSION));
  for (size_t i = 0; i < n; ++i) {
    const size_t c[3] = {i % side, (i / side) % side, i / ((size_t)side * side)};
    for (int d = 0; d < 3; ++d)
      x[3 * i + d] = d < EOSKIT_HYDRO_DIMENSION ? 0.1 * ((double)c[d] - 0.5 * side) : 0.;
    m[i] = (float)std::pow(0.1, EOSKIT_HYDRO_DIMENSION);
    h[i] = 0.1235f;
    u[i] = 1.5f;
    rho[i] = 1.f;
    P[i] = 1.f;
    id[i] = i;
  }
  const hid_t g = H5Gcreate2(f, "/PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  dataset(g, "Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, x.data(), n, 3);
  dataset(g, "Velocities", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, v.data(), n, 3);
  dataset(g, "Masses", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, m.data(), n, 1);
  dataset(g, "SmoothingLengths", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, h.data(), n, 1);
  dataset(g, "InternalEnergies", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, u.data(), n, 1);
  dataset(g, "Densities", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, rho.data(), n, 1);
  dataset(g, "Pressures", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, P.data(), n, 1);
  dataset(g, "ParticleIDs", H5T_STD_U64LE, H5T_NATIVE_ULLONG, id.data(), n, 1);
  dataset(g, "MaterialIDs", H5T_STD_I32LE, H5T_NATIVE_INT, mat.data(), n, 1);
  if (alias == "link") {
    H5Lcreate_hard(g, "SmoothingLengths", g, "SmoothingLength", H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_hard(g, "InternalEnergies", g, "InternalEnergy", H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_hard(g, "Densities", g, "Density", H5P_DEFAULT, H5P_DEFAULT);
  } else {
    if (alias == "differ") h[n - 2] *= 1.5f;
    dataset(g, "SmoothingLength", H5T_IEEE_F64LE, H5T_NATIVE_FLOAT, h.data(), n, 1);
    dataset(g, "InternalEnergy", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, u.data(), n, 1);
    dataset(g, "Density", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, rho.data(), n, 1);
  }
  H5Gclose(g);
  H5Fclose(f);
}

/* WoMa's planets used to be refused twice: "both SmoothingLengths and
 * SmoothingLength are present" and "BoxSize[0] = 0 (expected a positive
 * finite length)".  Now they load, and run with open boundaries. */
TEST(WomaIcs, HardLinkedSpellingsAndNoBoxLoadAndRun) {
  eoskit::test::ensure_eos();
  TempDir dir;
  const size_t n = EOSKIT_HYDRO_DIMENSION == 3 ? 512 : EOSKIT_HYDRO_DIMENSION == 2 ? 400 : 100;
  write_woma_like(dir.file("planet.hdf5"), n, "link");
  SimHeader h;
  ParticleSet p =
      eoskit::io::read_initial_conditions(dir.file("planet.hdf5"), UnitSystem(), h, false);
  ASSERT_EQ(p.size(), n);
  EXPECT_EQ(h.box[0], 0.);
  EXPECT_FALSE(h.periodic);
  EXPECT_EQ(p.id[n - 1], (long long)(n - 1));
  EXPECT_FLOAT_EQ((float)p.h[3], 0.1235f);
  EXPECT_FLOAT_EQ((float)p.u[3], 1.5f);
  eoskit::sph::RunConfig c = eoskit::test::quiet_config(1.);
  c.max_steps = 2;
  EXPECT_EQ(eoskit::sph::run(p, h, c, std::cerr, nullptr).steps, 2);
}

/* The reader opens /Header's and /Units' attributes by name (H5Aopen)
 * instead of probing each one with H5Aexists. */
TEST(IcAttributes, ReadWithoutH5Aexists) {
  TempDir dir;
  write_woma_like(dir.file("planet.hdf5"), 100, "link");
  SimHeader h;
  h5aexists_calls = 0;
  EXPECT_EQ(eoskit::io::read_initial_conditions(dir.file("planet.hdf5"), UnitSystem(), h, false)
                .size(),
            100u);
  EXPECT_EQ(h5aexists_calls, 0);
  /* The counter does see a call. */
  const hid_t f = H5Fopen(dir.file("planet.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "/Header", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(g, "BoxSize"), 0);
  H5Gclose(g);
  H5Fclose(f);
  EXPECT_EQ(h5aexists_calls, 1);
}

/* A damaged dataspace in one /Units attribute (the fuzzer's second HDF5
 * fault): after a failed H5Aiterate2 over such a group, HDF5 1.10 dereferences
 * NULL when the file is closed.  The reader opens attributes by name and
 * reports the damage. */
TEST(IcAttributes, DamagedAttributeIsAnErrorNotACrash) {
  TempDir dir;
  const std::string path = dir.file("damaged.hdf5");
  write_woma_like(path, 100, "link");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  /* A version-1 attribute message: version, reserved, name, datatype and
   * dataspace sizes (2 bytes each, little-endian), then the name, the
   * datatype and the dataspace, each padded to 8 bytes. */
  const std::string name("Unit current in cgs (U_I)\0", 26);
  const size_t at = bytes.find(name);
  ASSERT_NE(at, std::string::npos);
  ASSERT_GE(at, 8u);
  auto u16 = [&](size_t k) { return (size_t)(unsigned char)bytes[k] | (size_t)(unsigned char)bytes[k + 1] << 8; };
  ASSERT_EQ(bytes[at - 8], 1) << "not a version-1 attribute message";
  auto pad8 = [](size_t n) { return (n + 7) / 8 * 8; };
  const size_t dataspace = at + pad8(u16(at - 6)) + pad8(u16(at - 4));
  ASSERT_EQ(bytes[dataspace], 1) << "not a version-1 dataspace";
  bytes[dataspace] = 7;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  SimHeader h;
  try {
    eoskit::io::read_initial_conditions(path, UnitSystem(), h, false);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EPARSE);
    EXPECT_NE(std::string(e.what()).find("cannot look up attribute /Units/Unit current in cgs "
                                         "(U_I) (HDF5: wrong version number in dataspace message)"),
              std::string::npos)
        << e.what();
  }
}

TEST(WomaIcs, TwoSpellingsWithEqualDataAreAccepted) {
  TempDir dir;
  write_woma_like(dir.file("copy.hdf5"), 100, "copy");
  SimHeader h;
  const ParticleSet p =
      eoskit::io::read_initial_conditions(dir.file("copy.hdf5"), UnitSystem(), h, false);
  EXPECT_EQ(p.size(), 100u);
}

TEST(WomaIcs, TwoSpellingsWithDifferentDataAreRefused) {
  TempDir dir;
  write_woma_like(dir.file("differ.hdf5"), 100, "differ");
  SimHeader h;
  try {
    eoskit::io::read_initial_conditions(dir.file("differ.hdf5"), UnitSystem(), h, false);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("both /PartType0/SmoothingLengths and "
                                         "/PartType0/SmoothingLength are present and differ: "
                                         "particle index 98 has"),
              std::string::npos)
        << e.what();
  }
}

/* 20,000 parameters: every one is in the snapshot's /Parameters (dense
 * attribute storage; the 1.6 object header took minutes at 30,000). */
TEST(SnapshotParameters, ManyKeysAreAllWritten) {
  TempDir dir;
  std::string yaml = "MetaData:\n  run_name: many\nExtra:\n";
  for (int i = 0; i < 20000; ++i) yaml += "  key_" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const Parameters params = Parameters::from_string(yaml, "many.yml");
  SimHeader h;
  h.box = {1., 1., 1.};
  ParticleSet p = eoskit::test::random_box(h, 3);
  const std::string path = dir.file("s.hdf5");
  eoskit::io::write_snapshot(path, p, h, UnitSystem(), params);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "Parameters", H5P_DEFAULT);
  hsize_t idx = 0;
  long count = 0;
  ASSERT_GE(H5Aiterate2(
                g, H5_INDEX_NAME, H5_ITER_NATIVE, &idx,
                [](hid_t, const char *, const H5A_info_t *, void *c) -> herr_t {
                  ++*static_cast<long *>(c);
                  return 0;
                },
                &count),
            0);
  EXPECT_EQ(count, 20001);
  EXPECT_GT(H5Aexists(g, "Extra:key_19999"), 0);
  H5Gclose(g);
  H5Fclose(f);
}

/* SIGTERM while a file is unfinished: the handler removes it (and only it),
 * says so, and the process ends by the signal. */
TEST(SnapshotInterrupt, SigtermRemovesTheUnfinishedFileOnly) {
  TempDir dir;
  const std::string done = dir.file("snap_0000.hdf5"), tmp = dir.file("snap_0001.hdf5.tmp.1");
  const std::string log = dir.file("stderr.txt");
  std::ofstream(done) << "a finished snapshot";
  std::ofstream(tmp) << "half a snapshot";
  std::fflush(nullptr);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::FILE *e = std::freopen(log.c_str(), "w", stderr);
    (void)e;
    std::signal(SIGTERM, SIG_DFL);
    const eoskit::io::InterruptCleanup cleanup("eoskit sph");
    const eoskit::io::UnfinishedFile unfinished(tmp);
    std::raise(SIGTERM);
    _exit(0); /* not reached */
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_FALSE(std::filesystem::exists(tmp));
  EXPECT_TRUE(std::filesystem::exists(done));
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "eoskit sph: interrupted by SIGTERM; removed the unfinished snapshot " +
                            tmp + "\n");
  /* The guard restores the previous handler when it goes. */
  const pid_t second = fork();
  ASSERT_GE(second, 0);
  if (second == 0) {
    std::signal(SIGINT, [](int) { _exit(42); });
    { const eoskit::io::InterruptCleanup scoped("x"); }
    std::raise(SIGINT);
    _exit(0);
  }
  ASSERT_EQ(waitpid(second, &status, 0), second);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 42) << status;
  /* Without an unfinished file: the message alone. */
  const pid_t third = fork();
  ASSERT_GE(third, 0);
  if (third == 0) {
    std::FILE *e = std::freopen(log.c_str(), "w", stderr);
    (void)e;
    /* A test run in the background inherits SIGINT ignored, which the guard
     * rightly leaves alone (nohup); this case is about the default. */
    std::signal(SIGINT, SIG_DFL);
    const eoskit::io::InterruptCleanup cleanup("eoskit sph");
    std::raise(SIGINT);
    _exit(0);
  }
  ASSERT_EQ(waitpid(third, &status, 0), third);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  std::ifstream in2(log);
  std::stringstream text2;
  text2 << in2.rdbuf();
  EXPECT_EQ(text2.str(), "eoskit sph: interrupted by SIGINT\n");
}

}  // namespace
