/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit._eoskit: planets (src/planet) for eoskit.planet().
 *
 * The code path of `eoskit planet FILE`: read_planet_file() (or, with keys
 * given from Python, the file's entries with those keys replaced, through
 * read_planet_parameters()), init_eos() with the file as parameter file,
 * make_profile(), place_particles() with the file's seed and eta, and
 * density_error() for check=True.  The arrays are the profile's and the
 * particles' own (SI; particles centred on the origin, not shifted into a
 * box as in the IC file). */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "eoskit_config.h"
#include "py_shared.hpp"

#if defined(EOS_PLANETARY)

#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "planet/config.hpp"
#include "planet/particles.hpp"
#include "planet/profile.hpp"

namespace py = pybind11;
namespace pl = eoskit::planet;

namespace {

using eoskit::python::to_array;

using Pairs = std::vector<std::pair<std::string, std::string>>;

/* The file's entries with `keys` ("Section:key" = value) replacing or
 * joining them. */
Pairs merged(const std::string &path, const Pairs &keys) {
  Pairs e;
  if (!path.empty()) e = eoskit::Parameters::from_file(path).entries();
  for (const auto &k : keys) {
    bool found = false;
    for (auto &x : e)
      if (x.first == k.first) x.second = k.second, found = true;
    if (!found) e.push_back(k);
  }
  return e;
}

struct Result {
  std::string name;
  pl::Profile profile;
  double tolerance = 0.;
  std::vector<std::string> layers; /* each layer's relation, described */
  std::optional<pl::Particles> particles;
  std::vector<pl::DensityError> check;
};

/* file: "" for none; label: the input's name in messages (the file, or
 * "eoskit.planet()" with its keys); particles < 0: the file's number. */
Result solve(const std::string &file, const std::string &label, const Pairs &keys,
             const std::string &tables, long long particles, bool init, bool check) {
  pl::PlanetFile f = keys.empty() && !file.empty()
                         ? pl::read_planet_file(file)
                         : pl::read_planet_parameters(
                               eoskit::Parameters::from_pairs(merged(file, keys), label), label);
  if (f.impact)
    throw eoskit::Error(EOS_EINVAL, label + ": an impact file (Target:, Impactor:, Impact:); "
                                            "eoskit.planet() makes one planet (expected a "
                                            "Planet: section)");
  if (particles >= 0) f.particles.number = (size_t)particles;
  if (init) pl::init_eos(f, file, tables.empty() ? f.table_directory : tables);
  pl::bind_relations(f);
  const pl::BodyConfig &b = f.bodies[0];
  Result r;
  r.name = b.name;
  r.tolerance = b.spec.tolerance;
  r.profile = pl::make_profile(b.spec);
  for (const auto &l : b.spec.layers) r.layers.push_back(l.relation->describe());
  if (f.particles.number > 0) {
    pl::ParticleOptions po;
    po.number = f.particles.number;
    po.seed = f.particles.seed;
    po.eta = f.particles.eta;
    r.particles = pl::place_particles(r.profile, po);
    if (check)
      r.check = pl::density_error(r.profile, r.particles->x, r.particles->m, r.particles->h,
                                  po.eta);
  } else if (check) {
    throw eoskit::Error(EOS_EINVAL, label + ": check=True compares particles with the "
                                            "profile: ask for particles (particles=N or "
                                            "Particles:number)");
  }
  return r;
}

py::dict make_planet(py::object file, const Pairs &keys, py::object tables, long long particles,
                bool init, bool check) {
  const std::string path = file.is_none() ? "" : std::string(py::str(file));
  const std::string label = path.empty() ? "eoskit.planet()" : path;
  const std::string t = tables.is_none() ? "" : std::string(py::str(tables));
  Result r;
  {
    py::gil_scoped_release nogil;
    std::unique_lock<std::shared_mutex> lock(eoskit::python::state_mutex);
    r = solve(path, label, keys, t, particles, init, check);
  }
  pl::Profile &p = r.profile;
  py::dict d;
  d["name"] = r.name;
  d["mass"] = p.mass;
  d["radius"] = p.radius;
  d["layer_radius"] = p.layer_radius;
  d["layer_mass"] = p.layer_mass;
  d["layers"] = r.layers;
  d["P_c"] = p.P_c;
  d["T_c"] = p.T_c;
  d["rho_c"] = p.rho_c;
  d["moment_of_inertia_factor"] = p.moment_of_inertia;
  d["solved_for"] = p.solved_for;
  d["tolerance"] = r.tolerance;
  d["integrations"] = p.integrations;
  d["steps"] = p.steps;
  d["r"] = to_array(std::move(p.r));
  d["m"] = to_array(std::move(p.m));
  d["rho"] = to_array(std::move(p.rho));
  d["P"] = to_array(std::move(p.P));
  d["T"] = to_array(std::move(p.T));
  d["u"] = to_array(std::move(p.u));
  d["s"] = to_array(std::move(p.s));
  d["mat_id"] = to_array(std::move(p.mat_id));
  d["layer"] = to_array(std::move(p.layer));
  if (r.particles) {
    pl::Particles &q = *r.particles;
    const py::ssize_t n = (py::ssize_t)q.size();
    std::vector<double> x(3 * q.size());
    for (size_t i = 0; i < q.size(); ++i)
      for (int k = 0; k < 3; ++k) x[3 * i + k] = q.x[i][k];
    py::dict o;
    o["x"] = to_array(std::move(x), {n, 3});
    o["m"] = to_array(std::move(q.m));
    o["h"] = to_array(std::move(q.h));
    o["rho"] = to_array(std::move(q.rho));
    o["u"] = to_array(std::move(q.u));
    o["P"] = to_array(std::move(q.P));
    o["T"] = to_array(std::move(q.T));
    o["s"] = to_array(std::move(q.s));
    o["mat_id"] = to_array(std::move(q.mat_id));
    o["layer"] = to_array(std::move(q.layer));
    o["num_shells"] = q.num_shells;
    d["particles"] = o;
  } else {
    d["particles"] = py::none();
  }
  py::list c;
  for (const auto &e : r.check)
    c.append(py::make_tuple(e.layer, e.mat_id, e.count, e.median, e.p95, e.interior_count,
                            e.interior_median, e.interior_p95, e.interior_bias));
  d["density_check"] = c;
  return d;
}

}  // namespace

namespace eoskit::python {

void add_planet_functions(py::module_ &m) {
  m.def("_planet", &make_planet, py::arg("file"), py::arg("keys"), py::arg("tables"),
        py::arg("particles"), py::arg("init"), py::arg("check"));
}

}  // namespace eoskit::python

#else /* not the planetary build: no _planet (eoskit.planet() says why) */

namespace eoskit::python {
void add_planet_functions(pybind11::module_ &) {}
}  // namespace eoskit::python

#endif
