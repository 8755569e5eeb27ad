/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: probing which functions work for a material.  Every function is
 * evaluated at the material's reference state and checked against the
 * (rho, u) state it came from, so `eoskit info` reports what really works. */
#ifndef EOSKIT_CLI_PROBE_HPP
#define EOSKIT_CLI_PROBE_HPP

#include <vector>

#include "eos/module.hpp"

namespace eoskit {

struct ProbeResult {
  bool ok;        /* finite and consistent with the reference state */
  double value;   /* internal units */
  double rel_err; /* against the expected value (0 where none is known) */
};

/* One result per entry of eoskit::functions, in order.  The material must
 * be loaded. */
std::vector<ProbeResult> probe_material(const MaterialInfo &m);

}  // namespace eoskit

#endif /* EOSKIT_CLI_PROBE_HPP */
