/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: built-in scenes (see scenes.hpp). */
#include "scenes.hpp"

#include <cmath>
#include <sstream>

#include "eos/error.hpp"
#include "eos/functions.hpp"
#include "neighbours.hpp"

namespace eoskit::sph {

Scene make_sod_scene(int resolution, int transverse, int dim) {
  const int ratio = dim == 1 ? 8 : 2; /* right spacing / left spacing */
  if (dim < 1 || dim > 3 || resolution < ratio || resolution % ratio != 0 ||
      (dim > 1 && (transverse < 2 || transverse % 2 != 0))) {
    std::ostringstream msg;
    msg << "sph: Sod scene: resolution " << resolution << " must be a positive multiple of "
        << ratio << (dim > 1 ? " and transverse an even number >= 2" : "") << " (got "
        << transverse << ")";
    throw Error(EOS_EINVAL, msg.str());
  }
  Scene s;
  s.name = "Sod shock tube";
  s.time_end = 0.2;
  s.snapshot_delta = 0.05;
  s.snapshot_basename = "sod";

  const double rho_L = 1., P_L = 1., rho_R = 0.125, P_R = 0.1;
  const double a_L = 1. / resolution, a_R = ratio * a_L;
  const double L_t = dim > 1 ? transverse * a_L : 1.;
  s.header.box = {2., L_t, L_t};
  s.header.dimension = dim;
  s.header.periodic = true;
  s.header.time = 0.;

  const int mat = scene_material_id;
  const double u_L = eos_call<gas_internal_energy_from_pressure>((float)rho_L, (float)P_L, mat);
  const double u_R = eos_call<gas_internal_energy_from_pressure>((float)rho_R, (float)P_R, mat);
  if (!(u_L > 0.) || !(u_R > 0.))
    throw Error(EOS_ESTATE,
                "sph: Sod scene: the EoS gives no internal energy for the Sod states "
                "(is eos_init() done, and MaterialID 0 an ideal gas?)");

  /* A fixed 64-bit LCG: the same scene on every platform. */
  unsigned long long state = 0x9E3779B97F4A7C15ULL;
  auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(state >> 11) * (1. / 9007199254740992.) - 0.5;
  };
  const double jitter = 0.3;
  io::ParticleSet &p = s.particles;
  long long next_id = 1;
  auto add_block = [&](double x0, double a, int nx, int nt, double rho, double u) {
    const double m = rho * std::pow(a, dim);
    const int ny = dim >= 2 ? nt : 1, nz = dim >= 3 ? nt : 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          Vec3 x = {x0 + (i + 0.5) * a, dim >= 2 ? (j + 0.5) * a : 0.,
                    dim >= 3 ? (k + 0.5) * a : 0.};
          /* 2D/3D: perturb the lattice (see scenes.hpp). */
          if (dim >= 2)
            for (int d = 0; d < dim; ++d) x[d] += jitter * a * uniform();
          p.x.push_back(x);
          p.v.push_back({0., 0., 0.});
          p.m.push_back(m);
          p.h.push_back(1.2348 * a);
          p.u.push_back(u);
          p.id.push_back(next_id++);
          p.mat_id.push_back(mat);
        }
  };
  add_block(0., a_L, resolution, transverse, rho_L, u_L);
  add_block(1., a_R, resolution / ratio, transverse / 2, rho_R, u_R);
  return s;
}

Scene make_default_scene(int resolution) {
  if (hydro_dimension == 1) return make_sod_scene(resolution > 0 ? resolution : 400, 0, 1);
  return make_sod_scene(resolution > 0 ? resolution : 32, 12, hydro_dimension);
}

const std::vector<std::string> &demo_names() {
  static const std::vector<std::string> names = {"sod"};
  return names;
}

Scene make_demo_scene(const std::string &name, int resolution) {
  if (name == "sod") return make_default_scene(resolution);
  std::string valid;
  for (const std::string &n : demo_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw Error(EOS_EINVAL, "sph: unknown demo '" + name + "' (--demo takes one of: " + valid +
                              "; a giant impact is examples/GiantImpact/run.sh)");
}

}  // namespace eoskit::sph
