/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: every error of the HDF5 initial-conditions reader on
 * purpose, and truncated or corrupted files, which must give an
 * eoskit::Error naming the file and never a crash.  The files are made with
 * the HDF5 C API (hdf5_test_util.hpp). */
#include "hdf5_test_util.hpp"

namespace sc = eoskit::io::schema;
using eoskit::Error;
using eoskit::Parameters;
using eoskit::UnitSystem;
using eoskit::io::ParticleSet;
using eoskit::io::SimHeader;
using eoskit::test::TempDir;
using namespace eoskit::test::hdf5;

namespace {

/* ---- Every reader error ---------------------------------------------- */

TEST(Hdf5IcErrors, FileProblems) {
  TempDir dir;
  Failure f = read_failure(dir.file("missing.hdf5"));
  EXPECT_EQ(f.status, EOS_EFILE);
  EXPECT_CONTAINS(f.message, "missing.hdf5");
  EXPECT_CONTAINS(f.message, "No such file");

  std::ofstream(dir.file("text.hdf5")) << "this is not HDF5\n";
  testing::internal::CaptureStderr();
  f = read_failure(dir.file("text.hdf5"));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  /* HDF5 stays quiet */
  EXPECT_EQ(f.status, EOS_EFILE);
  EXPECT_CONTAINS(f.message, "not an HDF5 file");
}

TEST(Hdf5IcErrors, MissingGroupsAndDatasets) {
  TempDir dir;
  const hid_t h = H5Fcreate(dir.file("empty.hdf5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(h);
  Failure f = read_failure(dir.file("empty.hdf5"));
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "missing group /Header");

  IcSpec s;
  s.box.clear();
  f = ic_failure(s);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "missing attribute /Header/BoxSize");

  for (const sc::Field *fld : {&sc::field::coordinates, &sc::field::velocities,
                               &sc::field::masses, &sc::field::particle_ids}) {
    IcSpec m;
    m.omit = {fld->name};
    f = ic_failure(m);
    EXPECT_EQ(f.status, EOS_EPARSE);
    EXPECT_CONTAINS(f.message, std::string("missing dataset /PartType0/") + fld->name);
  }
  IcSpec m;
  m.omit = {sc::field::smoothing_lengths.alt_name};
  f = ic_failure(m);
  EXPECT_CONTAINS(f.message, "missing dataset /PartType0/SmoothingLengths (or SmoothingLength)");

  IcSpec nomat;
  nomat.write_mat = false;
  f = ic_failure(nomat, true);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "missing dataset /PartType0/MaterialIDs");

  /* Both spellings with different values (equal ones are accepted:
   * test_hdf5_ic_compat). */
  IcSpec both;
  std::vector<double> other_u = both.u;
  other_u[4] += 1.;
  both.extra = [&](hid_t, hid_t g) {
    dataset(g, sc::field::internal_energies.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
            other_u.data(), {both.n});
  };
  f = ic_failure(both);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "both /PartType0/InternalEnergies and /PartType0/InternalEnergy "
                             "are present and differ: particle index 4 has 105 and 104");

  /* No /PartType0 at all. */
  IcSpec nogas;
  TempDir d2;
  write_ic(d2.file("ic.hdf5"), nogas);
  const hid_t fh = H5Fopen(d2.file("ic.hdf5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(fh, sc::group::gas, H5P_DEFAULT);
  H5Fclose(fh);
  f = read_failure(d2.file("ic.hdf5"));
  EXPECT_CONTAINS(f.message, "missing group /PartType0");
}

TEST(Hdf5IcErrors, ShapesAndTypes) {
  IcSpec s;
  s.omit = {sc::field::masses.name};
  s.extra = [&](hid_t, hid_t g) {
    dataset(g, sc::field::masses.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.m.data(), {s.n - 1});
  };
  Failure f = ic_failure(s);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "/PartType0/Masses has shape (9,), expected (10,) or (10, 1)");

  IcSpec c;
  c.omit = {sc::field::coordinates.name};
  c.extra = [&](hid_t, hid_t g) {
    dataset(g, sc::field::coordinates.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.x.data(),
            {c.n, 2});
  };
  f = ic_failure(c);
  EXPECT_CONTAINS(f.message, "/PartType0/Coordinates has shape (10, 2), expected (10, 3)");

  IcSpec str;
  str.omit = {sc::field::smoothing_lengths.alt_name};
  str.extra = [&](hid_t, hid_t g) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 4);
    std::vector<char> text(4 * str.n, 'a');
    dataset(g, sc::field::smoothing_lengths.alt_name, t, t, text.data(), {str.n});
    H5Tclose(t);
  };
  f = ic_failure(str);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "/PartType0/SmoothingLength holds string data");

  IcSpec ids;
  ids.omit = {sc::field::particle_ids.name};
  ids.extra = [&](hid_t, hid_t g) {
    std::vector<double> v(ids.n, 3.5);
    dataset(g, sc::field::particle_ids.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), {ids.n});
  };
  f = ic_failure(ids);
  EXPECT_CONTAINS(f.message, "/PartType0/ParticleIDs: 10 of 10 values are not integers");

  IcSpec np;
  np.num_part = {10, 0, 0};
  f = ic_failure(np);
  EXPECT_CONTAINS(f.message, "NumPart_Total has 3 entries (expected 6 or 7");

  IcSpec more;
  more.num_part = {12, 0, 0, 0, 0, 0, 0};
  f = ic_failure(more);
  EXPECT_CONTAINS(f.message, "has shape (10,), expected (12,) or (12, 1)");
}

TEST(Hdf5IcErrors, HeaderFlags) {
  IcSpec dm;
  dm.num_part = {10, 5, 0, 0, 0, 0};
  Failure f = ic_failure(dm);
  EXPECT_EQ(f.status, EOS_EINVAL);
  EXPECT_CONTAINS(f.message, "5 particles of type 1 (PartType1)");

  IcSpec ent;
  ent.entropy_flag = 1;
  f = ic_failure(ent);
  EXPECT_EQ(f.status, EOS_EINVAL);
  EXPECT_CONTAINS(f.message, "Flag_Entropy_ICs = 1");
  EXPECT_CONTAINS(f.message, "entropies");

  IcSpec dim;
  dim.dimension = EOSKIT_HYDRO_DIMENSION == 3 ? 2 : 3;
  f = ic_failure(dim);
  EXPECT_EQ(f.status, EOS_EINVAL);
  EXPECT_CONTAINS(f.message, "/Header/Dimension = " + std::to_string(int(dim.dimension)));
  EXPECT_CONTAINS(f.message, "configured for " + std::to_string(EOSKIT_HYDRO_DIMENSION));

  IcSpec box;
  box.box = {1., -1., 1.};
  f = ic_failure(box);
  EXPECT_CONTAINS(f.message, "BoxSize[1] = -1");

  IcSpec units;
  units.write_units = true;
  units.units = {1., 0., 1., 1., 1.};
  f = ic_failure(units);
  EXPECT_EQ(f.status, EOS_EINVAL);
  EXPECT_CONTAINS(f.message, "/Units/Unit length in cgs (U_L) = 0");

  IcSpec partial;
  partial.extra = [](hid_t file, hid_t) {
    const hid_t ug = H5Gcreate2(file, sc::group::units, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    attr_doubles(ug, sc::units::mass, {1.});
    H5Gclose(ug);
  };
  f = ic_failure(partial);
  EXPECT_EQ(f.status, EOS_EPARSE);
  EXPECT_CONTAINS(f.message, "missing attribute /Units/Unit length in cgs (U_L)");
}

TEST(Hdf5IcErrors, BadValuesNameTheParticle) {
  struct Case {
    std::function<void(IcSpec &)> spoil;
    std::string dataset, what, value;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {[&](IcSpec &s) { s.x[3 * 4 + 1] = nan; }, "Coordinates", "non-finite coordinate", "nan"},
      {[&](IcSpec &s) { s.v[3 * 4] = inf; }, "Velocities", "non-finite velocity", "inf"},
      {[&](IcSpec &s) { s.m[4] = 0.; s.m[7] = -1.; }, "Masses", "non-positive", "0"},
      {[&](IcSpec &s) { s.m[4] = nan; }, "Masses", "non-finite mass", "nan"},
      {[&](IcSpec &s) { s.h[4] = -0.5; }, "SmoothingLength", "smoothing length", "-0.5"},
      {[&](IcSpec &s) { s.u[4] = -2.; }, "InternalEnergy", "negative", "-2"},
      {[&](IcSpec &s) { s.u[4] = inf; }, "InternalEnergy", "non-finite", "inf"},
      {[&](IcSpec &s) { s.rho[4] = 0.; }, "Density", "non-positive or non-finite density", "0"},
  };
  for (const auto &c : cases) {
    IcSpec s;
    c.spoil(s);
    const Failure f = ic_failure(s);
    EXPECT_EQ(f.status, EOS_EINVAL);
    EXPECT_CONTAINS(f.message, "/PartType0/" + c.dataset + ": ");
    EXPECT_CONTAINS(f.message, c.what);
    EXPECT_CONTAINS(f.message, "particle index 4 (ParticleID 1012)");
    EXPECT_CONTAINS(f.message, c.value);
  }
  IcSpec two;
  two.m[4] = 0.;
  two.m[7] = -1.;
  EXPECT_CONTAINS(ic_failure(two).message, "2 of 10 particles");
}

TEST(Hdf5IcErrors, DuplicateIds) {
  IcSpec s;
  s.id[7] = s.id[2];
  s.id[9] = s.id[2];
  const Failure f = ic_failure(s);
  EXPECT_EQ(f.status, EOS_EINVAL);
  EXPECT_CONTAINS(f.message, "ParticleID 1006 is carried by particle indices 2 and 7");
  EXPECT_CONTAINS(f.message, "2 particles repeat");
}

TEST(Hdf5IcErrors, UnknownMaterials) {
  const int bad = unknown_material();
  IcSpec s;
  s.mat[3] = bad;
  s.mat[5] = bad;
  s.mat[8] = -7;
  const Failure f = ic_failure(s, true);
  EXPECT_EQ(f.status, EOS_EMATERIAL);
  EXPECT_CONTAINS(f.message, "/PartType0/MaterialIDs: unknown MaterialIDs");
  EXPECT_CONTAINS(f.message, std::to_string(bad) +
                                 " (2 particles, the first is particle index 3, ParticleID 1009)");
  EXPECT_CONTAINS(f.message, "-7 (1 particles, the first is particle index 8, ParticleID 1024)");
}

/* ---- Truncated and corrupted files never crash ---------------------- */

std::vector<char> slurp(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void spit(const std::string &path, const std::vector<char> &bytes, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(n));
}

/* Reads a damaged file: success or eoskit::Error are both fine; anything
 * else (another exception, a crash) fails the test. */
void read_damaged(const std::string &path, size_t &errors, size_t &successes) {
  SimHeader h;
  try {
    const ParticleSet p = eoskit::io::read_initial_conditions(path, UnitSystem(), h, false);
    ++successes;
    (void)p;
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    ++errors;
  } catch (const std::exception &e) {
    ADD_FAILURE() << path << ": unexpected exception " << e.what();
  }
  /* Nothing is left open inside the HDF5 library. */
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "after reading " << path;
}

TEST(Hdf5IcCorrupt, TruncatedFiles) {
  TempDir dir;
  const std::string good = dir.file("good.hdf5");
  eoskit::io::write_snapshot(good, sample_particles(40), SimHeader{{1., 1., 1.}}, UnitSystem(),
                             Parameters::from_string(sample_yaml, "s.yml"));
  const auto bytes = slurp(good);
  ASSERT_GT(bytes.size(), 1000u);
  const std::string bad = dir.file("truncated.hdf5");
  size_t errors = 0, successes = 0;
  testing::internal::CaptureStderr();
  for (size_t n = 0; n < bytes.size(); n += (n < 4096 ? 61 : 509)) {
    spit(bad, bytes, n);
    read_damaged(bad, errors, successes);
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(errors, 0u);
  EXPECT_EQ(successes, 0u);  /* a truncated file is always noticed */
}

TEST(Hdf5IcCorrupt, CorruptedBytes) {
  TempDir dir;
  const std::string good = dir.file("good.hdf5");
  eoskit::io::write_snapshot(good, sample_particles(40), SimHeader{{1., 1., 1.}}, UnitSystem(),
                             Parameters::from_string(sample_yaml, "s.yml"));
  const auto bytes = slurp(good);
  const std::string bad = dir.file("corrupt.hdf5");
  size_t errors = 0, successes = 0;
  unsigned seed = 12345;
  auto next = [&seed]() { return seed = seed * 1103515245u + 12345u; };
  testing::internal::CaptureStderr();
  /* Every byte of the metadata region overwritten in turn, then random
   * positions, values and bursts. */
  for (size_t at = 0; at < std::min<size_t>(bytes.size(), 2048); at += 3) {
    auto copy = bytes;
    copy[at] = char(copy[at] ^ 0xff);
    spit(bad, copy, copy.size());
    read_damaged(bad, errors, successes);
  }
  for (int trial = 0; trial < 400; ++trial) {
    auto copy = bytes;
    const int burst = 1 + int(next() % 16);
    const size_t at = next() % copy.size();
    for (int k = 0; k < burst && at + k < copy.size(); ++k) copy[at + k] = char(next() >> 13);
    spit(bad, copy, copy.size());
    read_damaged(bad, errors, successes);
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(errors, 0u);
  std::printf("corrupted files: %zu errors, %zu read (damage in unused bytes)\n", errors,
              successes);
}

}  // namespace
