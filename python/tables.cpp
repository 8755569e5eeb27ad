/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit._eoskit: the table tools (src/tables) for eoskit/__init__.py.
 *
 * _read_sesame / _read_hm80 return the reader's fields as a dict of NumPy
 * arrays (the reader's vectors, moved, not copied; 2-D data as [i_rho, i_T]
 * or [i_rho, i_u]), _inspect_* run inspect_*_table() on arrays and return
 * each defect kind of the format with its counts, _write_* write arrays
 * through the table writers.  The GIL is released while files are read or
 * written; failures raise eoskit.Error with the reader's or writer's
 * message. */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "eos/error.hpp"
#include "py_shared.hpp"
#include "tables/table_reader.hpp"
#include "tables/table_writer.hpp"

namespace py = pybind11;
using namespace eoskit::tables;

namespace {

using eoskit::python::to_array;
using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> to_vector(const DArray &a) {
  return std::vector<double>(a.data(), a.data() + a.size());
}

py::dict read_sesame(const std::string &path, long version_date) {
  SesameTable t;
  {
    py::gil_scoped_release nogil;
    t = read_sesame_table(path, version_date);
  }
  const py::ssize_t nr = t.num_rho, nt = t.num_T;
  py::dict d;
  d["path"] = t.path;
  d["version_date"] = t.version_date;
  d["rho"] = to_array(std::move(t.rho), {nr});
  d["T"] = to_array(std::move(t.T), {nt});
  d["u"] = to_array(std::move(t.u), {nr, nt});
  d["P"] = to_array(std::move(t.P), {nr, nt});
  d["c"] = to_array(std::move(t.c), {nr, nt});
  d["s"] = to_array(std::move(t.s), {nr, nt});
  return d;
}

py::dict read_hm80(const std::string &path, long version_date) {
  Hm80Table t;
  {
    py::gil_scoped_release nogil;
    t = read_hm80_table(path, version_date);
  }
  const py::ssize_t nr = t.num_rho, nu = t.num_u;
  py::dict d;
  d["path"] = t.path;
  d["version_date"] = t.version_date;
  d["log_rho_min"] = t.log_rho_min;
  d["log_rho_max"] = t.log_rho_max;
  d["log_u_min"] = t.log_u_min;
  d["log_u_max"] = t.log_u_max;
  d["log_rho_step"] = t.log_rho_step;
  d["log_u_step"] = t.log_u_step;
  d["P"] = to_array(std::move(t.P), {nr, nu});
  d["T"] = to_array(std::move(t.T), {nr, nu});
  return d;
}

/* (kinds, summary): kinds a list of (name, description, count, of, unit,
 * i_rho, i_T) for every kind of the format. */
py::tuple report(const TableDefects &d) {
  py::list kinds;
  for (const auto &k : d.kinds())
    kinds.append(py::make_tuple(k.name, k.description, k.defect->count, k.of, k.unit,
                                k.defect->i_rho, k.defect->i_T));
  return py::make_tuple(kinds, d.summary());
}

SesameTable sesame_from(long version_date, int num_rho, int num_T, const DArray &rho,
                        const DArray &T, const DArray &u, const DArray &P, const DArray &c,
                        const DArray &s) {
  SesameTable t;
  t.version_date = version_date;
  t.num_rho = num_rho;
  t.num_T = num_T;
  t.rho = to_vector(rho);
  t.T = to_vector(T);
  t.u = to_vector(u);
  t.P = to_vector(P);
  t.c = to_vector(c);
  t.s = to_vector(s);
  return t;
}

Hm80Table hm80_from(long version_date, int num_rho, int num_u, double lr0, double lr1,
                    double lu0, double lu1, const DArray &P, const DArray &T) {
  Hm80Table t;
  t.version_date = version_date;
  t.num_rho = num_rho;
  t.num_u = num_u;
  t.log_rho_min = lr0;
  t.log_rho_max = lr1;
  t.log_u_min = lu0;
  t.log_u_max = lu1;
  t.log_rho_step = (lr1 - lr0) / (num_rho - 1);
  t.log_u_step = (lu1 - lu0) / (num_u - 1);
  t.P = to_vector(P);
  t.T = to_vector(T);
  return t;
}

}  // namespace

namespace eoskit::python {

void add_table_functions(py::module_ &m) {
  m.def("_read_sesame", &read_sesame, py::arg("path"), py::arg("version_date"));
  m.def("_read_hm80", &read_hm80, py::arg("path"), py::arg("version_date"));
  m.def("_inspect_sesame",
        [](const std::string &path, int num_rho, int num_T, DArray rho, DArray T, DArray u,
           DArray P, DArray c, DArray s) {
          SesameTable t = sesame_from(0, num_rho, num_T, rho, T, u, P, c, s);
          t.path = path;
          return report(inspect_sesame_table(t));
        });
  m.def("_inspect_hm80", [](const std::string &path, int num_rho, int num_u, DArray P, DArray T) {
    Hm80Table t = hm80_from(0, num_rho, num_u, 0., 1., 0., 1., P, T);
    t.path = path;
    return report(inspect_hm80_table(t));
  });
  m.def("_write_sesame",
        [](const std::string &path, const std::string &material, long version_date, int num_rho,
           int num_T, DArray rho, DArray T, DArray u, DArray P, DArray c, DArray s) {
          const SesameTable t = sesame_from(version_date, num_rho, num_T, rho, T, u, P, c, s);
          py::gil_scoped_release nogil;
          write_sesame_table(path, t, material);
        });
  m.def("_write_hm80", [](const std::string &path, const std::string &material,
                          long version_date, int num_rho, int num_u, double lr0, double lr1,
                          double lu0, double lu1, DArray P, DArray T) {
    const Hm80Table t = hm80_from(version_date, num_rho, num_u, lr0, lr1, lu0, lu1, P, T);
    py::gil_scoped_release nogil;
    write_hm80_table(path, t, material);
  });
}

}  // namespace eoskit::python
