/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the C entry points of eos.h. */
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "eos.h"
#include "eoskit_config.h"
#include "eos_keys.hpp"
#include "error.hpp"
#include "module.hpp"
#include "parameters.hpp"
#include "report.hpp"
#include "state.hpp"

namespace eoskit {

LibraryState &state() {
  static LibraryState s;
  return s;
}

/* eos_init*() and eos_clean() run one at a time: a concurrent eos_init
 * waits for the one in progress, then finds the EoS initialised
 * (EOS_ESTATE), so exactly one succeeds. */
std::mutex &init_mutex() {
  static std::mutex m;
  return m;
}

void init(const eos_init_options &options) {
  const std::lock_guard<std::mutex> lock(init_mutex());
  LibraryState &s = state();
  if (s.initialised)
    throw Error(EOS_ESTATE, "eos_init: the equation of state is already initialised "
                            "(call eos_clean() first)");
  if (options.parameter_file && options.parameters)
    throw Error(EOS_EINVAL, "eos_init_with_options: both parameter_file and parameters are set "
                            "(expected at most one source of parameters)");
  if (options.num_parameters > 0 && !options.parameters)
    throw Error(EOS_EINVAL, "eos_init_with_options: num_parameters is " +
                                std::to_string(options.num_parameters) +
                                " but parameters is NULL");
  Parameters params;
  if (options.parameter_file) {
    params = Parameters::from_file(options.parameter_file);
  } else if (options.parameters) {
    std::vector<std::pair<std::string, std::string>> pairs;
    for (size_t i = 0; i < options.num_parameters; ++i) {
      const eos_parameter &p = options.parameters[i];
      if (!p.key || !p.value)
        throw Error(EOS_EINVAL, "eos_init_with_options: parameters[" + std::to_string(i) +
                                    "] has a NULL key or value");
      pairs.emplace_back(p.key, p.value);
    }
    params = Parameters::from_pairs(pairs, options.parameters_name ? options.parameters_name
                                                                    : "(host)");
  }
  check_eos_keys(params);
  UnitSystem units = options.units ? UnitSystem::checked(*options.units)
                                   : UnitSystem::from_parameters(params);
  module::init(params, units, options);
  for (size_t i = 0; options.parameters && i < options.num_parameters; ++i)
    options.parameters[i].used = params.was_read(options.parameters[i].key) ? 1 : 0;
  s.units = units;
  s.base_units = units.base();
  s.parameter_file = params.file();
  s.initialised = true;
}

std::string describe() {
  const LibraryState &s = state();
  std::ostringstream out;
  out << "Equation of state: " << EOSKIT_EOS_NAME << " (eoskit " << EOSKIT_VERSION << ")\n"
      << "Adiabatic index gamma: " << EOSKIT_GAMMA_NAME << "\n"
      << "Parameter file: " << s.parameter_file << "\n"
      << "Internal units: " << s.units.describe() << "\n";
  module::print(out);
  return out.str();
}

}  // namespace eoskit

extern "C" {

int eoskit_init(const char *parameter_file) {
  eos_init_options options{};
  options.parameter_file = parameter_file;
  return eos_init_with_options(&options);
}

int eos_init(const char *parameter_file) { return eoskit_init(parameter_file); }

int eos_init_with_options(const eos_init_options *options) {
  if (!options)
    return eoskit::report_error(EOS_EINVAL, "eos_init_with_options: options is NULL",
                                __FILE__, __LINE__);
  EOSKIT_C_BOUNDARY(eoskit::init(*options));
}

const char *eos_material_error(int mat_id) {
  static thread_local std::string message;
  if (!eoskit::state().initialised) return nullptr;
  for (const auto &m : eoskit::module::materials())
    if (m.id == mat_id && !m.error.empty()) {
      message = m.error;
      return message.c_str();
    }
  return nullptr;
}

int eos_is_initialised(void) { return eoskit::state().initialised ? 1 : 0; }

void eoskit_print(FILE *stream) {
  const std::string text = eoskit::describe();
  std::fputs(text.c_str(), stream ? stream : stdout);
}

void eos_print(FILE *stream) { eoskit_print(stream); }

void eos_clean(void) {
  const std::lock_guard<std::mutex> lock(eoskit::init_mutex());
  eoskit::module::clean();
  eoskit::state().reset();
}

const struct eos_unit_system *eos_internal_units(void) { return &eoskit::state().base_units; }

double eos_internal_to_si(enum eos_quantity q) {
  try {
    return eoskit::state().units.to_si(q);
  } catch (...) {
    eoskit::report_current_exception(__FILE__, __LINE__);
    return 0.;
  }
}

}  // extern "C"
