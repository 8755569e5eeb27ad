/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the keys of the EoS: section (see eos_keys.hpp). */
#include "eos_keys.hpp"

#include <cstring>
#include <string_view>

#include "equation_of_state/planetary/registry.hpp"
#include "error.hpp"
#include "parameters.hpp"

namespace eoskit {

const std::vector<std::string> &known_eos_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {
        "isothermal_internal_energy",       /* isothermal/init.cpp */
        "mean_molecular_weight",            /* ideal_gas_thermal.cpp */
        "table_directory",                  /* eoskit sph */
        "table_cache_directory",            /* planetary/init.cpp */
        "table_resample_cells_per_octave",  /* planetary/sesame_build.cpp */
        "planetary_soundspeed",             /* planetary/swift_soundspeed.cpp */
        /* SWIFT's barotropic and continuous-barotropic gases. */
        "barotropic_vacuum_sound_speed", "barotropic_core_density", "external_pressure"};
    for (const auto &e : planetary::registry) {
      k.push_back(std::string("planetary_use_") + e.symbol);
      /* The key naming its table or parameter file (locate_table.cpp). */
      const std::string file = planetary::file_key(e);
      if (!file.empty()) k.push_back(file.substr(4));
    }
    return k;
  }();
  return keys;
}

void check_eos_keys(const Parameters &params) {
  const auto unknown = params.unknown_keys("EoS", known_eos_keys());
  if (unknown.empty()) return;
  const Parameters::UnknownKey &u = unknown.front();
  std::string msg = params.file() + (u.line > 0 ? ":" + std::to_string(u.line) : "") +
                    ": unknown key " + u.key;
  if (!u.suggestion.empty())
    msg += " (did you mean " + u.suggestion + "?)";
  else
    msg += " (no eoskit equation of state reads it; the keys are listed in doc/parameters.md)";
  if (unknown.size() > 1)
    msg += "; " + std::to_string(unknown.size() - 1) + " more unknown EoS: key" +
           (unknown.size() > 2 ? "s" : "") + " after it";
  throw Error(EOS_EINVAL, msg);
}

}  // namespace eoskit
