/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: reader of SWIFT-format HDF5 initial conditions (see ic_reader.hpp). */
#include "io/ic_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <numeric>
#include <string>
#include <algorithm>
#include <utility>
#include <vector>

#include <hdf5.h>

#include "eos/error.hpp"
#include "eoskit_config.h"
#include "io/hdf5_schema.hpp"
#include "io/hdf5_util.hpp"
#if defined(EOS_PLANETARY)
#include "equation_of_state/planetary/registry.hpp"
#endif

namespace eoskit::io {

namespace {

namespace sc = schema;

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string number(long long v) { return std::to_string(v); }

std::string type_class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "floating-point";
    case H5T_STRING: return "string";
    case H5T_BITFIELD: return "bitfield";
    case H5T_OPAQUE: return "opaque";
    case H5T_COMPOUND: return "compound";
    case H5T_REFERENCE: return "reference";
    case H5T_ENUM: return "enum";
    case H5T_VLEN: return "variable-length";
    case H5T_ARRAY: return "array";
    default: return "unknown";
  }
}

bool numeric(H5T_class_t c) { return c == H5T_INTEGER || c == H5T_FLOAT; }

class Reader {
 public:
  Reader(const std::string &path, const UnitSystem &internal, bool require_material_ids)
      : path_(path), internal_(internal), require_mat_(require_material_ids) {}

  ParticleSet read(SimHeader &header);

 private:
  [[noreturn]] void fail(int status, const std::string &what) const {
    throw Error(status, path_ + ": " + what);
  }

  bool link_exists(hid_t loc, const std::string &where, const char *name) const {
    const htri_t e = H5Lexists(loc, name, H5P_DEFAULT);
    if (e < 0) fail(EOS_EPARSE, "cannot look up " + where + hdf5_reason());
    return e > 0;
  }
  Handle open_group(const char *name, bool required) const;
  bool attr_present(hid_t obj, const std::string &objpath, const char *name) const;
  std::vector<double> attr_numbers(hid_t obj, const std::string &objpath,
                                   const char *name) const;
  double attr_scalar(hid_t obj, const std::string &objpath, const char *name) const;

  void read_header(SimHeader &header);
  void read_units();
  double factor(const sc::UnitExponents &e) const;

  /* Opens the field's dataset (either spelling); `name` gets the one used.
   * read_reals and read_integers leave it in name_ for the value checks. */
  Handle open_field(hid_t gas, const sc::Field &f, bool required, std::string &name) const;
  std::vector<double> read_reals(hid_t gas, const sc::Field &f, bool required, bool &found);
  std::vector<long long> read_integers(hid_t gas, const sc::Field &f, bool required,
                                       bool &found);
  void check_dataset(const Handle &ds, const std::string &where, int columns) const;
  void same_field(hid_t gas, const sc::Field &f) const;

  /* Particle-wise checks. */
  template <class Bad, class Show>
  void check_all(const std::string &where, const char *what, Bad bad, Show show) const;
  void check_ids() const;

  std::string where(const std::string &dataset) const {
    return std::string("/") + sc::group::gas + "/" + dataset;
  }

  std::string path_;
  UnitSystem internal_;
  bool require_mat_;
  Handle file_;
  size_t n_ = 0;
  bool file_units_ = false;
  std::array<double, 5> units_cgs_{};  /* the file's U_M, U_L, U_t, U_I, U_T */
  ParticleSet p_;
  std::string name_;  /* the spelling of the dataset read last */
};

Handle Reader::open_group(const char *name, bool required) const {
  const std::string where = std::string("/") + name;
  if (!link_exists(file_.get(), where, name)) {
    if (required) fail(EOS_EPARSE, "missing group " + where);
    return Handle();
  }
  Handle g(H5Gopen2(file_.get(), name, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(EOS_EPARSE, where + " is not a readable group" + hdf5_reason());
  return g;
}

/* Whether obj has the attribute `name`, found by opening it: absent when
 * the innermost HDF5 error is H5E_NOTFOUND, any other failure (a damaged
 * message) is an error.  Neither H5Aexists nor H5Aiterate2: on corrupt files
 * (fuzz/findings/) HDF5 1.10 over-reads in the first and dereferences NULL
 * at H5Fclose after the second fails; H5Aopen by name does neither. */
bool Reader::attr_present(hid_t obj, const std::string &objpath, const char *name) const {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a >= 0) {
    H5Aclose(a);
    return true;
  }
  hid_t innermost = -1;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t *e, void *data) -> herr_t {
        *static_cast<hid_t *>(data) = e->min_num;
        return 0;
      },
      &innermost);
  if (innermost == H5E_NOTFOUND) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  fail(EOS_EPARSE, "cannot look up attribute " + objpath + "/" + name + hdf5_reason());
}

std::vector<double> Reader::attr_numbers(hid_t obj, const std::string &objpath,
                                         const char *name) const {
  const std::string where = objpath + "/" + name;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) fail(EOS_EPARSE, "cannot open attribute " + where + hdf5_reason());
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (!type.ok()) fail(EOS_EPARSE, "cannot read the type of attribute " + where + hdf5_reason());
  const H5T_class_t c = H5Tget_class(type.get());
  if (!numeric(c))
    fail(EOS_EPARSE, "attribute " + where + " holds " + type_class_name(c) +
                         " data (expected numbers)");
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (!space.ok()) fail(EOS_EPARSE, "cannot read the shape of attribute " + where + hdf5_reason());
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count <= 0) fail(EOS_EPARSE, "attribute " + where + " holds no value");
  if (count > 1024)
    fail(EOS_EPARSE, "attribute " + where + " holds " + std::to_string(count) +
                         " values (expected at most 7)");
  std::vector<double> v(static_cast<size_t>(count));
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()) < 0)
    fail(EOS_EPARSE, "cannot read attribute " + where + hdf5_reason());
  return v;
}

double Reader::attr_scalar(hid_t obj, const std::string &objpath, const char *name) const {
  const auto v = attr_numbers(obj, objpath, name);
  if (v.size() != 1)
    fail(EOS_EPARSE, "attribute " + objpath + "/" + name + " holds " +
                         std::to_string(v.size()) + " values (expected 1)");
  return v[0];
}

void Reader::read_header(SimHeader &header) {
  const Handle g = open_group(sc::group::header, true);
  const std::string hp = std::string("/") + sc::group::header;
  auto has = [&](const char *name) { return attr_present(g.get(), hp, name); };
  auto require = [&](const char *name) {
    if (!has(name)) fail(EOS_EPARSE, "missing attribute " + hp + "/" + name);
  };
  auto integral = [&](const char *name, double v) {
    if (!(std::isfinite(v) && v == std::floor(v) && v >= 0. && v < 9007199254740992.))
      fail(EOS_EPARSE, "attribute " + hp + "/" + name + " = " + number(v) +
                           " (expected a non-negative integer)");
    return static_cast<long long>(v);
  };

  if (has(sc::header::num_files_per_snapshot)) {
    const double f = attr_scalar(g.get(), hp, sc::header::num_files_per_snapshot);
    if (f != 1.)
      fail(EOS_EINVAL, hp + "/" + sc::header::num_files_per_snapshot + " = " + number(f) +
                           ": initial conditions split over several files are not supported "
                           "(expected 1)");
  }

  /* Particle numbers: gas only. */
  require(sc::header::num_part_total);
  const auto total = attr_numbers(g.get(), hp, sc::header::num_part_total);
  std::vector<double> high(total.size(), 0.);
  if (has(sc::header::num_part_high_word))
    high = attr_numbers(g.get(), hp, sc::header::num_part_high_word);
  auto check_types = [&](const char *name, size_t size) {
    if (size != size_t(sc::header::num_types_gadget) &&
        size != size_t(sc::header::num_types_written))
      fail(EOS_EPARSE, "attribute " + hp + "/" + name + " has " + std::to_string(size) +
                           " entries (expected " + std::to_string(sc::header::num_types_gadget) +
                           " or " + std::to_string(sc::header::num_types_written) +
                           ", one per particle type)");
  };
  check_types(sc::header::num_part_total, total.size());
  check_types(sc::header::num_part_high_word, high.size());
  for (size_t t = 0; t < std::max(total.size(), high.size()); ++t) {
    const long long lo = t < total.size() ? integral(sc::header::num_part_total, total[t]) : 0;
    const long long hi =
        t < high.size() ? integral(sc::header::num_part_high_word, high[t]) : 0;
    if (lo >= (1LL << 32) || hi >= (1LL << 20))
      fail(EOS_EPARSE, hp + ": particle number of type " + std::to_string(t) + " (" +
                           sc::header::num_part_total + " " + number(lo) + ", " +
                           sc::header::num_part_high_word + " " + number(hi) +
                           ") is out of range");
    const long long count = lo + (hi << 32);
    if (t == 0)
      n_ = static_cast<size_t>(count);
    else if (count != 0)
      fail(EOS_EINVAL, hp + "/" + sc::header::num_part_total + ": the file has " +
                           number(count) + " particles of type " + std::to_string(t) +
                           " (" + sc::group::type_prefix + std::to_string(t) +
                           "); eoskit runs gas (" + sc::group::gas + ") only (expected 0)");
  }

  /* Entropies instead of internal energies. */
  header.entropy_ics = false;
  if (has(sc::header::flag_entropy_ics)) {
    const auto flag = attr_numbers(g.get(), hp, sc::header::flag_entropy_ics);
    if (flag[0] != 0.) {
      fail(EOS_EINVAL, hp + "/" + sc::header::flag_entropy_ics + " = " + number(flag[0]) +
                           ": the " + sc::field::internal_energies.alt_name +
                           " field holds entropies, which eoskit does not convert; write "
                           "specific internal energies and set " +
                           sc::header::flag_entropy_ics + " to 0");
    }
  }

  header.dimension = EOSKIT_HYDRO_DIMENSION;
  if (has(sc::header::dimension)) {
    const double d = attr_scalar(g.get(), hp, sc::header::dimension);
    if (d != double(EOSKIT_HYDRO_DIMENSION))
      fail(EOS_EINVAL, hp + "/" + sc::header::dimension + " = " + number(d) +
                           ": eoskit was configured for " +
                           std::to_string(EOSKIT_HYDRO_DIMENSION) +
                           " dimensions (--with-hydro-dimension)");
  }

  require(sc::header::box_size);
  const auto box = attr_numbers(g.get(), hp, sc::header::box_size);
  if (box.size() != 1 && box.size() != 3)
    fail(EOS_EPARSE, "attribute " + hp + "/" + sc::header::box_size + " has " +
                         std::to_string(box.size()) + " entries (expected 1 or 3)");
  /* 0 means no box (WoMa writes [0, 0, 0] for a planet centred on the
   * origin): fine for an open run, refused by the driver for a periodic one. */
  for (int k = 0; k < 3; ++k) {
    const double b = box.size() == 1 ? box[0] : box[k];
    if (!std::isfinite(b) || b < 0.)
      fail(EOS_EINVAL, hp + "/" + sc::header::box_size + "[" + std::to_string(k) +
                           "] = " + number(b) + " (expected a finite length >= 0, 0 for none)");
    header.box[k] = b;
  }

  header.time = 0.;
  if (has(sc::header::time)) {
    header.time = attr_scalar(g.get(), hp, sc::header::time);
    if (!std::isfinite(header.time))
      fail(EOS_EINVAL, hp + "/" + sc::header::time + " = " + number(header.time) +
                           " (expected a finite time)");
  }
  header.periodic = false;
  if (has(sc::header::periodic))
    header.periodic = attr_scalar(g.get(), hp, sc::header::periodic) != 0.;
}

void Reader::read_units() {
  const Handle g = open_group(sc::group::units, false);
  if (!g.ok()) return;
  const std::string up = std::string("/") + sc::group::units;
  for (size_t k = 0; k < sc::units::all.size(); ++k) {
    const char *name = sc::units::all[k];
    if (!attr_present(g.get(), up, name))
      fail(EOS_EPARSE, "missing attribute " + up + "/" + name +
                           " (a /Units group must give all five base units in cgs)");
    const double v = attr_scalar(g.get(), up, name);
    if (!(std::isfinite(v) && v > 0.))
      fail(EOS_EINVAL, up + "/" + name + " = " + number(v) +
                           " (expected a positive number of cgs units)");
    units_cgs_[k] = v;
  }
  file_units_ = true;
}

/* value_internal = factor * value_file. */
double Reader::factor(const sc::UnitExponents &e) const {
  if (!file_units_) return 1.;
  const eos_unit_system &b = internal_.base();
  const double internal[5] = {b.UnitMass_in_cgs, b.UnitLength_in_cgs,
                              b.UnitLength_in_cgs / b.UnitVelocity_in_cgs,
                              b.UnitCurrent_in_cgs, b.UnitTemp_in_cgs};
  double r = 1.;
  for (int k = 0; k < 5; ++k)
    if (e[k] != 0.) r *= std::pow(units_cgs_[k] / internal[k], e[k]);
  return r;
}

Handle Reader::open_field(hid_t gas, const sc::Field &f, bool required,
                          std::string &name) const {
  const bool main = link_exists(gas, where(f.name), f.name);
  const bool alt = f.alt_name && link_exists(gas, where(f.alt_name), f.alt_name);
  if (main && alt) same_field(gas, f);
  if (!main && !alt) {
    if (required)
      fail(EOS_EPARSE, "missing dataset " + where(f.name) +
                           (f.alt_name ? std::string(" (or ") + f.alt_name + ")" : ""));
    return Handle();
  }
  name = main ? f.name : f.alt_name;
  Handle ds(H5Dopen2(gas, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) fail(EOS_EPARSE, where(name) + " is not a readable dataset" + hdf5_reason());
  return ds;
}

/* Both spellings of a field (WoMa writes SmoothingLength as a hard link to
 * SmoothingLengths, ...): accepted when they are one object or hold the same
 * values, refused naming the first difference otherwise. */
void Reader::same_field(hid_t gas, const sc::Field &f) const {
  const std::string a = where(f.name), b = where(f.alt_name);
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t ia, ib;
  if (H5Oget_info_by_name3(gas, f.name, &ia, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
      H5Oget_info_by_name3(gas, f.alt_name, &ib, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    fail(EOS_EPARSE, "cannot look up " + a + " and " + b + hdf5_reason());
  int cmp = 1;
  if (ia.fileno == ib.fileno && H5Otoken_cmp(gas, &ia.token, &ib.token, &cmp) >= 0 && cmp == 0)
    return;
#else
  H5O_info_t ia, ib;
  if (H5Oget_info_by_name2(gas, f.name, &ia, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
      H5Oget_info_by_name2(gas, f.alt_name, &ib, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    fail(EOS_EPARSE, "cannot look up " + a + " and " + b + hdf5_reason());
  if (ia.fileno == ib.fileno && ia.addr == ib.addr) return;
#endif
  auto values = [&](const char *name, const std::string &w) {
    Handle ds(H5Dopen2(gas, name, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail(EOS_EPARSE, w + " is not a readable dataset" + hdf5_reason());
    check_dataset(ds, w, f.columns);
    std::vector<double> v(n_ * size_t(f.columns));
    if (!v.empty() &&
        H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail(EOS_EPARSE, "cannot read " + w + hdf5_reason());
    return v;
  };
  const std::vector<double> va = values(f.name, a), vb = values(f.alt_name, b);
  for (size_t k = 0; k < va.size(); ++k)
    if (!(va[k] == vb[k] || (std::isnan(va[k]) && std::isnan(vb[k]))))
      fail(EOS_EPARSE, "both " + a + " and " + b + " are present and differ: particle index " +
                           std::to_string(k / size_t(f.columns)) + " has " + number(va[k]) +
                           " and " + number(vb[k]) + " (expected one of them, or equal data)");
}

void Reader::check_dataset(const Handle &ds, const std::string &w, int columns) const {
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  if (!type.ok()) fail(EOS_EPARSE, "cannot read the type of " + w + hdf5_reason());
  const H5T_class_t c = H5Tget_class(type.get());
  if (!numeric(c))
    fail(EOS_EPARSE, w + " holds " + type_class_name(c) +
                         " data (expected integer or floating-point numbers)");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  if (!space.ok()) fail(EOS_EPARSE, "cannot read the shape of " + w + hdf5_reason());
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(EOS_EPARSE, "cannot read the shape of " + w + hdf5_reason());
  hsize_t dims[H5S_MAX_RANK] = {};
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    fail(EOS_EPARSE, "cannot read the shape of " + w + hdf5_reason());
  bool good;
  if (columns == 1)
    good = (rank == 1 && dims[0] == n_) || (rank == 2 && dims[0] == n_ && dims[1] == 1);
  else
    good = rank == 2 && dims[0] == n_ && dims[1] == hsize_t(columns);
  if (!good) {
    std::string got = "(";
    for (int k = 0; k < rank; ++k) got += (k ? ", " : "") + std::to_string(dims[k]);
    got += rank == 1 ? ",)" : ")";
    const std::string n = std::to_string(n_);
    const std::string expected =
        columns == 1 ? "(" + n + ",) or (" + n + ", 1)"
                     : "(" + n + ", " + std::to_string(columns) + ")";
    fail(EOS_EPARSE, w + " has shape " + got + ", expected " + expected + " (" + n +
                         " gas particles in /" + sc::group::header + "/" +
                         sc::header::num_part_total + ")");
  }
}

std::vector<double> Reader::read_reals(hid_t gas, const sc::Field &f, bool required,
                                       bool &found) {
  std::string &name = name_;
  const Handle ds = open_field(gas, f, required, name);
  found = ds.ok();
  if (!found) return {};
  check_dataset(ds, where(name), f.columns);
  std::vector<double> v(n_ * size_t(f.columns));
  if (n_ > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        v.data()) < 0)
    fail(EOS_EPARSE, "cannot read " + where(name) + hdf5_reason());
  const double k = factor(f.units);
  if (k != 1.)
    for (auto &x : v) x *= k;
  return v;
}

std::vector<long long> Reader::read_integers(hid_t gas, const sc::Field &f, bool required,
                                             bool &found) {
  std::string &name = name_;
  const Handle ds = open_field(gas, f, required, name);
  found = ds.ok();
  if (!found) return {};
  const std::string w = where(name);
  check_dataset(ds, w, f.columns);
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  std::vector<long long> v(n_);
  if (n_ == 0) return v;
  if (type.ok() && H5Tget_class(type.get()) == H5T_FLOAT) {
    /* Integers stored as floats: accepted when every value is an integer. */
    std::vector<double> d(n_);
    if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.data()) < 0)
      fail(EOS_EPARSE, "cannot read " + w + hdf5_reason());
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < n_; ++i) {
      if (std::isfinite(d[i]) && d[i] == std::floor(d[i]) && std::fabs(d[i]) < 9.2e18) {
        v[i] = static_cast<long long>(d[i]);
      } else if (bad++ == 0) {
        first = i;
      }
    }
    if (bad)
      fail(EOS_EPARSE, w + ": " + std::to_string(bad) + " of " + std::to_string(n_) +
                           " values are not integers; the first is particle index " +
                           std::to_string(first) + ": " + number(d[first]));
    return v;
  }
  if (H5Dread(ds.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(EOS_EPARSE, "cannot read " + w + hdf5_reason());
  return v;
}

template <class Bad, class Show>
void Reader::check_all(const std::string &w, const char *what, Bad bad, Show show) const {
  size_t count = 0, first = 0;
  for (size_t i = 0; i < n_; ++i)
    if (bad(i) && count++ == 0) first = i;
  if (count)
    fail(EOS_EINVAL, w + ": " + std::to_string(count) + " of " + std::to_string(n_) +
                         " particles have " + what + "; the first is particle index " +
                         std::to_string(first) + " (ParticleID " +
                         std::to_string(p_.id[first]) + "): " + show(first));
}

void Reader::check_ids() const {
  std::vector<size_t> order(n_);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return p_.id[a] < p_.id[b]; });
  size_t dups = 0, first_a = 0, first_b = 0;
  for (size_t k = 1; k < n_; ++k)
    if (p_.id[order[k]] == p_.id[order[k - 1]]) {
      if (dups == 0) {
        first_a = order[k - 1];
        first_b = order[k];
      }
      ++dups;
    }
  if (dups)
    fail(EOS_EINVAL, where(name_) + ": ParticleID " +
                         std::to_string(p_.id[first_a]) + " is carried by particle indices " +
                         std::to_string(first_a) + " and " + std::to_string(first_b) + " (" +
                         std::to_string(dups) +
                         " particles repeat an earlier ID; expected unique IDs)");
}

bool material_known(long long id) {
#if defined(EOS_PLANETARY)
  return id >= -2147483647LL && id <= 2147483647LL &&
         planetary::find_material(int(id)) != nullptr;
#else
  return id == 0;
#endif
}

ParticleSet Reader::read(SimHeader &header) {
  if (!std::ifstream(path_))
    fail(EOS_EFILE, std::string("cannot open the initial conditions (") + std::strerror(errno) +
                        ")");
  const htri_t is = H5Fis_hdf5(path_.c_str());
  if (is <= 0)
    fail(EOS_EFILE, "not an HDF5 file (expected SWIFT-format initial conditions)" +
                        hdf5_reason());
  file_ = Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_.ok())
    fail(EOS_EFILE, "cannot open the HDF5 file (corrupt or truncated?)" + hdf5_reason());

  read_header(header);
  read_units();
  if (file_units_) {
    header.time *= factor(sc::header::time_units);
    const double kl = factor(sc::header::box_size_units);
    for (auto &b : header.box) b *= kl;
  }

  const Handle gas = open_group(sc::group::gas, true);
  bool found = false;

  /* IDs first: the other checks name the particle by index and ID. */
  p_.id = read_integers(gas.get(), sc::field::particle_ids, true, found);
  check_ids();

  auto to_vec3 = [&](const std::vector<double> &flat) {
    std::vector<std::array<double, 3>> out(n_);
    for (size_t i = 0; i < n_; ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    return out;
  };
  auto show3 = [](const std::vector<std::array<double, 3>> &a) {
    return [&a](size_t i) {
      return "(" + number(a[i][0]) + ", " + number(a[i][1]) + ", " + number(a[i][2]) + ")";
    };
  };
  auto finite3 = [](const std::vector<std::array<double, 3>> &a) {
    return [&a](size_t i) {
      return !(std::isfinite(a[i][0]) && std::isfinite(a[i][1]) && std::isfinite(a[i][2]));
    };
  };
  auto show1 = [](const std::vector<double> &a) { return [&a](size_t i) { return number(a[i]); }; };
  auto positive = [](const std::vector<double> &a) {
    return [&a](size_t i) { return !(std::isfinite(a[i]) && a[i] > 0.); };
  };

  p_.x = to_vec3(read_reals(gas.get(), sc::field::coordinates, true, found));
  check_all(where(name_), "a non-finite coordinate", finite3(p_.x),
            show3(p_.x));
  p_.v = to_vec3(read_reals(gas.get(), sc::field::velocities, true, found));
  check_all(where(name_), "a non-finite velocity", finite3(p_.v),
            show3(p_.v));
  p_.m = read_reals(gas.get(), sc::field::masses, true, found);
  check_all(where(name_), "a non-positive or non-finite mass",
            positive(p_.m), show1(p_.m));
  p_.h = read_reals(gas.get(), sc::field::smoothing_lengths, true, found);
  check_all(where(name_),
            "a non-positive or non-finite smoothing length", positive(p_.h), show1(p_.h));
  p_.u = read_reals(gas.get(), sc::field::internal_energies, true, found);
  check_all(where(name_),
            "a negative or non-finite internal energy",
            [&](size_t i) { return !(std::isfinite(p_.u[i]) && p_.u[i] >= 0.); }, show1(p_.u));
  p_.rho = read_reals(gas.get(), sc::field::densities, false, found);
  if (found)
    check_all(where(name_), "a non-positive or non-finite density",
              positive(p_.rho), show1(p_.rho));

  const auto mat = read_integers(gas.get(), sc::field::material_ids, require_mat_, found);
  p_.mat_id.assign(n_, 0);
  if (found) {
    /* Unknown IDs: each with its number of particles and first index. */
    std::map<long long, std::pair<size_t, size_t>> unknown;
    for (size_t i = 0; i < n_; ++i)
      if (!material_known(mat[i])) {
        auto it = unknown.find(mat[i]);
        if (it == unknown.end())
          unknown.emplace(mat[i], std::make_pair(size_t(1), i));
        else
          ++it->second.first;
      } else {
        p_.mat_id[i] = int(mat[i]);
      }
    if (!unknown.empty()) {
      std::string list;
      for (const auto &u : unknown)
        list += (list.empty() ? "" : "; ") + std::to_string(u.first) + " (" +
                std::to_string(u.second.first) + " particles, the first is particle index " +
                std::to_string(u.second.second) + ", ParticleID " +
                std::to_string(p_.id[u.second.second]) + ")";
#if defined(EOS_PLANETARY)
      const char *known = "one of the planetary registry (materials.def)";
#else
      const char *known = "0 (this build's equation of state, " EOSKIT_EOS_NAME
                          ", has material 0 only)";
#endif
      fail(EOS_EMATERIAL, where(name_) + ": unknown MaterialIDs " +
                              list + " (expected " + known + ")");
    }
  }
  return std::move(p_);
}

}  // namespace

ParticleSet read_initial_conditions(const std::string &path, const UnitSystem &internal,
                                    SimHeader &header, bool require_material_ids) {
  QuietHdf5 quiet;
  SimHeader h;
  try {
    Reader r(path, internal, require_material_ids);
    ParticleSet p = r.read(h);
    header = h;
    return p;
  } catch (const std::bad_alloc &) {
    throw Error(EOS_ENOMEM, path + ": not enough memory to read the initial conditions");
  }
}

}  // namespace eoskit::io
