/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: parameter files, units and the error handler, with every
 * error path provoked on purpose (GSL-style). */
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "eos/eos_keys.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "equation_of_state.h"
#include "test_util.hpp"

using eoskit::test::init_from_yaml;
using eoskit::test::TempFile;

namespace {

struct Captured {
  int calls = 0;
  int status = 0;
  std::string message;
};
Captured captured;

void capture(int status, const char *message, const char *, int) {
  ++captured.calls;
  captured.status = status;
  captured.message = message;
}

/* What a build needs besides the keys under test. */
std::string base_eos() {
#if defined(EOS_ISOTHERMAL_GAS)
  return "EoS:\n  isothermal_internal_energy: 10.\n";
#else
  return "";
#endif
}

const int mat0[1] = {0};

long lines_of(const std::string &text) { return std::count(text.begin(), text.end(), '\n'); }

class Params : public ::testing::Test {
 protected:
  void SetUp() override {
    captured = Captured();
    eos_set_error_handler(capture);
  }
  void TearDown() override {
    eos_clean();
    eos_set_default_error_handler();
  }
  /* Expects init to fail with `status` and a message holding every piece. */
  /* with_ids = false: let the EoS:planetary_use_* flags choose materials. */
  void expect_error(const std::string &yaml, int status, std::vector<std::string> pieces,
                    bool with_ids = true) {
    TempFile f(yaml);
    eos_init_options o{};
    o.parameter_file = f.c_str();
    o.material_ids = with_ids ? mat0 : nullptr;
    o.num_material_ids = with_ids ? 1 : 0;
    EXPECT_EQ(eos_init_with_options(&o), status) << yaml;
    EXPECT_EQ(captured.calls, 1);
    EXPECT_EQ(captured.status, status);
    EXPECT_EQ(eos_is_initialised(), 0);
    pieces.push_back(f.path());
    for (const auto &p : pieces)
      EXPECT_NE(captured.message.find(p), std::string::npos)
          << "message '" << captured.message << "' lacks '" << p << "'";
    EXPECT_EQ(std::string(eos_last_error_message()), captured.message);
  }
};

TEST_F(Params, MissingFileNamesThePath) {
  EXPECT_EQ(eos_init("/nonexistent/params.yml"), EOS_EFILE);
  EXPECT_NE(captured.message.find("/nonexistent/params.yml"), std::string::npos);
}

TEST_F(Params, BrokenYamlNamesTheLine) {
  expect_error("EoS:\n  a: 1\n  b: [1, 2\n", EOS_EPARSE, {"not a valid YAML"});
}

TEST_F(Params, TopLevelMustBeAMap) {
  expect_error("- 1\n- 2\n", EOS_EPARSE, {"expected a YAML map"});
}

TEST_F(Params, UnitsNeedAllFiveKeys) {
  expect_error(base_eos() +
                   "InternalUnitSystem:\n  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: 1\n"
                   "  UnitVelocity_in_cgs: 1\n  UnitCurrent_in_cgs: 1\n",
               EOS_EINVAL, {"missing required parameter InternalUnitSystem:UnitTemp_in_cgs"});
}

TEST_F(Params, UnitsMustBePositiveNumbers) {
  const std::string head = "InternalUnitSystem:\n  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: ";
  const std::string tail =
      "\n  UnitVelocity_in_cgs: 1\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n";
  expect_error(base_eos() + head + "-3" + tail, EOS_EINVAL,
               {"InternalUnitSystem:UnitLength_in_cgs = '-3'", "not positive",
                ":" + std::to_string(lines_of(base_eos()) + 3) + ":"});
  captured = Captured();
  expect_error(base_eos() + head + "big" + tail, EOS_EINVAL,
               {"UnitLength_in_cgs = 'big'", "not a number", "expected"});
  captured = Captured();
  expect_error(base_eos() + head + ".nan" + tail, EOS_EINVAL, {"not a number"});
  captured = Captured();
  expect_error(base_eos() + head + "1e999" + tail, EOS_EINVAL, {"not a finite number"});
}

TEST_F(Params, InvalidMeanMolecularWeight) {
#if defined(EOS_ISOTHERMAL_GAS)
  const std::string yaml = "EoS:\n  isothermal_internal_energy: 10.\n  mean_molecular_weight: abc\n";
#else
  const std::string yaml = "EoS:\n  mean_molecular_weight: abc\n";
#endif
  expect_error(yaml, EOS_EINVAL,
               {"EoS:mean_molecular_weight = 'abc'", "not a number", "expected a positive"});
}

#if defined(EOS_ISOTHERMAL_GAS)
TEST_F(Params, IsothermalEnergyIsRequiredAndPositive) {
  expect_error("EoS:\n  mean_molecular_weight: 1\n", EOS_EINVAL,
               {"EoS:isothermal_internal_energy"});
  captured = Captured();
  expect_error("EoS:\n  isothermal_internal_energy: 0\n", EOS_EINVAL,
               {"EoS:isothermal_internal_energy = '0'", "not positive"});
  captured = Captured();
  expect_error("EoS:\n  isothermal_internal_energy: 1e300\n", EOS_EINVAL, {"too large"});
}
#endif

#if defined(EOS_PLANETARY)
TEST_F(Params, UnknownMaterialIdIsListed) {
  const int ids[2] = {0, 777};
  eos_init_options o{};
  o.material_ids = ids;
  o.num_material_ids = 2;
  EXPECT_EQ(eos_init_with_options(&o), EOS_EMATERIAL);
  EXPECT_NE(captured.message.find("777"), std::string::npos) << captured.message;
}

TEST_F(Params, UseFlagsSelectMaterials) {
  TempFile f("EoS:\n  planetary_use_idg_def: 1\n");
  ASSERT_EQ(eos_init(f.c_str()), EOS_SUCCESS) << captured.message;
  EXPECT_EQ(eoskit_eos.num_loaded, 1);
  EXPECT_TRUE(std::isfinite(gas_pressure_from_internal_energy(1.f, 1.f, eos_planetary_id_idg_def)));
  /* An ID that was not loaded gives NaN, never a plausible number. */
  EXPECT_TRUE(std::isnan(gas_pressure_from_internal_energy(1.f, 1.f,
                                                           (enum eos_planetary_material_id)555)));
  EXPECT_TRUE(std::isnan(gas_pressure_from_internal_energy(1.f, 1.f,
                                                           (enum eos_planetary_material_id)-3)));
}

TEST_F(Params, BadUseFlag) {
  expect_error("EoS:\n  planetary_use_idg_def: maybe\n", EOS_EINVAL,
               {"EoS:planetary_use_idg_def = 'maybe'", "0 or 1"}, false);
}
#endif

/* SWIFT's own parameter files load unchanged: unknown sections and keys are
 * ignored, numbers in SWIFT's notation are read. */
TEST_F(Params, SwiftParameterFileIsAccepted) {
  const std::string path = std::string(EOSKIT_TEST_DATA_DIR) + "/swift_parameter_example.yml";
  const int ids[1] = {0};
  eos_init_options o{};
  o.parameter_file = path.c_str();
  o.material_ids = ids;
  o.num_material_ids = 1;
  ASSERT_EQ(eos_init_with_options(&o), EOS_SUCCESS) << captured.message;
  EXPECT_DOUBLE_EQ(eos_internal_units()->UnitMass_in_cgs, 1.98841e43);
  EXPECT_DOUBLE_EQ(eos_internal_units()->UnitLength_in_cgs, 3.08567758e24);
  EXPECT_EQ(captured.calls, 0);
}

TEST_F(Params, DoubleInitIsAStateError) {
  ASSERT_EQ(init_from_yaml(base_eos(), mat0, 1), EOS_SUCCESS) << captured.message;
  EXPECT_EQ(eos_is_initialised(), 1);
  EXPECT_EQ(init_from_yaml(base_eos(), mat0, 1), EOS_ESTATE);
  EXPECT_NE(captured.message.find("already initialised"), std::string::npos);
  eos_clean();
  EXPECT_EQ(eos_is_initialised(), 0);
  EXPECT_EQ(init_from_yaml(base_eos(), mat0, 1), EOS_SUCCESS) << captured.message;
}

TEST_F(Params, NullOptionsIsInvalid) {
  EXPECT_EQ(eos_init_with_options(nullptr), EOS_EINVAL);
  EXPECT_EQ(captured.status, EOS_EINVAL);
}

TEST_F(Params, SilencedHandlerStillReports) {
  eos_set_error_handler(nullptr);
  EXPECT_EQ(eos_init("/nonexistent.yml"), EOS_EFILE);
  EXPECT_EQ(captured.calls, 0);
  EXPECT_NE(std::string(eos_last_error_message()).find("/nonexistent.yml"), std::string::npos);
}

TEST_F(Params, SetHandlerReturnsThePreviousOne) {
  EXPECT_EQ(eos_set_error_handler(nullptr), &capture);
  EXPECT_EQ(eos_set_error_handler(capture), nullptr);
}

TEST_F(Params, BadQuantityIsReported) {
  EXPECT_EQ(eos_internal_to_si((enum eos_quantity)99), 0.);
  EXPECT_EQ(captured.status, EOS_EINVAL);
}

/* yaml-cpp keeps the first of two equal keys and ignores the second: both
 * are errors here, naming both lines. */
TEST_F(Params, DuplicateKeyNamesBothLines) {
  expect_error(base_eos() + "InternalUnitSystem:\n  UnitMass_in_cgs: 1\n  UnitMass_in_cgs: 2\n",
               EOS_EPARSE,
               {":" + std::to_string(lines_of(base_eos()) + 3) + ": key InternalUnitSystem:UnitMass_in_cgs",
                "appears twice (first at line " + std::to_string(lines_of(base_eos()) + 2)});
}

TEST_F(Params, DuplicateSectionNamesBothLines) {
  expect_error("EoS:\n  mean_molecular_weight: 1\nSPH:\n  CFL_condition: 0.1\nEoS:\n"
               "  mean_molecular_weight: 2\n",
               EOS_EPARSE, {":5: section EoS: appears twice (first at line 1"});
}

/* InternalUnitSystem: 5 used to mean SI units silently. */
TEST_F(Params, ScalarWhereASectionIsRequired) {
  expect_error(base_eos() + "InternalUnitSystem: 5\n", EOS_EINVAL,
               {":" + std::to_string(lines_of(base_eos()) + 1) + ": InternalUnitSystem = '5'",
                "not a section"});
  captured = Captured();
  expect_error("EoS: [1, 2]\n", EOS_EINVAL, {":1: EoS = '[1, 2]' is a sequence, not a section"});
}

TEST_F(Params, UnknownEosKeyIsAnErrorWithTheClosestKnownKey) {
  const std::string eos_head = base_eos().empty() ? "EoS:\n" : base_eos();
  const std::string line = std::to_string(lines_of(eos_head) + 1);
  expect_error(eos_head + "  planetary_use_Til_granit: 1\n", EOS_EINVAL,
               {":" + line + ": unknown key EoS:planetary_use_Til_granit",
                "did you mean EoS:planetary_use_Til_granite?"},
               false);
}

TEST_F(Params, DeepNestingSaysHowDeep) {
  std::string yaml = "EoS:\n  a: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  expect_error(yaml, EOS_EPARSE, {":2: not a valid YAML parameter file: nested more than",
                                  "levels deep"});
}

TEST_F(Params, SecondDocumentIsAnError) {
  const std::string first = base_eos().empty() ? "EoS:\n  mean_molecular_weight: 1\n" : base_eos();
  expect_error(first + "---\nSPH:\n  CFL_condition: 0.1\n", EOS_EPARSE,
               {":" + std::to_string(lines_of(first) + 1) + ": a second YAML document"});
}

TEST(ParameterFile, IndexedKeysLinesAndFlowValues) {
  const eoskit::Parameters p = eoskit::Parameters::from_string(
      "A:\n  x: 1\n  s: [1, 2, {b: 3}]\n  r: &v 7\n  y: *v\n  n:\nB: [4]\nC:\n",
      "p.yml");
  EXPECT_EQ(p.sections(), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(p.keys("A"), (std::vector<std::string>{"x", "s", "r", "y", "n"}));
  EXPECT_EQ(p.line("A:s"), 3);
  EXPECT_EQ(p.line("B"), 7);
  EXPECT_EQ(p.line("A:none"), 0);
  EXPECT_EQ(p.get_double("A:y", "a number"), 7.);
  EXPECT_FALSE(p.has("A:none"));
  EXPECT_TRUE(p.has_section("C")); /* empty: no keys */
  EXPECT_THROW(p.has_section("B"), eoskit::Error);
  EXPECT_THROW(p.get_double("A:n", "a number"), eoskit::Error); /* no value */
  const auto e = p.entries();
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[1], std::make_pair(std::string("A:s"), std::string("[1, 2, {b: 3}]")));
  EXPECT_EQ(e[5], std::make_pair(std::string("B"), std::string("[4]")));
  EXPECT_EQ(e[6], std::make_pair(std::string("C"), std::string("")));
  /* A large file: every key is found (the index is a hash map). */
  std::string big = "S:\n";
  for (int i = 0; i < 20000; ++i) big += "  k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const eoskit::Parameters q = eoskit::Parameters::from_string(big, "big.yml");
  for (int i = 0; i < 20000; i += 997)
    EXPECT_EQ(q.get_double("S:k" + std::to_string(i), "n"), double(i));
  EXPECT_EQ(q.line("S:k19999"), 20001);
}

/* The last file parsed is kept (eoskit info initialises 41 times); a file
 * that changes is read again. */
TEST(ParameterFile, ARepeatedFileIsParsedOnceAndAChangedOneAgain) {
  TempFile f("A:\n  x: 1\n");
  const eoskit::Parameters a = eoskit::Parameters::from_file(f.path());
  EXPECT_EQ(a.get_double("A:x", "n"), 1.);
  const eoskit::Parameters b = eoskit::Parameters::from_file(f.path());
  EXPECT_EQ(b.get_double("A:x", "n"), 1.);
  std::ofstream(f.path()) << "A:\n  x: 2\n";
  EXPECT_EQ(eoskit::Parameters::from_file(f.path()).get_double("A:x", "n"), 2.);
  std::ofstream(f.path()) << "A:\n  x: 333\n";
  EXPECT_EQ(eoskit::Parameters::from_file(f.path()).get_double("A:x", "n"), 333.);
  EXPECT_EQ(a.get_double("A:x", "n"), 1.); /* a parsed set never changes */
  try {
    eoskit::Parameters::from_file("/");
    FAIL() << "a directory was read";
  } catch (const eoskit::Error &e) {
    EXPECT_NE(std::string(e.what()).find("/: cannot read the parameter file (a directory)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ParameterFile, UnknownKeysAndSuggestions) {
  const eoskit::Parameters p = eoskit::Parameters::from_string(
      "SPH:\n  resolution_etta: 1\n  CFL_condition: 0.1\n  minimal_temperature: 100\n",
      "p.yml");
  const auto u = p.unknown_keys("SPH", {"resolution_eta", "CFL_condition", "h_max"});
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].key, "SPH:resolution_etta");
  EXPECT_EQ(u[0].line, 2);
  EXPECT_EQ(u[0].suggestion, "SPH:resolution_eta");
  EXPECT_EQ(u[1].key, "SPH:minimal_temperature");
  EXPECT_EQ(u[1].suggestion, "");
  EXPECT_EQ(eoskit::Parameters::closest("planetary_use_til_GRANIT",
                                        {"planetary_use_Til_iron", "planetary_use_Til_granite"}),
            "planetary_use_Til_granite");
  EXPECT_EQ(eoskit::Parameters::closest("xyz", {"planetary_use_Til_iron"}), "");
}

/* Every key the modules read is known, in every build; a misspelt one is an
 * error naming its line and the key meant. */
TEST(ParameterFile, EosKeysComeFromTheRegistryAndTheModules) {
  const auto &k = eoskit::known_eos_keys();
  for (const char *key : {"isothermal_internal_energy", "mean_molecular_weight",
                          "planetary_use_Til_granite", "planetary_SESAME_iron_table_file",
                          "planetary_Til_custom_3_param_file", "planetary_custom_9_table_file",
                          "planetary_use_custom_0", "table_cache_directory",
                          "barotropic_core_density"})
    EXPECT_NE(std::find(k.begin(), k.end(), key), k.end()) << key;
  EXPECT_EQ(std::find(k.begin(), k.end(), "planetary_Til_iron_param_file"), k.end());
  EXPECT_EQ(std::find(k.begin(), k.end(), "planetary_Til_iron_table_file"), k.end());
  const eoskit::Parameters p = eoskit::Parameters::from_string(
      "EoS:\n  mean_molecular_weight: 1\n  planetary_use_Til_granit: 1\n  other: 2\n", "t.yml");
  try {
    eoskit::check_eos_keys(p);
    FAIL() << "accepted";
  } catch (const eoskit::Error &e) {
    EXPECT_EQ(e.status(), EOS_EINVAL);
    EXPECT_NE(std::string(e.what()).find("t.yml:3: unknown key EoS:planetary_use_Til_granit "
                                         "(did you mean EoS:planetary_use_Til_granite?); 1 "
                                         "more unknown EoS: key after it"),
              std::string::npos)
        << e.what();
  }
}

TEST(Strerror, EveryCodeHasADescription) {
  for (int s = EOS_SUCCESS; s <= EOS_ESTATE; ++s)
    EXPECT_STRNE(eos_strerror(s), "unknown error code") << s;
  EXPECT_STREQ(eos_strerror(12345), "unknown error code");
}

}  // namespace
