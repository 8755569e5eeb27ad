/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the HDF5 files of test_hdf5_io.cc and test_hdf5_ic_errors.cc,
 * made field by field with the HDF5 C API (no external test data). */
#ifndef EOSKIT_TESTS_HDF5_TEST_UTIL_HPP
#define EOSKIT_TESTS_HDF5_TEST_UTIL_HPP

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

namespace eoskit::test::hdf5 {

using eoskit::Error;
using eoskit::Parameters;
using eoskit::UnitSystem;
using eoskit::io::ParticleSet;
using eoskit::io::SimHeader;


/* The MaterialIDs this build knows (the planetary registry, else 0). */
inline std::vector<int> known_materials() {
#if defined(EOS_PLANETARY)
  std::vector<int> ids;
  for (const auto &e : eoskit::planetary::registry) ids.push_back(e.id);
  return ids;
#else
  return {0};
#endif
}

inline int unknown_material() {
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

inline void attr_doubles(hid_t loc, const char *name, const std::vector<double> &v, bool scalar = false) {
  const hsize_t dims[1] = {v.size()};
  const hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr);
  const hid_t a = H5Acreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  H5Sclose(space);
}

inline void attr_uints(hid_t loc, const char *name, const std::vector<double> &v) {
  std::vector<unsigned> u(v.begin(), v.end());
  const hsize_t dims[1] = {u.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t a = H5Acreate2(loc, name, H5T_STD_U32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_UINT, u.data());
  H5Aclose(a);
  H5Sclose(space);
}

inline void dataset(hid_t loc, const char *name, hid_t file_type, hid_t mem_type, const void *data,
             std::vector<hsize_t> dims) {
  const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d);
  H5Sclose(space);
}

inline void write_ic(const std::string &path, const IcSpec &s) {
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

inline Failure read_failure(const std::string &path, bool require_mat = false,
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

inline Failure ic_failure(const IcSpec &s, bool require_mat = false) {
  TempDir dir;
  const std::string path = dir.file("ic.hdf5");
  write_ic(path, s);
  return read_failure(path, require_mat);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

inline ParticleSet sample_particles(size_t n) {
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

inline const char *sample_yaml =
    "MetaData:\n  run_name: round_trip_run\n"
    "InternalUnitSystem:\n  UnitMass_in_cgs: 5.9724e27\n  UnitLength_in_cgs: 6.371e8\n"
    "  UnitVelocity_in_cgs: 6.371e8\n  UnitCurrent_in_cgs: 1.\n  UnitTemp_in_cgs: 1.\n"
    "EoS:\n  planetary_use_idg_def: 1\n  list: [1, 2, 3]\n"
    "Snapshots:\n  basename: snap\n  time_first: 0.\n";

}  // namespace eoskit::test::hdf5

#endif /* EOSKIT_TESTS_HDF5_TEST_UTIL_HPP */
