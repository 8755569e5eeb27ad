/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: built-in scenes made in memory (no initial-conditions file). */
#ifndef EOSKIT_SPH_SCENES_HPP
#define EOSKIT_SPH_SCENES_HPP

#include <string>
#include <vector>

#include "io/particles.hpp"
#include "kernel.hpp"

namespace eoskit::sph {

struct Scene {
  std::string name;
  io::ParticleSet particles;
  io::SimHeader header;
  double time_end = 0.;
  double snapshot_delta = 0.;
  std::string snapshot_basename;
};

/* SWIFT's Sod shock tube (rho_L = 1, P_L = 1, v = 0 | rho_R = 0.125,
 * P_R = 0.1, v = 0) in a periodic box x in [0, 2): the left state fills
 * [0, 1), the right state [1, 2), so there is a Sod interface at x = 1 and
 * its mirror image at x = 0; the waves of the two do not meet before t = 0.2.
 * In 2D and 3D each particle is displaced by up to +-0.15 spacings per axis
 * (fixed pseudo-random sequence): on a perfect lattice the rarefaction
 * stretches the planes along x only and under-resolves the density there
 * (SWIFT's example uses glass files instead).
 * Lattices: `resolution` left particles per unit length (spacing
 * a_L = 1 / resolution), right spacing 2 a_L (8 a_L in 1D), equal masses
 * in 1D and 3D; `transverse` left particles across each transverse direction
 * (2D, 3D).  resolution must be a multiple of 2 (8 in 1D), transverse even.
 * Internal energies come from the configured EoS (eos_init() must have been
 * called), MaterialID 0 (the ideal gas of the planetary build).  t_end 0.2. */
Scene make_sod_scene(int resolution, int transverse, int dim = hydro_dimension);

/* The default demo of `eoskit sph`: a Sod tube that runs in seconds
 * (3D: 32 x 12 x 12 on the left; 1D: 400 on the left). */
Scene make_default_scene(int resolution = 0);

/* The names `eoskit sph --demo NAME` accepts ("sod"), and the scene of one;
 * an unknown name is EOS_EINVAL listing the valid ones. */
const std::vector<std::string> &demo_names();
Scene make_demo_scene(const std::string &name, int resolution = 0);

/* The demo `eoskit sph` runs without a parameter file. */
inline const char *default_demo_name() { return "sod"; }

/* The MaterialID the built-in scenes use. */
constexpr int scene_material_id = 0;

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_SCENES_HPP */
