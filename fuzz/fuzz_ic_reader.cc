/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* libFuzzer target: the HDF5 initial-conditions reader (src/io/ic_reader.cpp).
 * Any file -- truncated, corrupted, not HDF5 at all -- must give particles or
 * an eoskit::Error, never a crash, a hang or any other exception. */
#include <cstdint>

#include "eos/error.hpp"
#include "eos/units.hpp"
#include "fuzz_util.hpp"
#include "io/ic_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  eoskit_fuzz::TempFile f(data, size);
  const eoskit::UnitSystem units;
  for (bool require_ids : {false, true}) {
    try {
      eoskit::io::SimHeader header;
      const eoskit::io::ParticleSet p =
          eoskit::io::read_initial_conditions(f.path(), units, header, require_ids);
      (void)p;
    } catch (const eoskit::Error &) {
    }
  }
  return 0;
}
