/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the YAML input of `eoskit planet` (SWIFT-style flat
 * sections; see doc/planets.md for every key).
 *
 * A planet file has a Planet: section (and optionally Particles:); an impact
 * file has Target:, Impactor: and Impact:.  Both may carry EoS: and
 * InternalUnitSystem:, read by eos_init as in any parameter file.  Values
 * are SI unless they carry a unit: "0.5 M_earth", "6371 km", "1 R_earth",
 * "1 bar", "1.2 v_esc", "3 R_contact".  Unknown keys in these sections are
 * errors naming the file and line. */
#ifndef EOSKIT_PLANET_CONFIG_HPP
#define EOSKIT_PLANET_CONFIG_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "eos/parameters.hpp"
#include "planet/eos_relation.hpp"
#include "planet/profile.hpp"

namespace eoskit::planet {

constexpr double M_earth = 5.9724e24; /* kg, WoMa's */
constexpr double R_earth = 6.371e6;   /* m */

struct BodyConfig {
  std::string section; /* "Planet", "Target", "Impactor" */
  std::string name;
  std::vector<int> mat_id;
  std::vector<TRho> t_rho;
  ProfileSpec spec; /* relations set by bind_relations() */
  std::string profile_file, plot_file; /* plot_file "": no plot */
};

struct ParticleConfig {
  size_t number = 0; /* 0: no particles */
  std::uint64_t seed = 1;
  double eta = 1.2348;
  std::string file;
  double box_size = 0.; /* 0: 100 x the extent of the bodies */
};

struct ImpactConfig {
  double b = 0.;          /* sin(impact angle) */
  double speed = 0.;      /* in speed_unit */
  std::string speed_unit; /* "m/s", "v_esc" (at contact) or "v_inf" (at infinity, m/s) */
  double separation = 0.; /* in separation_unit */
  std::string separation_unit; /* "m" or "R_contact" */
};

struct PlanetFile {
  std::string path;
  bool impact = false;
  std::vector<BodyConfig> bodies; /* one planet, or target and impactor */
  ParticleConfig particles;
  ImpactConfig geometry;
  std::string table_directory; /* EoS:table_directory, if set */
};

/* Reads and checks a planet or impact file.  Throws eoskit::Error naming the
 * file, line and key. */
PlanetFile read_planet_file(const std::string &path);
/* The same from parameters already read (a file's, or pairs a host made);
 * `path` names the input in messages, its stem is the default name. */
PlanetFile read_planet_parameters(const Parameters &p, const std::string &path);

/* Initialises the EoS with every MaterialID of `f` (eos_init_with_options
 * with `parameter_file`, "" for none, and the table folder `tables`, "" for
 * none), cleaning a previous state first.  When that fails, finds the layer
 * whose material cannot be loaded and throws naming it. */
void init_eos(const PlanetFile &f, const std::string &parameter_file,
              const std::string &tables);

/* Every MaterialID the file uses (to initialise the EoS with). */
std::vector<int> material_ids(const PlanetFile &f);

/* Creates the layers' relations (the EoS must be initialised). */
void bind_relations(PlanetFile &f);

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_CONFIG_HPP */
