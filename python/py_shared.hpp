/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: what the parts of the Python extension module share. */
#ifndef EOSKIT_PYTHON_PY_SHARED_HPP
#define EOSKIT_PYTHON_PY_SHARED_HPP

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <shared_mutex>
#include <utility>
#include <vector>

namespace eoskit::python {

/* Evaluations hold it shared, init(), clean() and planet() exclusively: a
 * table is never freed under a running evaluation of another Python
 * thread. */
extern std::shared_mutex state_mutex;

/* A NumPy array of `shape` (default: 1-D) that owns the vector's storage
 * (moved, not copied). */
template <class T>
pybind11::array_t<T> to_array(std::vector<T> &&v, std::vector<pybind11::ssize_t> shape = {}) {
  if (shape.empty()) shape = {(pybind11::ssize_t)v.size()};
  auto *owned = new std::vector<T>(std::move(v));
  pybind11::capsule owner(owned, [](void *p) { delete static_cast<std::vector<T> *>(p); });
  return pybind11::array_t<T>(shape, owned->data(), owner);
}

/* _read_sesame, _read_hm80, _inspect_*, _write_* (tables.cpp). */
void add_table_functions(pybind11::module_ &m);
/* _planet (planet.cpp; the planetary build only). */
void add_planet_functions(pybind11::module_ &m);

}  // namespace eoskit::python

#endif /* EOSKIT_PYTHON_PY_SHARED_HPP */
