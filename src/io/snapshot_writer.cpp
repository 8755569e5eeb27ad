/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: SWIFT-style HDF5 snapshots (see snapshot_writer.hpp). */
#include "io/snapshot_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <utility>
#include <vector>

#include <hdf5.h>
#include <unistd.h>

#include "eos/error.hpp"
#include "eoskit_config.h"
#include "io/hdf5_schema.hpp"
#include "io/hdf5_util.hpp"

namespace eoskit::io {

namespace {

namespace sc = schema;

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

  /* A particle dataset and its SWIFT unit attributes, under the snapshot
   * name or (ic_names_) SWIFT's initial-conditions spelling. */
  void field(hid_t gas, const sc::Field &f, hid_t file_type, hid_t mem_type, const void *data,
             size_t n, const UnitSystem &internal) const {
    const char *name = ic_names_ && f.alt_name ? f.alt_name : f.name;
    const hsize_t dims[2] = {hsize_t(n), hsize_t(f.columns)};
    Handle space(H5Screate_simple(f.columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    if (!space.ok()) fail(std::string("cannot create the dataspace of ") + name);
    Handle ds(H5Dcreate2(gas, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    if (!ds.ok()) fail(std::string("cannot create dataset ") + name);
    if (n > 0)
      check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
            std::string("cannot write dataset ") + name);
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

void write_file(const Writer &w, const std::string &tmp, const ParticleSet &p,
                const SimHeader &h, const UnitSystem &internal, const Parameters &params,
                const std::vector<int> &mat) {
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
  }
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
  }
  {
    const Handle g = w.group(file.get(), sc::group::gas);
    w.real_field(g.get(), sc::field::coordinates, p.x.empty() ? nullptr : p.x[0].data(), n,
                 internal);
    w.real_field(g.get(), sc::field::velocities, p.v.empty() ? nullptr : p.v[0].data(), n,
                 internal);
    w.real_field(g.get(), sc::field::masses, p.m.data(), n, internal);
    w.real_field(g.get(), sc::field::smoothing_lengths, p.h.data(), n, internal);
    w.real_field(g.get(), sc::field::internal_energies, p.u.data(), n, internal);
    w.field(g.get(), sc::field::particle_ids, H5T_STD_I64LE, H5T_NATIVE_LLONG, p.id.data(), n,
            internal);
    w.field(g.get(), sc::field::material_ids, H5T_STD_I32LE, H5T_NATIVE_INT, mat.data(), n,
            internal);
    if (!p.rho.empty()) w.real_field(g.get(), sc::field::densities, p.rho.data(), n, internal);
    if (!p.P.empty()) w.real_field(g.get(), sc::field::pressures, p.P.data(), n, internal);
    if (!p.s.empty()) w.real_field(g.get(), sc::field::entropies, p.s.data(), n, internal);
    if (!p.T.empty()) w.real_field(g.get(), sc::field::temperatures, p.T.data(), n, internal);
    if (!p.phi.empty()) w.real_field(g.get(), sc::field::potentials, p.phi.data(), n, internal);
    if (!p.table_flags.empty())
      w.field(g.get(), sc::field::out_of_table_flags, H5T_STD_I32LE, H5T_NATIVE_INT,
              p.table_flags.data(), n, internal);
  }
  {
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    if (!gcpl.ok() || H5Pset_attr_phase_change(gcpl.get(), 0, 0) < 0)
      w.fail(std::string("cannot set the attribute storage of /") + sc::group::parameters);
    const Handle g = w.group(file.get(), sc::group::parameters, gcpl.get());
    for (const auto &kv : params.entries()) w.attr_s(g.get(), kv.first.c_str(), kv.second);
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

  QuietHdf5 quiet;
  const std::string tmp = path + ".tmp." + std::to_string(long(getpid()));
  const Writer w(path, tmp, ic_names);
  UnfinishedFile unfinished(tmp);
  try {
    write_file(w, tmp, p, h, internal, params, mat);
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
