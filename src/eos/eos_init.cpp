/* eoskit: the C entry points of eos.h. */
#include <mutex>
#include <sstream>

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
  Parameters params = options.parameter_file ? Parameters::from_file(options.parameter_file)
                                             : Parameters();
  check_eos_keys(params);
  UnitSystem units = UnitSystem::from_parameters(params);
  module::init(params, units, options);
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

int eos_init(const char *parameter_file) {
  eos_init_options options{};
  options.parameter_file = parameter_file;
  return eos_init_with_options(&options);
}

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

void eos_print(FILE *stream) {
  const std::string text = eoskit::describe();
  std::fputs(text.c_str(), stream ? stream : stdout);
}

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
