/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the library's own state behind the C entry points. */
#ifndef EOSKIT_EOS_STATE_HPP
#define EOSKIT_EOS_STATE_HPP

#include <atomic>
#include <string>

#include "eos.h"
#include "units.hpp"

namespace eoskit {

struct LibraryState {
  /* Read without the lock by eos_is_initialised(). */
  std::atomic<bool> initialised{false};
  UnitSystem units;
  eos_unit_system base_units = UnitSystem().base();
  std::string parameter_file = "(defaults)";
  /* Back to the state before eos_init (eos_clean). */
  void reset() {
    initialised = false;
    units = UnitSystem();
    base_units = units.base();
    parameter_file = "(defaults)";
  }
};

LibraryState &state();

/* eos_init_with_options() in C++: throws eoskit::Error. */
void init(const eos_init_options &options);
/* What eos_print() prints. */
std::string describe();

}  // namespace eoskit

#endif /* EOSKIT_EOS_STATE_HPP */
