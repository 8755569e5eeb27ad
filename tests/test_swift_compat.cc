/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* What the SWIFT adapter (src/swift/, doc/swift.md) needs from the library:
 *  - parameters from a host's parser (eos_init_options.parameters): read as
 *    the same keys in a file, each pair's `used` set exactly when eoskit read
 *    it, messages naming the host's file; errors for two sources, a NULL key,
 *    a key given twice, bad units;
 *  - units from the host (eos_init_options.units) instead of
 *    InternalUnitSystem;
 *  - the eoskit_ names of eos_init and eos_print;
 *  planetary builds:
 *  - EoS:planetary_soundspeed: swift gives SWIFT's c_s bit for bit against
 *    the independent transcriptions of reference/swift_reference.hpp (Tillotson
 *    100-104 on a grid through every branch, HM80 on synthetic tables, in SI
 *    and in other units), in c_s(rho, P) and c_s(rho, s) too; the default
 *    stays thermodynamic; a bad value is an error naming key, value and the
 *    choices; the choice is not cached (one cache serves both). */
#include <gtest/gtest.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "test_util.hpp"
#if defined(EOS_PLANETARY)
#include "swift_reference.hpp"
#endif

namespace {

using eoskit::test::TempDir;
using eoskit::test::TempFile;

/* What every build needs in its parameters (the isothermal u). */
#if defined(EOS_ISOTHERMAL_GAS)
const char *kNeeded = "EoS:\n  isothermal_internal_energy: 1e5\n";
#else
const char *kNeeded = "";
#endif

/* eos_init_with_options from host pairs (optionally with units). */
int init_pairs(std::vector<eos_parameter> &pairs, const eos_unit_system *units = nullptr,
               const char *name = "host.yml") {
#if defined(EOS_ISOTHERMAL_GAS)
  pairs.push_back({"EoS:isothermal_internal_energy", "1e5", 0});
#endif
  eos_init_options o{};
  o.parameters = pairs.data();
  o.num_parameters = pairs.size();
  o.parameters_name = name;
  o.units = units;
  eos_clean();
  return eos_init_with_options(&o);
}

/* ------------------------------------------------------ host parameters -- */

TEST(HostParameters, UsedFlagsAndValues) {
#if defined(EOS_PLANETARY)
  std::vector<eos_parameter> p = {{"EoS:planetary_use_Til_granite", "1", 7},
                                  {"Snapshots:basename", "impact", 7}};
  ASSERT_EQ(init_pairs(p), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_EQ(p[0].used, 1);
  EXPECT_EQ(p[1].used, 0); /* the host's own key, for its unused list */
  /* A typo in EoS: is an error, as in a file. */
  std::vector<eos_parameter> typo = {{"EoS:planetary_use_Til_granit", "1", 7}};
  EXPECT_EQ(init_pairs(typo), EOS_EINVAL);
  EXPECT_NE(std::string(eos_last_error_message()).find("did you mean EoS:planetary_use_Til_granite"),
            std::string::npos)
      << eos_last_error_message();
  ASSERT_EQ(init_pairs(p), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_EQ(eoskit_eos.num_loaded, 1);
  EXPECT_EQ(eoskit_eos.material[1].mat_id, 101);
  /* The same as from a file. */
  const float P = gas_pressure_from_internal_energy(3000.f, 1e6f, eos_planetary_id_Til_granite);
  eos_clean();
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  planetary_use_Til_granite: 1\n"), EOS_SUCCESS);
  EXPECT_EQ(P, gas_pressure_from_internal_energy(3000.f, 1e6f, eos_planetary_id_Til_granite));
#else
  std::vector<eos_parameter> p = {{"EoS:mean_molecular_weight", "2.0", 7},
                                  {"Snapshots:basename", "sod", 7}};
  ASSERT_EQ(init_pairs(p), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_EQ(p[0].used, 1);
  EXPECT_EQ(p[1].used, 0);
  std::vector<eos_parameter> typo = {{"EoS:mean_molecular_weigth", "1.0", 7}};
  EXPECT_EQ(init_pairs(typo), EOS_EINVAL);
#endif
  eos_clean();
}

TEST(HostParameters, MessagesNameTheHostFile) {
#if defined(EOS_PLANETARY)
  std::vector<eos_parameter> p = {{"EoS:planetary_use_Til_granite", "yes please", 0}};
  EXPECT_EQ(init_pairs(p, nullptr, "run.yml"), EOS_EINVAL);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find("run.yml: EoS:planetary_use_Til_granite = 'yes please'"), std::string::npos)
      << msg;
#else
  std::vector<eos_parameter> p = {{"EoS:mean_molecular_weight", "heavy", 0}};
  EXPECT_EQ(init_pairs(p, nullptr, "run.yml"), EOS_EINVAL);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find("run.yml: EoS:mean_molecular_weight = 'heavy'"), std::string::npos) << msg;
#endif
  eos_clean();
}

TEST(HostParameters, Errors) {
  eos_set_error_handler(nullptr);
  {
    std::vector<eos_parameter> p = {{"EoS:a", "1", 0}, {"EoS:a", "2", 0}};
    EXPECT_EQ(init_pairs(p), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("EoS:a is given twice"),
              std::string::npos)
        << eos_last_error_message();
  }
  {
    std::vector<eos_parameter> p = {{"no_section", "1", 0}};
    EXPECT_EQ(init_pairs(p), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("Section:key"), std::string::npos);
  }
  {
    std::vector<eos_parameter> p = {{nullptr, "1", 0}};
    EXPECT_EQ(init_pairs(p), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("parameters[0] has a NULL key"),
              std::string::npos);
  }
  {
    TempFile f("EoS:\n  mean_molecular_weight: 1.0\n");
    std::vector<eos_parameter> p = {{"EoS:mean_molecular_weight", "1.0", 0}};
    /* (the check comes before anything is read) */
    eos_init_options o{};
    o.parameter_file = f.c_str();
    o.parameters = p.data();
    o.num_parameters = 1;
    EXPECT_EQ(eos_init_with_options(&o), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("both parameter_file and parameters"),
              std::string::npos);
  }
  {
    eos_init_options o{};
    o.num_parameters = 2;
    EXPECT_EQ(eos_init_with_options(&o), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("parameters is NULL"),
              std::string::npos);
  }
  {
    std::vector<eos_parameter> p;
    const eos_unit_system bad = {1000., -100., 100., 1., 1.};
    EXPECT_EQ(init_pairs(p, &bad), EOS_EINVAL);
    EXPECT_NE(std::string(eos_last_error_message()).find("units.UnitLength_in_cgs"),
              std::string::npos)
        << eos_last_error_message();
  }
  eos_clean();
  eos_set_default_error_handler();
}

TEST(HostParameters, UnitsFromTheHost) {
  /* cgs internal units given directly, InternalUnitSystem absent. */
  const eos_unit_system cgs = {1., 1., 1., 1., 1.};
  std::vector<eos_parameter> p;
#if defined(EOS_PLANETARY)
  p.push_back({"EoS:planetary_use_Til_iron", "1", 0});
#endif
  ASSERT_EQ(init_pairs(p, &cgs), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_density), 1000.);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_pressure), 0.1);
#if defined(EOS_PLANETARY)
  /* rho_0 = 7800 kg/m^3 = 7.8 g/cm^3 in these units. */
  EXPECT_FLOAT_EQ(eoskit_eos.material[1].p.Til.rho_0, 7.8f);
#endif
  eos_clean();
}

TEST(HostParameters, PrefixedEntryPoints) {
  TempFile f(std::string(kNeeded) + (kNeeded[0] ? "" : "EoS:\n") +
             "  mean_molecular_weight: 1.5\n");
  ASSERT_EQ(eoskit_init(f.c_str()), EOS_SUCCESS) << eos_last_error_message();
  char *text = nullptr;
  size_t len = 0;
  FILE *mem = open_memstream(&text, &len);
  eoskit_print(mem);
  std::fclose(mem);
  EXPECT_NE(std::string(text).find("Parameter file: " + f.path()), std::string::npos) << text;
  std::free(text);
  eos_clean();
  /* The short names are the same functions. */
  ASSERT_EQ(eos_init(f.c_str()), EOS_SUCCESS);
  EXPECT_EQ(eos_is_initialised(), 1);
  eos_clean();
}

#if defined(EOS_PLANETARY)

/* ------------------------------------------------ SWIFT's sound speeds -- */

int init_yaml(const std::string &yaml) {
  eos_clean();
  return eoskit::test::init_from_yaml(yaml);
}

const char *kTilAll =
    "  planetary_use_Til_iron: 1\n  planetary_use_Til_granite: 1\n"
    "  planetary_use_Til_water: 1\n  planetary_use_Til_basalt: 1\n"
    "  planetary_use_Til_ice: 1\n";

/* States through every branch: 0.05-30 rho_0 (taper, expanded, condensed),
 * u from 0 to 20 u_cv, denser across [u_iv, u_cv]. */
std::vector<std::pair<float, float>> til_states(const Til_params &m) {
  std::vector<std::pair<float, float>> s;
  for (int i = 0; i <= 120; ++i) {
    const float rho = m.rho_0 * (float)std::pow(600., i / 120.) / 20.f;
    for (int j = 0; j <= 60; ++j) {
      const float u = j < 40 ? m.u_iv + (m.u_cv - m.u_iv) * (j - 10) / 20.f
                             : m.u_cv * (float)std::pow(20., (j - 39) / 21.);
      s.push_back({rho, std::max(u, 0.f)});
    }
  }
  return s;
}

/* SI (no section), Earth units (mass, radius, radius per second), cgs. */
const char *const kUnits[] = {
    "", "InternalUnitSystem:\n  UnitMass_in_cgs: 5.9724e27\n  UnitLength_in_cgs: 6.371e8\n"
        "  UnitVelocity_in_cgs: 6.371e8\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n",
    "InternalUnitSystem:\n  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: 1\n"
    "  UnitVelocity_in_cgs: 1\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n"};

/* Initialises with SWIFT's c_s in each unit system in turn; false on failure. */
bool init_swift_cs(const char *units, const std::string &materials) {
  const int status = init_yaml(std::string(units) + "EoS:\n  planetary_soundspeed: swift\n" +
                               materials);
  EXPECT_EQ(status, EOS_SUCCESS) << eos_last_error_message();
  return status == EOS_SUCCESS;
}

TEST(SwiftSoundSpeed, TillotsonBitForBit) {
  for (const char *units : kUnits) {
    ASSERT_TRUE(init_swift_cs(units, kTilAll));
    for (int s = 1; s <= eoskit_eos.num_loaded; ++s) {
      const Til_params &m = eoskit_eos.material[s].p.Til;
      const auto id = (enum eos_planetary_material_id)m.mat_id;
      long n = 0, floored = 0, hybrid = 0;
      for (const auto &st : til_states(m)) {
        const float want = swiftref::swift_til_cs<float>(m, st.first, st.second);
        ASSERT_EQ(gas_soundspeed_from_internal_energy(st.first, st.second, id), want)
            << "material " << m.mat_id << " rho " << st.first << " u " << st.second;
        ++n;
        floored += want * want <= m.A / m.rho_0 * 1.000001f;
        hybrid += st.first < m.rho_0 && st.second > m.u_iv && st.second < m.u_cv;
      }
      /* The grid reaches SWIFT's floor and its blend. */
      EXPECT_GT(floored, 100) << m.mat_id;
      EXPECT_GT(hybrid, 100) << m.mat_id;
      /* c_s(rho, P) and c_s(rho, s): SWIFT's c_s at u(rho, P), u(rho, s). */
      for (float f : {0.7f, 1.f, 1.3f, 3.f}) {
        const float rho = f * m.rho_0, u = 0.5f * m.u_iv;
        const float P = gas_pressure_from_internal_energy(rho, u, id);
        const float sp = gas_entropy_from_internal_energy(rho, u, id);
        EXPECT_EQ(gas_soundspeed_from_pressure(rho, P, id),
                  swiftref::swift_til_cs<float>(
                      m, rho, gas_internal_energy_from_pressure(rho, P, id)));
        EXPECT_EQ(gas_soundspeed_from_entropy(rho, sp, id),
                  swiftref::swift_til_cs<float>(
                      m, rho, gas_internal_energy_from_entropy(rho, sp, id)));
      }
      std::printf("[ figures ] Tillotson %d (%s units): SWIFT's c_s bit for bit at %ld states "
                  "(%ld on SWIFT's A/rho_0 floor, %ld in the hybrid region)\n",
                  m.mat_id, units[0] ? "other" : "SI", n, floored, hybrid);
    }
  }
  eos_clean();
}

TEST(SwiftSoundSpeed, DefaultIsThermodynamic) {
  for (const char *choice : {"", "  planetary_soundspeed: thermodynamic\n"}) {
    ASSERT_EQ(init_yaml(std::string("EoS:\n") + choice + "  planetary_use_Til_granite: 1\n"),
              EOS_SUCCESS);
    const Til_params &m = eoskit_eos.material[1].p.Til;
    EXPECT_EQ(m.soundspeed_swift, 0);
    /* Below rho_0 on the P_min floor: dP/drho = 0, the thermodynamic c_s is
     * the small floor c_s_min, SWIFT's is sqrt(A / rho_0). */
    const float c = gas_soundspeed_from_internal_energy(0.8f * m.rho_0, 0.f,
                                                        eos_planetary_id_Til_granite);
    EXPECT_NEAR(c, m.c_s_min, 1e-6 * m.c_s_min);
    EXPECT_LT(c, 0.01f * swiftref::swift_til_cs<float>(m, 0.8f * m.rho_0, 0.f));
  }
  eos_clean();
}

TEST(SwiftSoundSpeed, BadChoice) {
  eos_set_error_handler(nullptr);
  EXPECT_EQ(init_yaml("EoS:\n  planetary_soundspeed: fast\n  planetary_use_Til_granite: 1\n"),
            EOS_EINVAL);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find(":2: EoS:planetary_soundspeed = 'fast'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("thermodynamic (the default) or swift"), std::string::npos) << msg;
  eos_set_default_error_handler();
  eos_clean();
}

/* A small HM80 table: P = (gamma-1) rho u on a log grid (SI). */
std::string hm80_table() {
  const double lr0 = -3, lr1 = 10, lu0 = 8, lu1 = 20;
  const int n = 40;
  std::ostringstream o;
  o.precision(9);
  o << std::scientific;
  for (int k = 0; k < 11; ++k) o << "# synthetic HM80 table, line " << k << "\n";
  o << 20230710 << "\n" << lr0 << " " << lr1 << " " << n << " " << lu0 << " " << lu1 << " " << n
    << "\n";
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double rho = std::exp(lr0 + (lr1 - lr0) * i / (n - 1));
        const double u = std::exp(lu0 + (lu1 - lu0) * j / (n - 1));
        o << (pass == 0 ? 0.4 * rho * u : u / 700.) << " ";
      }
      o << "\n";
    }
  return o.str();
}

TEST(SwiftSoundSpeed, Hm80BitForBit) {
  TempDir d;
  std::ofstream(d.file("h.txt")) << hm80_table();
  const std::string tables = "  planetary_use_HM80_HHe: 1\n  planetary_use_HM80_ice: 1\n"
                             "  planetary_use_HM80_rock: 1\n"
                             "  planetary_HM80_HHe_table_file: " + d.file("h.txt") + "\n"
                             "  planetary_HM80_ice_table_file: " + d.file("h.txt") + "\n"
                             "  planetary_HM80_rock_table_file: " + d.file("h.txt") + "\n";
  const double K_si[3] = {0., 2e9, 3.49e10};
  for (const char *units : kUnits) {
    ASSERT_TRUE(init_swift_cs(units, tables));
    const double P_si = eos_internal_to_si(eos_quantity_pressure);
    const double rho_si = eos_internal_to_si(eos_quantity_density);
    const double u_si = eos_internal_to_si(eos_quantity_specific_energy);
    for (int k = 0; k < 3; ++k) {
      const auto id = (enum eos_planetary_material_id)(200 + k);
      const HM80_params &m = eoskit_eos.material[k + 1].p.HM80;
      ASSERT_EQ(eoskit_eos.material[k + 1].mat_id, 200 + k);
      EXPECT_EQ(m.swift_bulk_modulus, (float)(K_si[k] / P_si));
      EXPECT_EQ(m.swift_P_min_for_c, k == 0 ? (float)(1e3 / P_si) : 0.f);
      long n = 0;
      for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) {
          const float rho = (float)(std::exp(-4 + 15. * i / 40) / rho_si);
          /* j = 0: u = 0, where H-He takes SWIFT's 1e3 Pa. */
          const float u = j == 0 ? 0.f : (float)(std::exp(7 + 14. * j / 40) / u_si);
          const float P = gas_pressure_from_internal_energy(rho, u, id);
          const float want = swiftref::swift_hm80_cs((float)(K_si[k] / P_si),
                                                     k == 0 ? (float)(1e3 / P_si) : 0.f,
                                                     hydro_gamma, P, rho);
          ASSERT_EQ(gas_soundspeed_from_internal_energy(rho, u, id), want)
              << "material " << 200 + k << " rho " << rho << " u " << u;
          ++n;
        }
      const float rho = (float)(1e3 / rho_si), u = (float)(1e6 / u_si);
      const float P = gas_pressure_from_internal_energy(rho, u, id);
      EXPECT_EQ(gas_soundspeed_from_pressure(rho, P, id),
                gas_soundspeed_from_internal_energy(
                    rho, gas_internal_energy_from_pressure(rho, P, id), id));
      std::printf("[ figures ] HM80 %d: SWIFT's c_s bit for bit at %ld states\n", 200 + k, n);
    }
  }
  eos_clean();
}

TEST(SwiftSoundSpeed, NotCached) {
  TempDir d;
  const std::string base = "EoS:\n  table_cache_directory: " + d.path() +
                           "\n  planetary_use_Til_basalt: 1\n";
  const float rho = 2000.f, u = 1e5f;
  ASSERT_EQ(init_yaml(base), EOS_SUCCESS); /* builds and stores, thermodynamic */
  const float c_thermo = gas_soundspeed_from_internal_energy(rho, u, eos_planetary_id_Til_basalt);
  ASSERT_TRUE(std::filesystem::exists(d.file("eoskit-cache-material-103.h5")));
  ASSERT_EQ(init_yaml(base + "  planetary_soundspeed: swift\n"), EOS_SUCCESS); /* loads */
  const Til_params m = eoskit_eos.material[1].p.Til;
  const float c_swift = gas_soundspeed_from_internal_energy(rho, u, eos_planetary_id_Til_basalt);
  EXPECT_EQ(c_swift, swiftref::swift_til_cs<float>(m, rho, u));
  EXPECT_NE(c_swift, c_thermo);
  ASSERT_EQ(init_yaml(base), EOS_SUCCESS);
  EXPECT_EQ(gas_soundspeed_from_internal_energy(rho, u, eos_planetary_id_Til_basalt), c_thermo);
  eos_clean();
}

#endif /* EOS_PLANETARY */

}  // namespace
