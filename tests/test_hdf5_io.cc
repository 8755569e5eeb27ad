/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: SWIFT-format HDF5 snapshots and initial conditions: round
 * trips, the layout, unit conversion, both SWIFT naming conventions and
 * shapes.  Every file is made here with the HDF5 C API (hdf5_test_util.hpp);
 * every reader error and truncated or corrupted files are in
 * test_hdf5_ic_errors.cc. */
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

/* ---- Round trip ------------------------------------------------------- */

TEST(Hdf5Snapshot, RoundTripIsExact) {
  TempDir dir;
  const Parameters params = Parameters::from_string(sample_yaml, "sample.yml");
  const UnitSystem units = UnitSystem::from_parameters(params);
  const ParticleSet p = sample_particles(257);
  SimHeader h;
  h.box = {12.5, 13.5, 14.5};
  h.time = 3.75;
  h.periodic = true;
  h.dimension = EOSKIT_HYDRO_DIMENSION;
  const std::string path = dir.file("snap_0000.hdf5");
  eoskit::io::write_snapshot(path, p, h, units, params);

  SimHeader back_h;
  const ParticleSet q = eoskit::io::read_initial_conditions(path, units, back_h, true);
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.x, p.x);
  EXPECT_EQ(q.v, p.v);
  EXPECT_EQ(q.m, p.m);
  EXPECT_EQ(q.h, p.h);
  EXPECT_EQ(q.u, p.u);
  EXPECT_EQ(q.rho, p.rho);
  EXPECT_EQ(q.id, p.id);
  EXPECT_EQ(q.mat_id, p.mat_id);
  EXPECT_EQ(back_h.box, h.box);
  EXPECT_EQ(back_h.time, h.time);
  EXPECT_EQ(back_h.periodic, true);
  EXPECT_EQ(back_h.dimension, EOSKIT_HYDRO_DIMENSION);
  EXPECT_FALSE(back_h.entropy_ics);

  /* The temporary file was renamed away. */
  const std::string ls = "ls '" + dir.path() + "' | grep -q tmp";
  EXPECT_NE(std::system(ls.c_str()), 0);

  /* Read in other internal units: scaled, not identical. */
  const ParticleSet si = eoskit::io::read_initial_conditions(path, UnitSystem(), back_h, true);
  EXPECT_NEAR(si.x[3][0], p.x[3][0] * 6.371e6, 1e-9 * p.x[3][0] * 6.371e6);
  EXPECT_NEAR(si.m[3], p.m[3] * 5.9724e24, 1e-12 * p.m[3] * 5.9724e24);
  EXPECT_NEAR(back_h.time, 3.75, 1e-12);  /* both units have U_t = 1 s */
}

TEST(Hdf5Snapshot, InitialConditionsUseSwiftsIcNames) {
  /* SWIFT's IC reader asks for SmoothingLength, InternalEnergy, Density. */
  TempDir dir;
  const ParticleSet p = sample_particles(33);
  const std::string path = dir.file("ics.hdf5");
  eoskit::io::write_initial_conditions(path, p, SimHeader{{2., 2., 2.}}, UnitSystem(),
                                       Parameters());
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, sc::group::gas, H5P_DEFAULT);
  for (const sc::Field *fl : {&sc::field::smoothing_lengths, &sc::field::internal_energies,
                              &sc::field::densities}) {
    EXPECT_GT(H5Lexists(g, fl->alt_name, H5P_DEFAULT), 0) << fl->alt_name;
    EXPECT_EQ(H5Lexists(g, fl->name, H5P_DEFAULT), 0) << fl->name;
  }
  for (const sc::Field *fl : {&sc::field::coordinates, &sc::field::masses,
                              &sc::field::particle_ids, &sc::field::material_ids})
    EXPECT_GT(H5Lexists(g, fl->name, H5P_DEFAULT), 0) << fl->name;
  H5Gclose(g);
  H5Fclose(f);
  SimHeader h;
  const ParticleSet q = eoskit::io::read_initial_conditions(path, UnitSystem(), h, true);
  EXPECT_EQ(q.h, p.h);
  EXPECT_EQ(q.u, p.u);
  EXPECT_EQ(q.rho, p.rho);
  EXPECT_EQ(q.id, p.id);
}

TEST(Hdf5Snapshot, EmptyOptionalFieldsAreNotWritten) {
  TempDir dir;
  ParticleSet p = sample_particles(5);
  p.rho.clear();
  p.P.clear();
  p.s.clear();
  p.T.clear();
  const std::string path = dir.file("snap.hdf5");
  eoskit::io::write_snapshot(path, p, SimHeader{{1., 1., 1.}}, UnitSystem(), Parameters());
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, sc::group::gas, H5P_DEFAULT);
  EXPECT_GT(H5Lexists(g, sc::field::masses.name, H5P_DEFAULT), 0);
  for (const auto *name : {sc::field::densities.name, sc::field::pressures.name,
                           sc::field::entropies.name, sc::field::temperatures.name})
    EXPECT_EQ(H5Lexists(g, name, H5P_DEFAULT), 0) << name;
  H5Gclose(g);
  H5Fclose(f);
  SimHeader h;
  EXPECT_TRUE(eoskit::io::read_initial_conditions(path, UnitSystem(), h, false).rho.empty());
}

std::string read_string_attr(hid_t loc, const char *name) {
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  if (a < 0) return "<missing>";
  const hid_t t = H5Aget_type(a);
  std::string out;
  if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    out = buf.data();
  }
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

/* Number of elements and HDF5 class of an attribute (-1 if absent). */
std::pair<long long, H5T_class_t> attr_shape(hid_t loc, const char *name) {
  if (H5Aexists(loc, name) <= 0) return {-1, H5T_NO_CLASS};
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t s = H5Aget_space(a), t = H5Aget_type(a);
  const std::pair<long long, H5T_class_t> r{H5Sget_simple_extent_npoints(s), H5Tget_class(t)};
  H5Tclose(t);
  H5Sclose(s);
  H5Aclose(a);
  return r;
}

/* The first value of a numeric attribute. */
double read_double_attr(hid_t loc, const char *name) {
  const long long n = attr_shape(loc, name).first;
  if (n < 1) return std::nan("");
  std::vector<double> v(static_cast<size_t>(n));
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  return v[0];
}

TEST(Hdf5Snapshot, LayoutIsSwiftStyle) {
  TempDir dir;
  const Parameters params = Parameters::from_string(sample_yaml, "sample.yml");
  const UnitSystem units = UnitSystem::from_parameters(params);
  const std::string path = dir.file("snap.hdf5");
  eoskit::io::write_snapshot(path, sample_particles(8), SimHeader{{1., 2., 3.}, 3, 0.5},
                             units, params);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);

  const hid_t hg = H5Gopen2(f, sc::group::header, H5P_DEFAULT);
  EXPECT_EQ(attr_shape(hg, sc::header::time), std::make_pair(1LL, H5T_FLOAT));
  EXPECT_EQ(attr_shape(hg, sc::header::box_size), std::make_pair(3LL, H5T_FLOAT));
  for (const auto *name : {sc::header::num_part_this_file, sc::header::num_part_total,
                           sc::header::num_part_high_word, sc::header::flag_entropy_ics})
    EXPECT_EQ(attr_shape(hg, name), std::make_pair(7LL, H5T_INTEGER)) << name;
  EXPECT_EQ(attr_shape(hg, sc::header::num_files_per_snapshot), std::make_pair(1LL, H5T_INTEGER));
  EXPECT_EQ(attr_shape(hg, sc::header::dimension), std::make_pair(1LL, H5T_INTEGER));
  EXPECT_EQ(read_double_attr(hg, sc::header::num_part_total), 8.);
  EXPECT_EQ(read_string_attr(hg, sc::header::code), "eoskit");
  EXPECT_EQ(read_string_attr(hg, sc::header::code_version), EOSKIT_VERSION);
  EXPECT_EQ(read_string_attr(hg, sc::header::run_name), "round_trip_run");
  EXPECT_EQ(read_string_attr(hg, sc::header::equation_of_state), EOSKIT_EOS_NAME);
  EXPECT_EQ(read_string_attr(hg, sc::header::adiabatic_index), EOSKIT_GAMMA_NAME);
  H5Gclose(hg);

  /* /Units: exactly the five base units, the internal ones in cgs. */
  const hid_t ug = H5Gopen2(f, sc::group::units, H5P_DEFAULT);
  H5O_info_t info;
  H5Oget_info2(ug, &info, H5O_INFO_NUM_ATTRS);
  EXPECT_EQ(info.num_attrs, 5u);
  EXPECT_EQ(read_double_attr(ug, sc::units::mass), 5.9724e27);
  EXPECT_EQ(read_double_attr(ug, sc::units::length), 6.371e8);
  EXPECT_EQ(read_double_attr(ug, sc::units::time), 1.);
  for (const auto *name : sc::units::all)
    EXPECT_EQ(attr_shape(ug, name), std::make_pair(1LL, H5T_FLOAT)) << name;
  H5Gclose(ug);

  /* Every particle dataset with SWIFT's unit attributes. */
  const hid_t g = H5Gopen2(f, sc::group::gas, H5P_DEFAULT);
  for (const sc::Field *fld :
       {&sc::field::coordinates, &sc::field::velocities, &sc::field::masses,
        &sc::field::smoothing_lengths, &sc::field::internal_energies, &sc::field::particle_ids,
        &sc::field::densities, &sc::field::pressures, &sc::field::entropies,
        &sc::field::temperatures, &sc::field::material_ids}) {
    const hid_t d = H5Dopen2(g, fld->name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << fld->name;
    for (const auto *name : sc::dataset_attr::unit_exponents)
      EXPECT_EQ(attr_shape(d, name), std::make_pair(1LL, H5T_FLOAT)) << fld->name << name;
    EXPECT_EQ(attr_shape(d, sc::dataset_attr::h_scale_exponent).first, 1) << fld->name;
    EXPECT_EQ(attr_shape(d, sc::dataset_attr::a_scale_exponent).first, 1) << fld->name;
    EXPECT_EQ(attr_shape(d, sc::dataset_attr::conversion_factor).first, 1) << fld->name;
    EXPECT_EQ(read_string_attr(d, sc::dataset_attr::description), fld->description);
    H5Dclose(d);
  }
  /* Velocities: U_L / U_t, converted to cm/s by U_V. */
  const hid_t d = H5Dopen2(g, sc::field::velocities.name, H5P_DEFAULT);
  EXPECT_EQ(read_double_attr(d, sc::dataset_attr::unit_exponents[1]), 1.);
  EXPECT_EQ(read_double_attr(d, sc::dataset_attr::unit_exponents[2]), -1.);
  EXPECT_NEAR(read_double_attr(d, sc::dataset_attr::conversion_factor), 6.371e8, 1e-3);
  H5Dclose(d);
  H5Gclose(g);

  /* /Parameters: "Section:key" strings. */
  const hid_t pg = H5Gopen2(f, sc::group::parameters, H5P_DEFAULT);
  EXPECT_EQ(read_string_attr(pg, "MetaData:run_name"), "round_trip_run");
  EXPECT_EQ(read_string_attr(pg, "InternalUnitSystem:UnitMass_in_cgs"), "5.9724e27");
  EXPECT_EQ(read_string_attr(pg, "Snapshots:basename"), "snap");
  EXPECT_EQ(read_string_attr(pg, "EoS:list"), "[1, 2, 3]");
  H5Gclose(pg);
  H5Fclose(f);
}

TEST(Hdf5Snapshot, WriterErrors) {
  TempDir dir;
  ParticleSet p = sample_particles(4);
  p.m.pop_back();
  try {
    eoskit::io::write_snapshot(dir.file("a.hdf5"), p, SimHeader{}, UnitSystem(), Parameters());
    ADD_FAILURE() << "expected an error";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EINVAL);
    EXPECT_CONTAINS(e.what(), "Masses has 3 entries, expected 4");
  }
  p = sample_particles(4);
  p.T.resize(2);
  EXPECT_THROW(eoskit::io::write_snapshot(dir.file("a.hdf5"), p, SimHeader{}, UnitSystem(),
                                          Parameters()),
               Error);
  p = sample_particles(4);
  try {
    eoskit::io::write_snapshot(dir.file("no/such/dir/a.hdf5"), p, SimHeader{}, UnitSystem(),
                               Parameters());
    ADD_FAILURE() << "expected an error";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EFILE);
    EXPECT_CONTAINS(e.what(), "no/such/dir/a.hdf5");
  }
  /* Nothing is left behind. */
  const std::string ls = "test -z \"$(ls -A '" + dir.path() + "')\"";
  EXPECT_EQ(std::system(ls.c_str()), 0);
}

TEST(Hdf5Snapshot, MaterialIdsPresent) {
  ParticleSet p;
  p.mat_id = {0, 0, 3, 3, 1};
  EXPECT_EQ(eoskit::io::material_ids_present(p), (std::set<int>{0, 1, 3}));
}

/* ---- Reading initial conditions ------------------------------------- */

TEST(Hdf5Ic, SwiftIcNamesAndShapes) {
  for (const bool plural : {false, true})
    for (const bool nx1 : {false, true}) {
      TempDir dir;
      IcSpec s;
      if (plural) {
        s.h_name = sc::field::smoothing_lengths.name;
        s.u_name = sc::field::internal_energies.name;
        s.rho_name = sc::field::densities.name;
      }
      s.nx1 = nx1;
      write_ic(dir.file("ic.hdf5"), s);
      SimHeader h;
      const ParticleSet p = eoskit::io::read_initial_conditions(dir.file("ic.hdf5"),
                                                                 UnitSystem(), h, true);
      ASSERT_EQ(p.size(), s.n);
      for (size_t i = 0; i < s.n; ++i) {
        EXPECT_EQ(p.x[i][1], s.x[3 * i + 1]);
        EXPECT_EQ(p.v[i][2], s.v[3 * i + 2]);
        EXPECT_EQ(p.m[i], s.m[i]);
        EXPECT_EQ(p.h[i], s.h[i]);
        EXPECT_EQ(p.u[i], s.u[i]);
        EXPECT_EQ(p.rho[i], s.rho[i]);
        EXPECT_EQ(p.id[i], s.id[i]);
        EXPECT_EQ(p.mat_id[i], s.mat[i]);
      }
      EXPECT_EQ(h.box, (std::array<double, 3>{10., 10., 10.}));
    }
}

TEST(Hdf5Ic, OptionalFieldsAndScalarBox) {
  TempDir dir;
  IcSpec s;
  s.write_rho = false;
  s.write_mat = false;
  s.write_dimension = false;
  s.box = {4.};
  write_ic(dir.file("ic.hdf5"), s);
  SimHeader h;
  const ParticleSet p =
      eoskit::io::read_initial_conditions(dir.file("ic.hdf5"), UnitSystem(), h, false);
  EXPECT_TRUE(p.rho.empty());
  EXPECT_EQ(p.mat_id, std::vector<int>(s.n, 0));
  EXPECT_EQ(h.box, (std::array<double, 3>{4., 4., 4.}));
  EXPECT_EQ(h.dimension, EOSKIT_HYDRO_DIMENSION);
}

TEST(Hdf5Ic, AnyNumericStorageType) {
  TempDir dir;
  IcSpec s(6);
  s.omit = {sc::field::masses.name, sc::field::coordinates.name, sc::field::particle_ids.name};
  s.extra = [&](hid_t, hid_t g) {
    const std::vector<int> m = {1, 2, 3, 4, 5, 6};  /* integers where floats are expected */
    dataset(g, sc::field::masses.name, H5T_STD_I16BE, H5T_NATIVE_INT, m.data(), {6});
    std::vector<float> x(s.x.begin(), s.x.end());  /* float32 */
    dataset(g, sc::field::coordinates.name, H5T_IEEE_F32BE, H5T_NATIVE_FLOAT, x.data(), {6, 3});
    const std::vector<double> ids = {7, 8, 9, 10, 11, 12};  /* IDs stored as floats */
    dataset(g, sc::field::particle_ids.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ids.data(), {6});
  };
  write_ic(dir.file("ic.hdf5"), s);
  SimHeader h;
  const ParticleSet p =
      eoskit::io::read_initial_conditions(dir.file("ic.hdf5"), UnitSystem(), h, false);
  EXPECT_EQ(p.m[5], 6.);
  EXPECT_EQ(p.x[2][1], double(float(s.x[7])));
  EXPECT_EQ(p.id[0], 7);
}

TEST(Hdf5Ic, ConvertsFromTheFileUnits) {
  /* The IC in cgs; internal units: U_M = 1e24 g, U_L = 1e8 cm, U_V = 1e5 cm/s,
   * so U_t = 1e3 s. */
  TempDir dir;
  IcSpec s;
  s.write_units = true;
  s.units = {1., 1., 1., 1., 1.};
  s.time = 5000.;
  s.box = {1e8, 2e8, 3e8};
  write_ic(dir.file("ic.hdf5"), s);
  const UnitSystem internal(eos_unit_system{1e24, 1e8, 1e5, 1., 1.});
  SimHeader h;
  const ParticleSet p =
      eoskit::io::read_initial_conditions(dir.file("ic.hdf5"), internal, h, false);
  auto near = [](double got, double want) { EXPECT_NEAR(got, want, 1e-13 * std::fabs(want)); };
  near(h.time, 5.);
  near(h.box[1], 2.);
  for (size_t i = 0; i < s.n; ++i) {
    near(p.x[i][0], s.x[3 * i] * 1e-8);
    near(p.v[i][1], s.v[3 * i + 1] * 1e-5);
    near(p.m[i], s.m[i] * 1e-24);
    near(p.h[i], s.h[i] * 1e-8);
    near(p.u[i], s.u[i] * 1e-10);
    near(p.rho[i], s.rho[i] * 1e24 / 1e24);
  }

  /* The same file into SI internal units (eoskit's default). */
  const ParticleSet q = eoskit::io::read_initial_conditions(dir.file("ic.hdf5"), UnitSystem(),
                                                            h, false);
  near(q.x[1][0], s.x[3] * 1e-2);
  near(q.m[1], s.m[1] * 1e-3);
  near(q.u[1], s.u[1] * 1e-4);
  near(q.rho[1], s.rho[1] * 1e3);
  near(h.time, 5000.);

  /* A file in km, hours and tonnes. */
  IcSpec k;
  k.write_units = true;
  k.units = {1e6, 1e5, 3600., 1., 1.};
  write_ic(dir.file("ic2.hdf5"), k);
  const ParticleSet r = eoskit::io::read_initial_conditions(dir.file("ic2.hdf5"), UnitSystem(),
                                                            h, false);
  near(r.v[2][0], k.v[6] * 1e3 / 3600.);
  near(r.u[2], k.u[2] * 1e6 / (3600. * 3600.));
}

/* For tests/test_hdf5_snapshot_h5py.sh, which runs it by name
 * (--gtest_also_run_disabled_tests): writes a snapshot where
 * $EOSKIT_H5PY_SNAPSHOT says. */
TEST(Hdf5Snapshot, DISABLED_WriteForH5py) {
  const char *out = std::getenv("EOSKIT_H5PY_SNAPSHOT");
  ASSERT_TRUE(out) << "EOSKIT_H5PY_SNAPSHOT not set";
  const Parameters params = Parameters::from_string(sample_yaml, "sample.yml");
  eoskit::io::write_snapshot(out, sample_particles(16), SimHeader{{1., 2., 3.}, 3, 0.25, true},
                             UnitSystem::from_parameters(params), params);
}

}  // namespace
