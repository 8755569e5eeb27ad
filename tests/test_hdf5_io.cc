/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: SWIFT-format HDF5 initial conditions and snapshots.  Every
 * file is made here with the HDF5 C API (no external test data): round trips,
 * unit conversion, both SWIFT naming conventions and shapes, every reader
 * error on purpose, and truncated or corrupted files, which must give an
 * eoskit::Error and never a crash. */
#include <gtest/gtest.h>

#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "eoskit_config.h"
#include "io/hdf5_schema.hpp"
#include "io/ic_reader.hpp"
#include "io/particles.hpp"
#include "io/snapshot_writer.hpp"
#include "test_util.hpp"
#if defined(EOS_PLANETARY)
#include "equation_of_state/planetary/registry.hpp"
#endif

namespace sc = eoskit::io::schema;
using eoskit::Error;
using eoskit::Parameters;
using eoskit::UnitSystem;
using eoskit::io::ParticleSet;
using eoskit::io::SimHeader;
using eoskit::test::TempDir;

namespace {

/* The MaterialIDs this build knows (the planetary registry, else 0). */
std::vector<int> known_materials() {
#if defined(EOS_PLANETARY)
  std::vector<int> ids;
  for (const auto &e : eoskit::planetary::registry) ids.push_back(e.id);
  return ids;
#else
  return {0};
#endif
}

int unknown_material() {
  const auto known = known_materials();
  int id = 9999;
  while (std::find(known.begin(), known.end(), id) != known.end()) ++id;
  return id;
}

/* An initial-conditions file, described field by field and written with the
 * HDF5 C API. */
struct IcSpec {
  size_t n = 10;
  std::vector<double> x, v, m, h, u, rho;
  std::vector<long long> id;
  std::vector<int> mat;
  const char *h_name = sc::field::smoothing_lengths.alt_name;
  const char *u_name = sc::field::internal_energies.alt_name;
  const char *rho_name = sc::field::densities.alt_name;
  bool nx1 = false;           /* scalars stored N x 1 */
  bool write_rho = true, write_mat = true;
  std::vector<double> num_part;  /* default: {n, 0, 0, 0, 0, 0} */
  std::vector<double> box = {10., 10., 10.};
  double dimension = EOSKIT_HYDRO_DIMENSION;
  bool write_dimension = true;
  int entropy_flag = 0;
  bool write_units = false;
  std::vector<double> units = {1., 1., 1., 1., 1.};
  double time = 0.;
  std::set<std::string> omit;  /* datasets not written */
  /* Called with the file and the /PartType0 group before closing. */
  std::function<void(hid_t, hid_t)> extra;

  explicit IcSpec(size_t count = 10) : n(count) {
    const auto mats = known_materials();
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        x.push_back(0.5 + i + 0.1 * k);
        v.push_back(-1. + 0.25 * i - k);
      }
      m.push_back(1. + 0.01 * i);
      h.push_back(0.3 + 0.001 * i);
      u.push_back(100. + i);
      rho.push_back(2. + 0.1 * i);
      id.push_back(1000 + 3 * (long long)i);
      mat.push_back(mats[i % mats.size()]);
    }
  }
};

void attr_doubles(hid_t loc, const char *name, const std::vector<double> &v, bool scalar = false) {
  const hsize_t dims[1] = {v.size()};
  const hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr);
  const hid_t a = H5Acreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  H5Sclose(space);
}

void attr_uints(hid_t loc, const char *name, const std::vector<double> &v) {
  std::vector<unsigned> u(v.begin(), v.end());
  const hsize_t dims[1] = {u.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t a = H5Acreate2(loc, name, H5T_STD_U32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_UINT, u.data());
  H5Aclose(a);
  H5Sclose(space);
}

void dataset(hid_t loc, const char *name, hid_t file_type, hid_t mem_type, const void *data,
             std::vector<hsize_t> dims) {
  const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d);
  H5Sclose(space);
}

void write_ic(const std::string &path, const IcSpec &s) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t hg = H5Gcreate2(f, sc::group::header, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<double> np = s.num_part;
  if (np.empty()) np = {double(s.n), 0, 0, 0, 0, 0};
  attr_uints(hg, sc::header::num_part_total, np);
  attr_uints(hg, sc::header::num_part_high_word, std::vector<double>(np.size(), 0.));
  attr_uints(hg, sc::header::num_part_this_file, np);
  if (!s.box.empty()) attr_doubles(hg, sc::header::box_size, s.box, s.box.size() == 1);
  if (s.write_dimension) attr_doubles(hg, sc::header::dimension, {s.dimension});
  attr_doubles(hg, sc::header::flag_entropy_ics, {double(s.entropy_flag)});
  attr_doubles(hg, sc::header::time, {s.time}, true);
  attr_doubles(hg, sc::header::num_files_per_snapshot, {1.});
  H5Gclose(hg);
  if (s.write_units) {
    const hid_t ug = H5Gcreate2(f, sc::group::units, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (size_t k = 0; k < 5; ++k) attr_doubles(ug, sc::units::all[k], {s.units[k]});
    H5Gclose(ug);
  }
  const hid_t g = H5Gcreate2(f, sc::group::gas, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<hsize_t> d1 = s.nx1 ? std::vector<hsize_t>{s.n, 1} : std::vector<hsize_t>{s.n};
  const std::vector<hsize_t> d3 = {s.n, 3};
  auto real = [&](const char *name, const std::vector<double> &v, const std::vector<hsize_t> &d) {
    if (!s.omit.count(name)) dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), d);
  };
  real(sc::field::coordinates.name, s.x, d3);
  real(sc::field::velocities.name, s.v, d3);
  real(sc::field::masses.name, s.m, d1);
  real(s.h_name, s.h, d1);
  real(s.u_name, s.u, d1);
  if (s.write_rho) real(s.rho_name, s.rho, d1);
  if (!s.omit.count(sc::field::particle_ids.name))
    dataset(g, sc::field::particle_ids.name, H5T_STD_U64LE, H5T_NATIVE_LLONG, s.id.data(), d1);
  if (s.write_mat && !s.omit.count(sc::field::material_ids.name))
    dataset(g, sc::field::material_ids.name, H5T_STD_I32LE, H5T_NATIVE_INT, s.mat.data(), d1);
  if (s.extra) s.extra(f, g);
  H5Gclose(g);
  ASSERT_GE(H5Fclose(f), 0);
}

/* Reads `path` expecting an eoskit::Error; returns it (status, message). */
struct Failure {
  int status = -1;
  std::string message;
};

Failure read_failure(const std::string &path, bool require_mat = false,
                     const UnitSystem &units = UnitSystem()) {
  SimHeader h;
  try {
    eoskit::io::read_initial_conditions(path, units, h, require_mat);
  } catch (const Error &e) {
    return {e.status(), e.what()};
  }
  ADD_FAILURE() << path << ": expected an eoskit::Error";
  return {};
}

Failure ic_failure(const IcSpec &s, bool require_mat = false) {
  TempDir dir;
  const std::string path = dir.file("ic.hdf5");
  write_ic(path, s);
  return read_failure(path, require_mat);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

ParticleSet sample_particles(size_t n) {
  ParticleSet p;
  const auto mats = known_materials();
  for (size_t i = 0; i < n; ++i) {
    const double t = double(i);
    p.x.push_back({0.1 + 0.37 * t, 1. / (1. + t), std::sqrt(2. + t)});
    p.v.push_back({-t / 7., 3.25, 1e-3 * t});
    p.m.push_back(1e-3 * (1. + t / 3.));
    p.h.push_back(0.05 + 1e-4 * t);
    p.u.push_back(1e5 / (1. + t));
    p.rho.push_back(7.5 + t / 11.);
    p.id.push_back(1LL << 40 | (long long)i);
    p.mat_id.push_back(mats[i % mats.size()]);
    p.P.push_back(1e9 + t);
    p.s.push_back(1e3 + t);
    p.T.push_back(300. + t);
    p.table_flags.push_back(int(i % 32));
  }
  return p;
}

const char *sample_yaml =
    "MetaData:\n  run_name: round_trip_run\n"
    "InternalUnitSystem:\n  UnitMass_in_cgs: 5.9724e27\n  UnitLength_in_cgs: 6.371e8\n"
    "  UnitVelocity_in_cgs: 6.371e8\n  UnitCurrent_in_cgs: 1.\n  UnitTemp_in_cgs: 1.\n"
    "EoS:\n  planetary_use_idg_def: 1\n  list: [1, 2, 3]\n"
    "Snapshots:\n  basename: snap\n  time_first: 0.\n";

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
