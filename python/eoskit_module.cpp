/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the Python extension module eoskit._eoskit (pybind11).
 *
 * A thin layer over the C API: eoskit/__init__.py broadcasts the arguments
 * and converts them to contiguous float32 / int32 arrays; _eval() checks the
 * MaterialIDs, releases the GIL and runs the function over the arrays on
 * several threads, through the planetary batch API where the function has a
 * batch form, else the scalar C function (the same bits: batch.h).  Failures
 * raise eoskit.Error carrying eoskit's message and status code. */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <thread>
#include <vector>

#include "eos.h"
#include "eos/error.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
#include "eoskit_config.h"
#include "py_shared.hpp"

namespace py = pybind11;

namespace eoskit::python {
std::shared_mutex state_mutex;
}

namespace {

using eoskit::python::state_mutex;
int num_threads = 0; /* 0: std::thread::hardware_concurrency() */
/* Fewest states a thread is given (smaller arrays run on fewer threads). */
constexpr size_t kMinPerThread = 32768;
PyObject *error_type = nullptr;

/* eoskit.Error(message) with .status (eos_errno.h) and .reason (eos_strerror). */
struct StatusError {
  int status;
  std::string message;
};

[[noreturn]] void fail(int status, const std::string &message) {
  throw StatusError{status, message};
}

/* The last error of the C API in this thread, as eoskit.Error. */
[[noreturn]] void fail_last(int status) {
  const char *m = eos_last_error_message();
  fail(status, m && *m ? m : eos_strerror(status));
}

bool material_loaded(int id) {
#if defined(EOS_PLANETARY)
  return eos_planetary_material(id) != &eoskit_eos.material[0];
#else
  return id == 0;
#endif
}

std::string loaded_list() {
  std::string s;
  for (const auto &m : eoskit::module::materials())
    if (m.loaded) s += (s.empty() ? "" : ", ") + std::to_string(m.id);
  return s.empty() ? "none" : s;
}

/* The registry's IDs (to tell an unknown ID from one not loaded). */
bool material_known(int id) {
  for (const auto &m : eoskit::module::materials())
    if (m.id == id) return true;
  return false;
}

void init(py::object params, py::object tables, py::object materials, py::object cache,
          bool verbose) {
  std::string p, t, c;
  std::vector<int> ids;
  eos_init_options o{};
  if (!params.is_none()) o.parameter_file = (p = py::str(params)).c_str();
  if (!tables.is_none()) o.table_directory = (t = py::str(tables)).c_str();
  if (!cache.is_none()) o.cache_directory = (c = py::str(cache)).c_str();
  if (!materials.is_none()) {
    for (py::handle h : materials) ids.push_back(h.cast<int>());
    o.material_ids = ids.data();
    o.num_material_ids = ids.size();
  }
  o.verbose = verbose;
  int status;
  {
    py::gil_scoped_release nogil;
    std::unique_lock<std::shared_mutex> lock(state_mutex);
    if (eos_is_initialised()) eos_clean();
    status = eos_init_with_options(&o);
  }
  if (status != EOS_SUCCESS) fail_last(status);
}

void clean() {
  py::gil_scoped_release nogil;
  std::unique_lock<std::shared_mutex> lock(state_mutex);
  eos_clean();
}

/* eos_print() as a string. */
std::string print_text() {
  char *buf = nullptr;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) fail(EOS_ENOMEM, "eoskit.info(): cannot open a memory stream");
  {
    std::shared_lock<std::shared_mutex> lock(state_mutex);
    eos_print(f);
  }
  std::fclose(f);
  std::string s(buf, len);
  std::free(buf);
  return s;
}

py::dict info() {
  py::dict d;
  d["version"] = EOSKIT_VERSION;
  d["equation_of_state"] = EOSKIT_EOS_NAME;
  d["adiabatic_index"] = EOSKIT_GAMMA_NAME;
  d["hydro_dimension"] = EOSKIT_HYDRO_DIMENSION;
  d["initialised"] = bool(eos_is_initialised());
  const struct eos_unit_system *u = eos_internal_units();
  py::dict units;
  units["UnitMass_in_cgs"] = u->UnitMass_in_cgs;
  units["UnitLength_in_cgs"] = u->UnitLength_in_cgs;
  units["UnitVelocity_in_cgs"] = u->UnitVelocity_in_cgs;
  units["UnitCurrent_in_cgs"] = u->UnitCurrent_in_cgs;
  units["UnitTemp_in_cgs"] = u->UnitTemp_in_cgs;
  d["units"] = units;
  d["text"] = print_text();
  return d;
}

py::list materials() {
  py::list out;
  std::shared_lock<std::shared_mutex> lock(state_mutex);
  for (const auto &m : eoskit::module::materials())
    out.append(py::make_tuple(m.id, m.name, m.family, m.source, m.loaded, m.rho_ref_si,
                              m.u_ref_si));
  return out;
}

/* describe(id).domain (internal units): the reference state, the range of
 * random states and round trips, the table's own range and the inverses'
 * clamp ranges where the material has them (None otherwise). */
py::dict material_domain(int id) {
  std::shared_lock<std::shared_mutex> lock(state_mutex);
  if (!eos_is_initialised())
    fail(EOS_ESTATE, "eoskit.material_domain: the equation of state is not initialised "
                     "(call eoskit.init() first)");
  const eoskit::MaterialDomain d = eoskit::module::describe(id).domain;
  auto range = [](bool has, double lo, double hi) -> py::object {
    return has ? py::object(py::make_tuple(lo, hi)) : py::object(py::none());
  };
  py::dict o;
  o["rho_ref"] = d.rho_ref;
  o["u_ref"] = d.u_ref;
  o["rho"] = py::make_tuple(d.rho_lo, d.rho_hi);
  o["u"] = py::make_tuple(d.u_lo, d.u_hi);
  o["table_rho"] = range(d.has_rho_table, d.trho_lo, d.trho_hi);
  o["table_u"] = range(d.has_u_table, d.tu_lo, d.tu_hi);
  o["clamp_rho"] = range(d.has_rho_clamp, d.crho_lo, d.crho_hi);
  o["clamp_u"] = range(d.has_u_clamp, d.cu_lo, d.cu_hi);
  return o;
}

const char *inputs_name(eoskit::Inputs in) {
  switch (in) {
    case eoskit::Inputs::rho_u: return "rho_u";
    case eoskit::Inputs::rho_entropy: return "rho_entropy";
    case eoskit::Inputs::rho_P: return "rho_P";
    case eoskit::Inputs::rho_T: return "rho_T";
    case eoskit::Inputs::P_T: return "P_T";
    case eoskit::Inputs::P_u: return "P_u";
  }
  return "?";
}

/* (SWIFT name, label, inputs) of every entry of eoskit::functions. */
py::list functions() {
  py::list out;
  for (const auto &f : eoskit::functions)
    out.append(py::make_tuple(f.name, f.label, inputs_name(f.inputs)));
  return out;
}

constexpr size_t kNumFunctions = sizeof eoskit::functions / sizeof eoskit::functions[0];

#if defined(EOS_PLANETARY)
/* The batch forms, by SWIFT name. */
struct Batch {
  const char *name;
  void (*mixed)(size_t, const float *, const float *, const int *, float *);
  void (*block)(size_t, const float *, const float *, int, float *);
};
/* The batch kernels are header-inline, so they take this file's flags:
 * on x86-64 each entry point is also built for x86-64-v4 (AVX-512) and
 * x86-64-v3 (AVX2, FMA), the CPU choosing at load time, so that they
 * vectorise 16 or 8 floats wide whatever -march the module is built with. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define EOSKIT_PY_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define EOSKIT_PY_CLONES
#endif
#define EOSKIT_PY_BATCH_FN_(function, unused)                                               \
  EOSKIT_PY_CLONES void py_batch_##function(size_t n, const float *a, const float *b,      \
                                            const int *m, float *o) {                      \
    eos_batch_##function(n, a, b, m, o);                                                    \
  }                                                                                         \
  EOSKIT_PY_CLONES void py_batch_##function##_block(size_t n, const float *a, const float *b, \
                                                   int m, float *o) {                      \
    eos_batch_##function##_block(n, a, b, (enum eos_planetary_material_id)m, o);            \
  }
EOS_BATCH_FUNCTIONS(EOSKIT_PY_BATCH_FN_, ~)
#undef EOSKIT_PY_BATCH_FN_
#define EOSKIT_PY_BATCH_(function, unused) \
  {"gas_" #function, py_batch_##function, py_batch_##function##_block},
const Batch batches[] = {EOS_BATCH_FUNCTIONS(EOSKIT_PY_BATCH_, ~)};
#undef EOSKIT_PY_BATCH_

const Batch *batch_of(const char *name) {
  for (const auto &b : batches)
    if (std::string(b.name) == name) return &b;
  return nullptr;
}
#endif

using FArray = py::array_t<float, py::array::c_style>;
using IArray = py::array_t<int, py::array::c_style>;

/* out[i] = functions[index](a[i], b[i], mat[i]) (mat of size 1: one ID for
 * all); hint: rho(P, u)'s density guess per state (size 0: the material's
 * reference density).  batch = false forces the scalar C functions. */
void eval(size_t index, FArray a, FArray b, IArray mat, FArray hint, FArray out, bool batch) {
  if (index >= kNumFunctions) fail(EOS_EINVAL, "eoskit: no function number " + std::to_string(index));
  const eoskit::Function &f = eoskit::functions[index];
  const size_t n = size_t(out.size());
  if (size_t(a.size()) != n || size_t(b.size()) != n ||
      !(size_t(mat.size()) == n || mat.size() == 1) || !(hint.size() == 0 || size_t(hint.size()) == n))
    fail(EOS_EINVAL, std::string("eoskit.") + f.name + ": array sizes do not match");
  const float *pa = a.data(), *pb = b.data(), *ph = hint.size() ? hint.data() : nullptr;
  const int *pm = mat.data();
  float *po = out.mutable_data();
  const size_t nm = size_t(mat.size());

  py::gil_scoped_release nogil;
  std::shared_lock<std::shared_mutex> lock(state_mutex);
  if (!eos_is_initialised())
    fail(EOS_ESTATE, std::string("eoskit.") + (f.name + 4) +
                         ": the equation of state is not initialised (call eoskit.init() first)");
  /* Every ID must be loaded; the reference densities of the IDs in use. */
  std::map<int, float> rho_ref;
  {
    int last = 0;
    bool have_last = false;
    for (size_t i = 0; i < nm; ++i) {
      const int id = pm[i];
      if (have_last && id == last) continue;
      if (!material_loaded(id)) {
        const std::string where = nm == 1 ? "mat_id " : "mat_id[" + std::to_string(i) + "] = ";
        if (material_known(id))
          fail(EOS_EMATERIAL, where + std::to_string(id) +
                                  ": material not loaded (loaded: " + loaded_list() +
                                  "; eoskit.init(materials=[...]) loads it)");
        fail(EOS_EMATERIAL, where + std::to_string(id) + ": no such MaterialID in this build (" +
                                EOSKIT_EOS_NAME "; eoskit.materials() lists them)");
      }
      if (f.inputs == eoskit::Inputs::P_u && !ph && !rho_ref.count(id))
        rho_ref[id] = float(eoskit::module::describe(id).domain.rho_ref);
      last = id;
      have_last = true;
    }
  }
  auto run = [&](size_t i0, size_t i1) {
#if defined(EOS_PLANETARY)
    const Batch *bt = batch ? batch_of(f.name) : nullptr;
    if (bt) {
      if (nm == 1)
        bt->block(i1 - i0, pa + i0, pb + i0, pm[0], po + i0);
      else
        bt->mixed(i1 - i0, pa + i0, pb + i0, pm + i0, po + i0);
      return;
    }
#else
    (void)batch;
#endif
    for (size_t i = i0; i < i1; ++i) {
      const int id = pm[nm == 1 ? 0 : i];
      const float h = ph ? ph[i] : (f.inputs == eoskit::Inputs::P_u ? rho_ref[id] : 0.f);
      po[i] = f.call(pa[i], pb[i], h, id);
    }
  };
  const size_t hw = num_threads > 0 ? size_t(num_threads)
                                    : std::max(1u, std::thread::hardware_concurrency());
  const size_t nt = std::max<size_t>(1, std::min(hw, n / kMinPerThread));
  if (nt == 1) {
    run(0, n);
    return;
  }
  std::vector<std::thread> pool;
  for (size_t t = 1; t < nt; ++t) pool.emplace_back(run, n * t / nt, n * (t + 1) / nt);
  run(0, n / nt);
  for (auto &th : pool) th.join();
}

}  // namespace

PYBIND11_MODULE(_eoskit, m) {
  m.doc() = "eoskit's C API for Python (use the package eoskit, not this module)";
  /* Messages reach Python as exceptions; nothing is printed on stderr. */
  eos_set_error_handler(nullptr);
  error_type = PyErr_NewExceptionWithDoc(
      "eoskit.Error",
      "An eoskit failure: str() is eoskit's message (file, key, line or particle), .status "
      "the eos_status code (eoskit.EOS_* constants), .reason its short description.",
      PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::handle(error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const StatusError &e) {
      py::object inst = py::handle(error_type)(e.message);
      inst.attr("status") = e.status;
      inst.attr("reason") = eos_strerror(e.status);
      PyErr_SetObject(error_type, inst.ptr());
    } catch (const eoskit::Error &e) {
      py::object inst = py::handle(error_type)(std::string(e.what()));
      inst.attr("status") = e.status();
      inst.attr("reason") = eos_strerror(e.status());
      PyErr_SetObject(error_type, inst.ptr());
    }
  });
  const std::pair<const char *, int> codes[] = {
      {"EOS_SUCCESS", EOS_SUCCESS}, {"EOS_FAILURE", EOS_FAILURE}, {"EOS_EINVAL", EOS_EINVAL},
      {"EOS_EFILE", EOS_EFILE},     {"EOS_EPARSE", EOS_EPARSE},   {"EOS_EVERSION", EOS_EVERSION},
      {"EOS_ENOMEM", EOS_ENOMEM},   {"EOS_EMATERIAL", EOS_EMATERIAL}, {"EOS_EDOM", EOS_EDOM},
      {"EOS_ENOCONV", EOS_ENOCONV}, {"EOS_ESTATE", EOS_ESTATE}};
  for (const auto &c : codes) m.attr(c.first) = c.second;
  m.attr("planetary") = bool(
#if defined(EOS_PLANETARY)
      true
#else
      false
#endif
  );
  m.def("init", &init, py::arg("params"), py::arg("tables"), py::arg("materials"),
        py::arg("cache"), py::arg("verbose"));
  m.def("clean", &clean);
  m.def("strerror", [](int status) { return std::string(eos_strerror(status)); });
  m.def("is_initialised", [] { return bool(eos_is_initialised()); });
  m.def("info", &info);
  m.def("materials", &materials);
  m.def("functions", &functions);
  m.def("material_domain", &material_domain, py::arg("mat_id"));
  m.def("internal_to_si", [](int q) {
    if (q < 0 || q >= eos_quantity_count) fail(EOS_EINVAL, "eoskit: no quantity number " + std::to_string(q));
    return eos_internal_to_si(eos_quantity(q));
  });
  m.def("set_num_threads", [](int n) {
    if (n < 0) fail(EOS_EINVAL, "eoskit.set_num_threads(" + std::to_string(n) + "): expected 0 (all cores) or a positive count");
    num_threads = n;
  });
  m.def("get_num_threads", [] {
    return num_threads > 0 ? num_threads : int(std::max(1u, std::thread::hardware_concurrency()));
  });
  eoskit::python::add_table_functions(m);
  eoskit::python::add_planet_functions(m);
  m.def("_eval", &eval, py::arg("index"), py::arg("a").noconvert(), py::arg("b").noconvert(),
        py::arg("mat").noconvert(), py::arg("hint").noconvert(), py::arg("out").noconvert(),
        py::arg("batch") = true);
}
