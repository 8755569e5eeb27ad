/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: SWIFT-style HDF5 snapshots (see snapshot_writer.hpp). */
#include "io/snapshot_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <limits>
#include <new>
#include <utility>
#include <vector>

#include <gsl/gsl_version.h>
#include <hdf5.h>
#include <unistd.h>
#include <ctime>

#include "eos/error.hpp"
#include "eoskit_config.h"
#include "io/hdf5_schema.hpp"
#include "io/hdf5_util.hpp"

namespace eoskit::io {

namespace {

namespace sc = schema;

/* SWIFT's "Expression for physical CGS units", e.g. "a^-3 U_M U_L^-3  [ g cm^-3 ]"
 * ("[ - ] " for a number). */
std::string unit_expression(const sc::Field &f) {
  static const char *base[5] = {"U_M", "U_L", "U_t", "U_I", "U_T"};
  static const char *cgs[5] = {"g", "cm", "s", "A", "K"};
  auto power = [](const char *sym, double e) {
    char buf[48];
    if (e == 1.) std::snprintf(buf, sizeof buf, "%s", sym);
    else std::snprintf(buf, sizeof buf, "%s^%.4g", sym, e);
    return std::string(buf);
  };
  std::string units, symbols;
  for (int k = 0; k < 5; ++k) {
    if (f.units[k] == 0.) continue;
    units += (units.empty() ? "" : " ") + power(base[k], f.units[k]);
    symbols += (symbols.empty() ? "" : " ") + power(cgs[k], f.units[k]);
  }
  if (units.empty()) return "[ - ] ";
  const std::string a = f.a_scale == 0. ? "" : power("a", f.a_scale) + " ";
  return a + units + "  [ " + symbols + " ]";
}

/* The physical constants eoskit uses or a planetary user reads, in cgs
 * (CODATA 2018; Earth's mass and radius as SWIFT's), with their powers of
 * mass, length, time, current and temperature. */
struct Constant {
  const char *name;
  double cgs;
  sc::UnitExponents units;
};
constexpr Constant constants[] = {
    {"newton_G", 6.67430e-8, {-1., 3., -2., 0., 0.}},
    {"boltzmann_k", 1.380649e-16, {1., 2., -2., 0., -1.}},
    {"proton_mass", 1.67262192369e-24, {1., 0., 0., 0., 0.}},
    {"speed_light_c", 2.99792458e10, {0., 1., -1., 0., 0.}},
    {"avogadro_number", 6.02214076e23, {0., 0., 0., 0., 0.}},
    {"earth_mass", 5.97217e27, {1., 0., 0., 0., 0.}},
    {"earth_radius", 6.3781e8, {0., 1., 0., 0., 0.}},
    {"solar_mass", 1.98841e33, {1., 0., 0., 0., 0.}},
    {"astronomical_unit", 1.49597870700e13, {0., 1., 0., 0., 0.}},
    {"year", 3.15569251e7, {0., 0., 1., 0., 0.}},
};

std::string compiler_name() {
#if defined(__clang__)
  return "Clang";
#elif defined(__GNUC__)
  return "GCC";
#else
  return "unknown";
#endif
}

std::string compiler_version() {
#if defined(__clang__)
  return std::to_string(__clang_major__) + "." + std::to_string(__clang_minor__) + "." +
         std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  return std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}

class Writer {
 public:
  Writer(const std::string &path, const std::string &tmp, bool ic_names)
      : path_(path), tmp_(tmp), ic_names_(ic_names) {}

  [[noreturn]] void fail(const std::string &what) const {
    throw Error(EOS_EFILE, path_ + ": cannot write the " +
                               (ic_names_ ? "initial conditions: " : "snapshot: ") + what +
                               hdf5_reason());
  }
  void check(herr_t status, const std::string &what) const {
    if (status < 0) fail(what);
  }

  Handle group(hid_t loc, const char *name, hid_t gcpl = H5P_DEFAULT) const {
    Handle g(H5Gcreate2(loc, name, H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(std::string("cannot create group /") + name);
    return g;
  }

  /* A 1-D attribute of n values (SWIFT writes even single numbers so). */
  void attr(hid_t obj, const char *name, hid_t file_type, hid_t mem_type, const void *data,
            size_t n) const {
    const hsize_t dims[1] = {hsize_t(n)};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    if (!space.ok()) fail(std::string("cannot create the dataspace of attribute ") + name);
    Handle a(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) fail(std::string("cannot create attribute ") + name);
    check(H5Awrite(a.get(), mem_type, data), std::string("cannot write attribute ") + name);
  }
  void attr_d(hid_t obj, const char *name, const double *v, size_t n) const {
    attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, n);
  }
  void attr_d(hid_t obj, const char *name, double v) const { attr_d(obj, name, &v, 1); }
  void attr_f(hid_t obj, const char *name, float v) const {
    attr(obj, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, &v, 1);
  }
  void attr_i(hid_t obj, const char *name, const int *v, size_t n) const {
    attr(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, v, n);
  }
  void attr_i(hid_t obj, const char *name, int v) const { attr_i(obj, name, &v, 1); }

  /* A scalar fixed-length string, as SWIFT writes them (h5py reads bytes). */
  void attr_s(hid_t obj, const char *name, const std::string &value) const {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!type.ok()) fail(std::string("cannot create the type of attribute ") + name);
    check(H5Tset_size(type.get(), value.size() + 1),
          std::string("cannot size attribute ") + name);
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM),
          std::string("cannot set the padding of attribute ") + name);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    if (!space.ok()) fail(std::string("cannot create the dataspace of attribute ") + name);
    Handle a(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.ok()) fail(std::string("cannot create attribute ") + name);
    check(H5Awrite(a.get(), type.get(), value.c_str()),
          std::string("cannot write attribute ") + name);
  }

  /* A 1-D dataset of fixed-length strings (SWIFT's Header/PartTypeNames: 128 bytes). */
  void string_dataset(hid_t loc, const char *name, const char *const *values, size_t n) const {
    constexpr size_t width = 128;
    std::vector<char> buf(n * width, '\0');
    for (size_t k = 0; k < n; ++k) std::strncpy(&buf[k * width], values[k], width - 1);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!type.ok() || H5Tset_size(type.get(), width) < 0)
      fail(std::string("cannot create the type of dataset ") + name);
    const hsize_t dims[1] = {hsize_t(n)};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    if (!space.ok()) fail(std::string("cannot create the dataspace of ") + name);
    Handle ds(H5Dcreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    if (!ds.ok()) fail(std::string("cannot create dataset ") + name);
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()),
          std::string("cannot write dataset ") + name);
  }

  /* A dataset of rows x cols numbers, without attributes (those of /Cells;
   * field() adds a particle dataset's). */
  Handle plain(hid_t loc, const char *name, hid_t file_type, hid_t mem_type, const void *data,
               size_t rows, size_t cols) const {
    const hsize_t dims[2] = {hsize_t(rows), hsize_t(cols)};
    Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    if (!space.ok()) fail(std::string("cannot create the dataspace of ") + name);
    Handle ds(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    if (!ds.ok()) fail(std::string("cannot create dataset ") + name);
    if (rows > 0)
      check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
            std::string("cannot write dataset ") + name);
    return ds;
  }

  /* A particle dataset and its SWIFT unit attributes, under the snapshot
   * name or (ic_names_) SWIFT's initial-conditions spelling. */
  void field(hid_t gas, const sc::Field &f, hid_t file_type, hid_t mem_type, const void *data,
             size_t n, const UnitSystem &internal) const {
    const char *name = ic_names_ && f.alt_name ? f.alt_name : f.name;
    const Handle ds = plain(gas, name, file_type, mem_type, data, n, (size_t)f.columns);
    const eos_unit_system &b = internal.base();
    const double cgs[5] = {b.UnitMass_in_cgs, b.UnitLength_in_cgs,
                           b.UnitLength_in_cgs / b.UnitVelocity_in_cgs, b.UnitCurrent_in_cgs,
                           b.UnitTemp_in_cgs};
    double conversion = 1.;
    for (int k = 0; k < 5; ++k) {
      attr_f(ds.get(), sc::dataset_attr::unit_exponents[k], float(f.units[k]));
      if (f.units[k] != 0.) conversion *= std::pow(cgs[k], f.units[k]);
    }
    attr_f(ds.get(), sc::dataset_attr::h_scale_exponent, 0.f);
    attr_f(ds.get(), sc::dataset_attr::a_scale_exponent, float(f.a_scale));
    attr_d(ds.get(), sc::dataset_attr::conversion_factor, conversion);
    /* Non-cosmological: a = 1, so physical and comoving factors agree. */
    attr_d(ds.get(), sc::dataset_attr::physical_conversion_factor, conversion);
    attr_s(ds.get(), sc::dataset_attr::description, f.description);
    attr_s(ds.get(), sc::dataset_attr::expression, unit_expression(f));
    attr_s(ds.get(), sc::dataset_attr::lossy_filter, "None");
    /* SWIFT: IDs are stored as they are (physical), every other field comoving. */
    const unsigned char is_id = &f == &sc::field::particle_ids, comoving = !is_id;
    attr(ds.get(), sc::dataset_attr::convertible, H5T_STD_U8LE, H5T_NATIVE_UCHAR, &comoving, 1);
    attr(ds.get(), sc::dataset_attr::stored_physical, H5T_STD_U8LE, H5T_NATIVE_UCHAR, &is_id, 1);
  }
  void real_field(hid_t gas, const sc::Field &f, const double *data, size_t n,
                  const UnitSystem &internal) const {
    field(gas, f, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, n, internal);
  }

  const std::string &path_;
  const std::string &tmp_;
  bool ic_names_;
};

void check_size(const std::string &path, const char *name, size_t got, size_t n,
                bool may_be_empty) {
  if (got == n || (may_be_empty && got == 0)) return;
  throw Error(EOS_EINVAL, path + ": cannot write the snapshot: " + name + " has " +
                              std::to_string(got) + " entries, expected " + std::to_string(n) +
                              (may_be_empty ? " (or none)" : "") + " (one per particle)");
}

/* SWIFT's top-level cells of a snapshot: cdim_k = floor(L_k / cell_min) with
 * cell_min = tol L_max / Scheduler:max_top_level_cells, tol = max(1 - 1/n^2,
 * 0.99) (SWIFT's space_init, without its h_max floor), over [0, BoxSize) when
 * every particle is inside it, else over the particles' bounding box (an open
 * run whose particles left the box).  Particles are written cell by cell (cell
 * index (i cdim_y + j) cdim_z + k, as SWIFT), in their order within a cell. */
struct CellLayout {
  int cdim[3] = {1, 1, 1};
  double origin[3] = {0., 0., 0.}, width[3] = {1., 1., 1.};
  std::vector<size_t> order;             /* file row -> particle */
  std::vector<long long> count, offset;  /* per cell */
  std::vector<double> centre, lo, hi;    /* 3 per cell */
  size_t cells() const { return count.size(); }
};

CellLayout cell_layout(const ParticleSet &p, const SimHeader &h, const Parameters &params) {
  namespace cs = sc::cells;
  const long max_cells = params.get_int(cs::max_top_level_cells_parameter,
                                        cs::max_top_level_cells_default, "an integer >= 1");
  if (max_cells < 1 || max_cells > cs::max_top_level_cells_written)
    params.invalid(cs::max_top_level_cells_parameter, "out of range",
                   "an integer in [1, 256] (the snapshot's /Cells holds that many per side)");
  const size_t n = p.size();
  CellLayout c;
  bool inside = true;
  double mn[3], mx[3];
  for (int d = 0; d < 3; ++d) {
    mn[d] = std::numeric_limits<double>::infinity();
    mx[d] = -mn[d];
    inside = inside && h.box[d] > 0. && std::isfinite(h.box[d]);
  }
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      const double q = p.x[i][d];
      mn[d] = std::min(mn[d], q);
      mx[d] = std::max(mx[d], q);
      inside = inside && q >= 0. && q < h.box[d];
    }
  double ext[3];
  for (int d = 0; d < 3; ++d) {
    if (inside) {
      c.origin[d] = 0.;
      ext[d] = h.box[d];
    } else if (n > 0 && std::isfinite(mn[d]) && std::isfinite(mx[d]) && mx[d] > mn[d]) {
      c.origin[d] = mn[d];
      ext[d] = mx[d] - mn[d];
    } else {
      c.origin[d] = n > 0 && std::isfinite(mn[d]) ? mn[d] : 0.;
      ext[d] = h.box[d] > 0. && std::isfinite(h.box[d]) ? h.box[d] : 1.;
    }
  }
  const double ext_max = std::max({ext[0], ext[1], ext[2]});
  const double m = (double)max_cells;
  const double cell_min = std::max(1. - 1. / (m * m), 0.99) * ext_max / m;
  for (int d = 0; d < 3; ++d) {
    c.cdim[d] = (int)std::clamp(std::floor(ext[d] / cell_min), 1., m + 1.);
    c.width[d] = ext[d] / c.cdim[d];
  }
  const size_t ncell = (size_t)c.cdim[0] * (size_t)c.cdim[1] * (size_t)c.cdim[2];
  std::vector<size_t> cell(n);
  c.count.assign(ncell, 0);
  for (size_t i = 0; i < n; ++i) {
    size_t idx = 0;
    for (int d = 0; d < 3; ++d) {
      const double q = std::floor((p.x[i][d] - c.origin[d]) / c.width[d]);
      const long k = std::isfinite(q) ? (long)std::clamp(q, 0., (double)(c.cdim[d] - 1)) : 0;
      idx = idx * (size_t)c.cdim[d] + (size_t)k;
    }
    cell[i] = idx;
    ++c.count[idx];
  }
  c.offset.assign(ncell, 0);
  for (size_t k = 1; k < ncell; ++k) c.offset[k] = c.offset[k - 1] + c.count[k - 1];
  c.order.resize(n);
  std::vector<long long> fill(c.offset);
  for (size_t i = 0; i < n; ++i) c.order[(size_t)fill[cell[i]]++] = i;
  c.centre.resize(3 * ncell);
  c.lo.assign(3 * ncell, std::numeric_limits<double>::max());
  c.hi.assign(3 * ncell, -std::numeric_limits<double>::max());
  for (size_t k = 0; k < ncell; ++k) {
    const size_t ijk[3] = {k / ((size_t)c.cdim[1] * c.cdim[2]), (k / c.cdim[2]) % c.cdim[1],
                           k % c.cdim[2]};
    for (int d = 0; d < 3; ++d)
      c.centre[3 * k + d] = c.origin[d] + ((double)ijk[d] + 0.5) * c.width[d];
  }
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      c.lo[3 * cell[i] + d] = std::min(c.lo[3 * cell[i] + d], p.x[i][d]);
      c.hi[3 * cell[i] + d] = std::max(c.hi[3 * cell[i] + d], p.x[i][d]);
    }
  return c;
}

/* v in the file's row order (v itself without cells). */
template <class T>
const T *in_rows(const std::vector<T> &v, const CellLayout *cells, std::vector<T> &scratch) {
  if (!cells || v.empty()) return v.data();
  scratch.resize(v.size());
  for (size_t r = 0; r < v.size(); ++r) scratch[r] = v[cells->order[r]];
  return scratch.data();
}

void write_cells(const Writer &w, hid_t file, const CellLayout &c) {
  namespace cs = sc::cells;
  const Handle g = w.group(file, cs::group);
  const size_t k = c.cells();
  w.plain(g.get(), cs::centres, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.centre.data(), k, 3);
  const std::vector<int> files(k, 0);
  const struct {
    const char *name;
    hid_t file_type, mem_type;
    const void *data;
    size_t cols;
  } sets[] = {{cs::counts, H5T_STD_I64LE, H5T_NATIVE_LLONG, c.count.data(), 1},
              {cs::offsets, H5T_STD_I64LE, H5T_NATIVE_LLONG, c.offset.data(), 1},
              {cs::files, H5T_STD_I32LE, H5T_NATIVE_INT, files.data(), 1},
              {cs::min_positions, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.lo.data(), 3},
              {cs::max_positions, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, c.hi.data(), 3}};
  for (const auto &s : sets) {
    const Handle sub = w.group(g.get(), s.name);
    w.plain(sub.get(), sc::group::gas, s.file_type, s.mem_type, s.data, k, s.cols);
  }
  const Handle meta = w.group(g.get(), cs::meta_data);
  w.attr_i(meta.get(), cs::dimension, c.cdim, 3);
  w.attr_i(meta.get(), cs::nr_cells, (int)k);
  w.attr_d(meta.get(), cs::size, c.width, 3);
}

void write_file(const Writer &w, const std::string &tmp, const ParticleSet &p,
                const SimHeader &h, const UnitSystem &internal, const Parameters &params,
                const std::vector<int> &mat, const CellLayout *cells) {
  const size_t n = p.size();
  /* The HDF5 1.8 format: attributes in dense storage (a B-tree by name), so
   * that /Parameters with n keys costs O(n log n), not O(n^2) as in the
   * object header of the 1.6 format. */
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.ok() || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST) < 0)
    w.fail("cannot set the file format of " + tmp);
  Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!file.ok()) w.fail("cannot create " + tmp);
  {
    const Handle g = w.group(file.get(), sc::group::header);
    constexpr int nt = sc::header::num_types_written;
    long long this_file[nt] = {};
    unsigned total[nt] = {}, high[nt] = {};
    int zeros[nt] = {};
    double mass_table[nt] = {};
    this_file[0] = static_cast<long long>(n);
    total[0] = static_cast<unsigned>(static_cast<unsigned long long>(n) & 0xffffffffULL);
    high[0] = static_cast<unsigned>(static_cast<unsigned long long>(n) >> 32);
    w.attr_d(g.get(), sc::header::box_size, h.box.data(), 3);
    w.attr_d(g.get(), sc::header::time, h.time);
    w.attr(g.get(), sc::header::num_part_this_file, H5T_STD_I64LE, H5T_NATIVE_LLONG, this_file,
           nt);
    w.attr(g.get(), sc::header::num_part_total, H5T_STD_U32LE, H5T_NATIVE_UINT, total, nt);
    w.attr(g.get(), sc::header::num_part_high_word, H5T_STD_U32LE, H5T_NATIVE_UINT, high, nt);
    w.attr_i(g.get(), sc::header::num_part_types, nt);
    w.attr_d(g.get(), sc::header::mass_table, mass_table, nt);
    w.attr_i(g.get(), sc::header::num_files_per_snapshot, 1);
    w.attr_i(g.get(), sc::header::dimension, h.dimension);
    w.attr_i(g.get(), sc::header::flag_entropy_ics, zeros, nt);
    w.attr_i(g.get(), sc::header::periodic, h.periodic ? 1 : 0);
    w.attr_d(g.get(), sc::header::scale_factor, 1.);
    w.attr_d(g.get(), sc::header::redshift, 0.);
    w.attr_s(g.get(), sc::header::code, sc::header::code_value);
    w.attr_s(g.get(), sc::header::code_version, EOSKIT_VERSION);
    w.attr_s(g.get(), sc::header::run_name,
             params.get_string(sc::run_name_parameter, sc::header::run_name_default,
                               "the name of the run"));
    w.attr_s(g.get(), sc::header::output_type, sc::header::output_type_value);
    w.attr_s(g.get(), sc::header::equation_of_state, EOSKIT_EOS_NAME);
    w.attr_s(g.get(), sc::header::adiabatic_index, EOSKIT_GAMMA_NAME);
    int can_have[nt] = {1};
    double initial_mass[nt] = {};
    if (n > 0) initial_mass[0] = p.m[0];
    const double shift[3] = {0., 0., 0.};
    long long total_ll[nt] = {};
    total_ll[0] = static_cast<long long>(n);
    w.attr_i(g.get(), sc::header::can_have_types, can_have, nt);
    w.attr_d(g.get(), sc::header::initial_mass_table, initial_mass, nt);
    w.attr_s(g.get(), sc::header::select_output, sc::header::select_output_value);
    w.attr_d(g.get(), sc::header::shift, shift, 3);
    char date[64] = "";
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    if (gmtime_r(&now, &utc)) std::strftime(date, sizeof date, "%H:%M:%S %Y-%m-%d UTC", &utc);
    w.attr_s(g.get(), sc::header::snapshot_date, date);
    char host[256] = "";
    if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    w.attr_s(g.get(), sc::header::system, host);
    w.attr_i(g.get(), sc::header::this_file, 0);
    w.attr_d(g.get(), sc::header::time_base_dt, 0.);
    w.attr_d(g.get(), sc::header::time_base_dloga, 0.);
    w.attr(g.get(), sc::header::total_number_of_particles, H5T_STD_I64LE, H5T_NATIVE_LLONG,
           total_ll, nt);
    w.attr_i(g.get(), sc::header::virtual_file, 0);
    w.string_dataset(g.get(), sc::header::part_type_names, sc::header::part_type_name_values.data(),
                     sc::header::part_type_name_values.size());
  }
  {
    const Handle g = w.group(file.get(), sc::group::code);
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    w.attr_s(g.get(), sc::code::code, sc::header::code_value);
    w.attr_s(g.get(), sc::code::version, EOSKIT_VERSION);
    w.attr_s(g.get(), sc::code::compiler_name, compiler_name());
    w.attr_s(g.get(), sc::code::compiler_version, compiler_version());
    w.attr_s(g.get(), sc::code::git_branch, "unknown");
    w.attr_s(g.get(), sc::code::git_revision, "unknown");
    w.attr_s(g.get(), sc::code::git_date, "unknown");
    w.attr_s(g.get(), sc::code::mpi_library, "Non-MPI version of eoskit");
    w.attr_s(g.get(), sc::code::hdf5_version, std::to_string(major) + "." +
                                                  std::to_string(minor) + "." +
                                                  std::to_string(release));
    w.attr_s(g.get(), sc::code::gsl_version, gsl_version);
    w.attr_s(g.get(), sc::code::fftw_version, "not used");
  }
  for (const MetaGroup &mg : h.run_metadata) {
    const Handle g = w.group(file.get(), mg.name.c_str());
    for (const auto &a : mg.attributes) {
      if (const double *d = std::get_if<double>(&a.second)) w.attr_d(g.get(), a.first.c_str(), *d);
      else if (const int *i = std::get_if<int>(&a.second)) w.attr_i(g.get(), a.first.c_str(), *i);
      else w.attr_s(g.get(), a.first.c_str(), std::get<std::string>(a.second));
    }
  }
  {
    const Handle g = w.group(file.get(), sc::group::subgrid_scheme);
    for (const char *model : sc::subgrid_models) w.attr_s(g.get(), model, "None");
    w.group(g.get(), sc::group::named_columns);
  }
  w.group(file.get(), sc::group::recording_triggers);
  {
    const Handle g = w.group(file.get(), sc::group::cosmology);
    w.attr_i(g.get(), sc::cosmology::cosmological_run, 0);
  }
  {
    const Handle g = w.group(file.get(), sc::group::units);
    const eos_unit_system &b = internal.base();
    const double cgs[5] = {b.UnitMass_in_cgs, b.UnitLength_in_cgs,
                           b.UnitLength_in_cgs / b.UnitVelocity_in_cgs, b.UnitCurrent_in_cgs,
                           b.UnitTemp_in_cgs};
    for (size_t k = 0; k < sc::units::all.size(); ++k) w.attr_d(g.get(), sc::units::all[k], cgs[k]);
    const Handle ic = w.group(file.get(), sc::group::internal_code_units);
    for (size_t k = 0; k < sc::units::all.size(); ++k)
      w.attr_d(ic.get(), sc::units::all[k], cgs[k]);
    const Handle pc = w.group(file.get(), sc::group::physical_constants);
    const Handle pc_cgs = w.group(pc.get(), sc::group::constants_cgs);
    const Handle pc_int = w.group(pc.get(), sc::group::constants_internal);
    for (const Constant &c : constants) {
      double in_units = c.cgs;
      for (int k = 0; k < 5; ++k)
        if (c.units[k] != 0.) in_units /= std::pow(cgs[k], c.units[k]);
      w.attr_d(pc_cgs.get(), c.name, c.cgs);
      w.attr_d(pc_int.get(), c.name, in_units);
    }
  }
  {
    const Handle g = w.group(file.get(), sc::group::gas);
    std::vector<std::array<double, 3>> sv;
    std::vector<double> sd;
    std::vector<long long> sl;
    std::vector<int> si;
    const auto vec3 = [&](const sc::Field &f, const std::vector<std::array<double, 3>> &v) {
      const std::array<double, 3> *r = in_rows(v, cells, sv);
      w.real_field(g.get(), f, v.empty() ? nullptr : r->data(), n, internal);
    };
    const auto real = [&](const sc::Field &f, const std::vector<double> &v) {
      if (!v.empty()) w.real_field(g.get(), f, in_rows(v, cells, sd), n, internal);
    };
    vec3(sc::field::coordinates, p.x);
    vec3(sc::field::velocities, p.v);
    real(sc::field::masses, p.m);
    real(sc::field::smoothing_lengths, p.h);
    real(sc::field::internal_energies, p.u);
    w.field(g.get(), sc::field::particle_ids, H5T_STD_I64LE, H5T_NATIVE_LLONG,
            in_rows(p.id, cells, sl), n, internal);
    w.field(g.get(), sc::field::material_ids, H5T_STD_I32LE, H5T_NATIVE_INT,
            in_rows(mat, cells, si), n, internal);
    real(sc::field::densities, p.rho);
    real(sc::field::pressures, p.P);
    real(sc::field::entropies, p.s);
    real(sc::field::temperatures, p.T);
    real(sc::field::potentials, p.phi);
    if (!p.table_flags.empty())
      w.field(g.get(), sc::field::out_of_table_flags, H5T_STD_I32LE, H5T_NATIVE_INT,
              in_rows(p.table_flags, cells, si), n, internal);
    H5G_info_t info{};
    w.check(H5Gget_info(g.get(), &info), "cannot count the datasets of /PartType0");
    const long long count = static_cast<long long>(n);
    w.attr_i(g.get(), sc::part_type::number_of_fields, static_cast<int>(info.nlinks));
    w.attr(g.get(), sc::part_type::number_of_particles, H5T_STD_I64LE, H5T_NATIVE_LLONG, &count, 1);
    w.attr(g.get(), sc::part_type::total_number_of_particles, H5T_STD_I64LE, H5T_NATIVE_LLONG,
           &count, 1);
  }
  if (cells) write_cells(w, file.get(), *cells);
  w.check(H5Lcreate_soft((std::string("/") + sc::group::gas).c_str(), file.get(),
                         sc::group::gas_particles, H5P_DEFAULT, H5P_DEFAULT),
          std::string("cannot link /") + sc::group::gas_particles);
  {
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    if (!gcpl.ok() || H5Pset_attr_phase_change(gcpl.get(), 0, 0) < 0)
      w.fail(std::string("cannot set the attribute storage of /") + sc::group::parameters);
    const Handle g = w.group(file.get(), sc::group::parameters, gcpl.get());
    for (const auto &kv : params.entries()) w.attr_s(g.get(), kv.first.c_str(), kv.second);
  }
  {
    /* SWIFT's /UnusedParameters: the file's keys the run has not read. */
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    if (!gcpl.ok() || H5Pset_attr_phase_change(gcpl.get(), 0, 0) < 0)
      w.fail(std::string("cannot set the attribute storage of /") + sc::group::unused_parameters);
    const Handle g = w.group(file.get(), sc::group::unused_parameters, gcpl.get());
    for (const auto &kv : params.entries())
      if (!params.was_read(kv.first)) w.attr_s(g.get(), kv.first.c_str(), kv.second);
  }
  if (!file.close()) w.fail("cannot close " + tmp);
}

/* The state the signal handler reads: fixed buffers, set before use. */
char unfinished_path[4096];
volatile std::sig_atomic_t unfinished_set = 0;
char program_name[64] = "eoskit";

void say(const char *text) {
  ssize_t r = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)r;
}

extern "C" void on_interrupt(int sig) {
  say(program_name);
  say(sig == SIGINT ? ": interrupted by SIGINT" : ": interrupted by SIGTERM");
  if (unfinished_set && ::unlink(unfinished_path) == 0) {
    say("; removed the unfinished snapshot ");
    say(unfinished_path);
  }
  say("\n");
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

UnfinishedFile::UnfinishedFile(const std::string &path) {
  unfinished_set = 0;
  if (path.size() >= sizeof unfinished_path) return; /* too long to register */
  std::memcpy(unfinished_path, path.c_str(), path.size() + 1);
  unfinished_set = 1;
}

void UnfinishedFile::done() { unfinished_set = 0; }

InterruptCleanup::InterruptCleanup(const char *program) {
  std::snprintf(program_name, sizeof program_name, "%s", program);
  const int sigs[2] = {SIGINT, SIGTERM};
  for (int k = 0; k < 2; ++k) {
    old_[k] = nullptr;
    struct sigaction previous;
    if (::sigaction(sigs[k], nullptr, &previous) != 0 || previous.sa_handler == SIG_IGN)
      continue;
    struct sigaction act {};
    act.sa_handler = on_interrupt;
    sigemptyset(&act.sa_mask);
    old_[k] = new struct sigaction(previous);
    ::sigaction(sigs[k], &act, nullptr);
  }
}

InterruptCleanup::~InterruptCleanup() {
  const int sigs[2] = {SIGINT, SIGTERM};
  for (int k = 0; k < 2; ++k)
    if (old_[k]) {
      ::sigaction(sigs[k], old_[k], nullptr);
      delete old_[k];
    }
}

namespace {

void write(const std::string &path, const ParticleSet &p, const SimHeader &h,
           const UnitSystem &internal, const Parameters &params, bool ic_names) {
  const size_t n = p.size();
  check_size(path, sc::field::velocities.name, p.v.size(), n, false);
  check_size(path, sc::field::masses.name, p.m.size(), n, false);
  check_size(path, sc::field::smoothing_lengths.name, p.h.size(), n, false);
  check_size(path, sc::field::internal_energies.name, p.u.size(), n, false);
  check_size(path, sc::field::particle_ids.name, p.id.size(), n, false);
  check_size(path, sc::field::densities.name, p.rho.size(), n, true);
  check_size(path, sc::field::pressures.name, p.P.size(), n, true);
  check_size(path, sc::field::entropies.name, p.s.size(), n, true);
  check_size(path, sc::field::temperatures.name, p.T.size(), n, true);
  check_size(path, sc::field::out_of_table_flags.name, p.table_flags.size(), n, true);
  check_size(path, sc::field::potentials.name, p.phi.size(), n, true);
#if defined(EOS_PLANETARY)
  check_size(path, sc::field::material_ids.name, p.mat_id.size(), n, false);
  const std::vector<int> &mat = p.mat_id;
#else
  check_size(path, sc::field::material_ids.name, p.mat_id.size(), n, true);
  const std::vector<int> mat = p.mat_id.empty() ? std::vector<int>(n, 0) : p.mat_id;
#endif

  /* Snapshots are written by SWIFT's top-level cells (/Cells); initial
   * conditions keep their order. */
  CellLayout layout;
  if (!ic_names) layout = cell_layout(p, h, params);

  QuietHdf5 quiet;
  const std::string tmp = path + ".tmp." + std::to_string(long(getpid()));
  const Writer w(path, tmp, ic_names);
  UnfinishedFile unfinished(tmp);
  try {
    write_file(w, tmp, p, h, internal, params, mat, ic_names ? nullptr : &layout);
  } catch (const std::bad_alloc &) {
    std::remove(tmp.c_str());
    throw Error(EOS_ENOMEM, path + ": not enough memory to write the snapshot");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  const int renamed = std::rename(tmp.c_str(), path.c_str());
  if (renamed == 0) unfinished.done();
  if (renamed != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw Error(EOS_EFILE, path + ": cannot write the snapshot: cannot rename " + tmp +
                               " to it (" + std::strerror(e) + ")");
  }
}

}  // namespace

void write_snapshot(const std::string &path, const ParticleSet &p, const SimHeader &h,
                    const UnitSystem &internal, const Parameters &params) {
  write(path, p, h, internal, params, false);
}

void write_initial_conditions(const std::string &path, const ParticleSet &p, const SimHeader &h,
                              const UnitSystem &internal, const Parameters &params) {
  write(path, p, h, internal, params, true);
}

}  // namespace eoskit::io
