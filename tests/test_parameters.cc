/* eoskit tests: parameter files, units and the error handler, with every
 * error path provoked on purpose (GSL-style). */
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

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
  expect_error("EoS:\n  other: 1\n", EOS_EINVAL, {"EoS:isothermal_internal_energy"});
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

TEST(Strerror, EveryCodeHasADescription) {
  for (int s = EOS_SUCCESS; s <= EOS_ESTATE; ++s)
    EXPECT_STRNE(eos_strerror(s), "unknown error code") << s;
  EXPECT_STREQ(eos_strerror(12345), "unknown error code");
}

}  // namespace
