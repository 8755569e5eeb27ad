/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the keys of the EoS: section.
 *
 * eos_init reads EoS: in every build, so a key there that no eoskit module
 * reads is an error with the closest known key (a misspelt
 * planetary_use_Til_granit would otherwise leave the material unloaded and
 * give NaN later).  The list is the union over the modules, so that one file
 * serves every build, plus SWIFT's EoS keys for modules eoskit does not have
 * (accepted and ignored, as SWIFT does in the other builds). */
#ifndef EOSKIT_EOS_EOS_KEYS_HPP
#define EOSKIT_EOS_EOS_KEYS_HPP

#include <string>
#include <vector>

namespace eoskit {

class Parameters;

/* Every known key of EoS:, without the "EoS:" prefix. */
const std::vector<std::string> &known_eos_keys();

/* Throws EOS_EINVAL naming the file, line and key of the first unknown key
 * of EoS: (and the closest known key, when one is near). */
void check_eos_keys(const Parameters &params);

}  // namespace eoskit

#endif /* EOSKIT_EOS_EOS_KEYS_HPP */
