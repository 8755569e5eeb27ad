/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the sound-speed choice of the planetary builders,
 * EoS:planetary_soundspeed (doc/swift.md):
 *   thermodynamic (default)  c^2 = dP/drho|_u + P/rho^2 dP/du|_rho
 *   swift                    SWIFT's formulas, to rerun a SWIFT simulation:
 *                            Tillotson's blend floored at A/rho_0, HM80's
 *                            sqrt(K/rho) (ice, rock) and sqrt(gamma P/rho) (H-He).
 * SESAME-style tables already use SWIFT's tabulated c; the ideal gas has one
 * formula.  The choice is applied after a build or a cache load, so cached
 * materials serve both. */
#ifndef EOSKIT_PLANETARY_SWIFT_SOUNDSPEED_HPP
#define EOSKIT_PLANETARY_SWIFT_SOUNDSPEED_HPP

#include "builders.hpp"

namespace eoskit::planetary {

/* True for "swift", false for "thermodynamic" or no key; anything else is an
 * error naming the key, its value and the allowed ones. */
bool swift_soundspeed(const Parameters &params);

void apply_soundspeed_choice(const BuildContext &ctx, Til_params &m);
void apply_soundspeed_choice(const BuildContext &ctx, HM80_params &m);

}  // namespace eoskit::planetary

#endif /* EOSKIT_PLANETARY_SWIFT_SOUNDSPEED_HPP */
