/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* libFuzzer target: the YAML parameter reader (src/eos/parameters.cpp) and
 * the unit system read from it (src/eos/units.cpp).  Every lookup a run makes
 * is exercised on every key of the EoS and InternalUnitSystem sections and on
 * the keys eoskit knows.  Only eoskit::Error may leave them. */
#include <cstdint>
#include <string>
#include <vector>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"

namespace {

void lookups(const eoskit::Parameters &p, const std::string &key) {
  const char *what = "fuzz";
  auto guarded = [](auto &&fn) {
    try {
      fn();
    } catch (const eoskit::Error &) {
    }
  };
  guarded([&] { (void)p.has(key); });
  guarded([&] { (void)p.get_double(key, 1.0, what); });
  guarded([&] { (void)p.get_positive(key, 1.0, what); });
  guarded([&] { (void)p.get_int(key, 1, what); });
  guarded([&] { (void)p.get_flag(key, false); });
  guarded([&] { (void)p.get_string(key, std::string("x"), what); });
  guarded([&] { (void)p.get_double(key, what); });
  guarded([&] { (void)p.get_string(key, what); });
  guarded([&] { (void)p.where(key); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string text(reinterpret_cast<const char *>(data), size);
  try {
    const eoskit::Parameters p = eoskit::Parameters::from_string(text, "fuzz.yml");
    std::vector<std::string> keys = {
        "EoS:isothermal_internal_energy", "EoS:planetary_use_Til_iron",
        "EoS:planetary_HM80_HHe_table_file", "EoS:planetary_Til_custom_0_param_file",
        "InternalUnitSystem:UnitMass_in_cgs", "InternalUnitSystem:UnitTemp_in_cgs",
        "SPH:resolution_eta", "TimeIntegration:time_end", "Snapshots:basename",
        "MetaData:run_name", ":", "EoS:", ":x"};
    for (const char *section : {"EoS", "InternalUnitSystem", "SPH", "MetaData", ""}) {
      try {
        (void)p.has_section(section);
        for (const auto &k : p.keys(section)) keys.push_back(std::string(section) + ":" + k);
      } catch (const eoskit::Error &) {
      }
    }
    for (const auto &k : keys) lookups(p, k);
    try {
      const eoskit::UnitSystem u = eoskit::UnitSystem::from_parameters(p);
      (void)u.describe();
    } catch (const eoskit::Error &) {
    }
    (void)p.entries();
    (void)p.sections();
  } catch (const eoskit::Error &) {
  }
  return 0;
}
