/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: what the parts of the Python extension module share. */
#ifndef EOSKIT_PYTHON_PY_SHARED_HPP
#define EOSKIT_PYTHON_PY_SHARED_HPP

#include <pybind11/pybind11.h>

#include <shared_mutex>

namespace eoskit::python {

/* Evaluations hold it shared, init(), clean() and planet() exclusively: a
 * table is never freed under a running evaluation of another Python
 * thread. */
extern std::shared_mutex state_mutex;

/* _read_sesame, _read_hm80, _inspect_*, _write_* (tables.cpp). */
void add_table_functions(pybind11::module_ &m);
/* _planet (planet.cpp; the planetary build only). */
void add_planet_functions(pybind11::module_ &m);

}  // namespace eoskit::python

#endif /* EOSKIT_PYTHON_PY_SHARED_HPP */
