/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the particles of an SPH run, as read from initial conditions and
 * written to snapshots (structure of arrays, internal units). */
#ifndef EOSKIT_IO_PARTICLES_HPP
#define EOSKIT_IO_PARTICLES_HPP

#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "eoskit_config.h"

namespace eoskit::io {

struct ParticleSet {                         // structure of arrays, INTERNAL units
  std::vector<std::array<double, 3>> x, v;   // Coordinates, Velocities
  std::vector<double> m, h, u;               // Masses, SmoothingLength(s), InternalEnergy/ies
  std::vector<double> rho;                   // Density/Densities if present in the file (else empty)
  std::vector<long long> id;                 // ParticleIDs
  std::vector<int> mat_id;                   // MaterialIDs (all 0 if absent in a non-planetary build)
  // Filled by the driver before a snapshot is written (may be empty: then not written):
  std::vector<double> P, s, T;               // Pressures, Entropies, Temperatures
  std::vector<int> table_flags;              // OutOfTableFlags (eos_table_flag bits)
  std::vector<double> phi;                   // Potentials (self-gravity runs only)
  size_t size() const { return x.size(); }
};

/* A group of run metadata written into every snapshot as SWIFT does
 * (/HydroScheme, /GravityScheme, /Policy): one-element attributes (double
 * -> float64, int -> int32, text -> fixed-length string). */
struct MetaGroup {
  std::string name;
  std::vector<std::pair<std::string, std::variant<double, int, std::string>>> attributes;
};

struct SimHeader {
  std::array<double, 3> box{};
  int dimension = EOSKIT_HYDRO_DIMENSION; /* the build's, unless a file says otherwise */
  double time = 0;
  bool periodic = false;
  bool entropy_ics = false;
  std::vector<MetaGroup> run_metadata{}; /* filled by the driver; not read from ICs */
};

/* The distinct MaterialIDs of the particles (to initialise only those). */
inline std::set<int> material_ids_present(const ParticleSet &p) {
  return std::set<int>(p.mat_id.begin(), p.mat_id.end());
}

}  // namespace eoskit::io

#endif /* EOSKIT_IO_PARTICLES_HPP */
