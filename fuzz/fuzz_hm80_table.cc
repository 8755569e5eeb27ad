/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* libFuzzer target: the HM80 table reader (src/tables/table_reader.cpp).
 * Any input must give a table or an eoskit::Error -- never a crash, a hang,
 * a leak or any other exception. */
#include <cstdint>

#include "eos/error.hpp"
#include "fuzz_util.hpp"
#include "tables/table_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  eoskit_fuzz::TempFile f(data, size);
  try {
    const eoskit::tables::Hm80Table t = eoskit::tables::read_hm80_table(f.path(), 0);
    const eoskit::tables::TableDefects d = eoskit::tables::inspect_hm80_table(t);
    (void)d.summary();
  } catch (const eoskit::Error &) {
  }
  return 0;
}
