/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: SWIFT-format HDF5 snapshots and initial conditions: round
 * trips, the layout, unit conversion, both SWIFT naming conventions and
 * shapes.  Every file is made here with the HDF5 C API (hdf5_test_util.hpp);
 * every reader error and truncated or corrupted files are in
 * test_hdf5_ic_errors.cc. */
#include <random>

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

/* ---- SWIFT's /Cells ---------------------------------------------------- */

template <class T>
std::vector<T> read_all(hid_t loc, const std::string &name, hid_t mem_type, size_t per_row) {
  const hid_t ds = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << name;
  if (ds < 0) return {};
  const hid_t space = H5Dget_space(ds);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  std::vector<T> v(dims[0] * per_row);
  if (!v.empty()) {
    EXPECT_GE(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  }
  H5Sclose(space);
  H5Dclose(ds);
  return v;
}

/* Particles in a box, written by cell as SWIFT does: each cell's rows lie in
 * the cell, counts and offsets index them (swiftsimio's spatial masks read
 * exactly these), empty cells have SWIFT's +-DBL_MAX bounds, and reading the
 * snapshot back gives every particle (by ID) unchanged. */
TEST(Hdf5Snapshot, ParticlesAreWrittenBySwiftsTopLevelCells) {
  TempDir dir;
  const UnitSystem units;
  ParticleSet p = sample_particles(600);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0., 1.);
  const double box[3] = {12.5, 13.5, 14.5};
  for (auto &x : p.x)
    for (int d = 0; d < 3; ++d) x[d] = box[d] * U(rng) * (d == 2 ? 0.5 : 1.);
  for (bool periodic : {true, false}) {
    SCOPED_TRACE(periodic ? "periodic" : "open, particles outside the header's box");
    SimHeader h{{box[0], box[1], box[2]}, EOSKIT_HYDRO_DIMENSION, 0.5};
    h.periodic = periodic;
    if (!periodic) p.x[7][0] = -4.; /* outside: the cells cover the bounding box */
    const Parameters params = Parameters::from_string(
        "Scheduler:\n  max_top_level_cells: 4\n", "cells.yml");
    const std::string path = dir.file("cells.hdf5");
    eoskit::io::write_snapshot(path, p, h, units, params);

    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t meta = H5Gopen2(f, "Cells/Meta-data", H5P_DEFAULT);
    ASSERT_GE(meta, 0);
    int cdim[3] = {0, 0, 0}, nr = 0;
    double width[3] = {0., 0., 0.};
    const hid_t a1 = H5Aopen(meta, sc::cells::dimension, H5P_DEFAULT);
    H5Aread(a1, H5T_NATIVE_INT, cdim);
    H5Aclose(a1);
    const hid_t a2 = H5Aopen(meta, sc::cells::nr_cells, H5P_DEFAULT);
    H5Aread(a2, H5T_NATIVE_INT, &nr);
    H5Aclose(a2);
    const hid_t a3 = H5Aopen(meta, sc::cells::size, H5P_DEFAULT);
    H5Aread(a3, H5T_NATIVE_DOUBLE, width);
    H5Aclose(a3);
    H5Gclose(meta);
    if (periodic) {
      /* SWIFT's rule: floor(L_k / (0.99 L_max / 4)) = 3, 3, 4. */
      EXPECT_EQ(cdim[0], 3);
      EXPECT_EQ(cdim[1], 3);
      EXPECT_EQ(cdim[2], 4);
      EXPECT_DOUBLE_EQ(width[2], box[2] / 4.);
    }
    ASSERT_EQ(nr, cdim[0] * cdim[1] * cdim[2]);
    const auto centre = read_all<double>(f, "Cells/Centres", H5T_NATIVE_DOUBLE, 3);
    const auto count = read_all<long long>(f, "Cells/Counts/PartType0", H5T_NATIVE_LLONG, 1);
    const auto offset =
        read_all<long long>(f, "Cells/OffsetsInFile/PartType0", H5T_NATIVE_LLONG, 1);
    const auto files = read_all<int>(f, "Cells/Files/PartType0", H5T_NATIVE_INT, 1);
    const auto lo = read_all<double>(f, "Cells/MinPositions/PartType0", H5T_NATIVE_DOUBLE, 3);
    const auto hi = read_all<double>(f, "Cells/MaxPositions/PartType0", H5T_NATIVE_DOUBLE, 3);
    const auto x = read_all<double>(f, "PartType0/Coordinates", H5T_NATIVE_DOUBLE, 3);
    H5Fclose(f);
    ASSERT_EQ(count.size(), (size_t)nr);
    ASSERT_EQ(offset.size(), (size_t)nr);
    ASSERT_EQ(files.size(), (size_t)nr);
    ASSERT_EQ(centre.size(), 3u * nr);
    long long next = 0;
    int empty = 0;
    for (int k = 0; k < nr; ++k) {
      EXPECT_EQ(offset[k], next) << "cell " << k;
      EXPECT_EQ(files[k], 0);
      next += count[k];
      if (count[k] == 0) {
        ++empty;
        for (int d = 0; d < 3; ++d) {
          EXPECT_EQ(lo[3 * k + d], std::numeric_limits<double>::max());
          EXPECT_EQ(hi[3 * k + d], -std::numeric_limits<double>::max());
        }
      }
      for (long long r = offset[k]; r < offset[k] + count[k]; ++r)
        for (int d = 0; d < 3; ++d) {
          const double q = x[3 * r + d];
          EXPECT_GE(q, lo[3 * k + d]);
          EXPECT_LE(q, hi[3 * k + d]);
          EXPECT_GE(q, centre[3 * k + d] - 0.5 * width[d] - 1e-12 * box[d])
              << "row " << r << " cell " << k;
          EXPECT_LE(q, centre[3 * k + d] + 0.5 * width[d] + 1e-12 * box[d])
              << "row " << r << " cell " << k;
        }
    }
    EXPECT_EQ(next, (long long)p.size());
    if (periodic)
      EXPECT_GT(empty, 0); /* z only fills half the box */
    else
      EXPECT_DOUBLE_EQ(centre[0] - 0.5 * width[0], -4.); /* the bounding box */

    SimHeader back;
    const ParticleSet q = eoskit::io::read_initial_conditions(path, units, back, true);
    ASSERT_EQ(q.size(), p.size());
    std::map<long long, size_t> row_of;
    for (size_t r = 0; r < q.size(); ++r) row_of[q.id[r]] = r;
    size_t moved = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(row_of.count(p.id[i]), 1u);
      const size_t r = row_of[p.id[i]];
      moved += r != i;
      EXPECT_EQ(q.x[r], p.x[i]);
      EXPECT_EQ(q.v[r], p.v[i]);
      EXPECT_EQ(q.m[r], p.m[i]);
      EXPECT_EQ(q.u[r], p.u[i]);
      EXPECT_EQ(q.rho[r], p.rho[i]);
      EXPECT_EQ(q.mat_id[r], p.mat_id[i]);
    }
    EXPECT_GT(moved, p.size() / 2);
  }

  /* The key is SWIFT's; a value the snapshot cannot hold is an error naming it. */
  for (const char *bad : {"0", "1000", "x"}) {
    const Parameters params = Parameters::from_string(
        std::string("Scheduler:\n  max_top_level_cells: ") + bad + "\n", "bad.yml");
    try {
      eoskit::io::write_snapshot(dir.file("bad.hdf5"), p, SimHeader{}, units, params);
      ADD_FAILURE() << bad;
    } catch (const Error &e) {
      EXPECT_CONTAINS(e.what(), "Scheduler:max_top_level_cells");
      EXPECT_CONTAINS(e.what(), "bad.yml");
    }
  }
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
