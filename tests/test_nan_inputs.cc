/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: a NaN input gives NaN, for every function of every family
 * of the configured EoS (doc/stress.md, "NaN inputs"), so that a host
 * code's NaN is never hidden behind a number; the same calls with the NaN
 * replaced by a number give a finite answer.  Planetary: the ideal gas,
 * every Tillotson preset, and synthetic HM80 and SESAME-style tables. */
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <string>
#include <vector>

#include "eos.h"
#include "eos/functions.hpp"
#include "equation_of_state.h"
#include "test_util.hpp"

using eoskit::test::TempDir;

namespace {

const float kNaN = NAN;
/* Numbers to pair with a NaN: typical, zero, negative, extreme, infinite. */
const float kOthers[] = {1.f, 1e3f, 1e7f, 0.f, -1.f, 1e-30f, FLT_MAX, INFINITY, -INFINITY};

/* NaN in either input of every function, and in each of the four inputs of
 * rho(P, u), gives NaN for material id; the same inputs without NaN give a
 * finite answer (for the finite ones). */
void expect_nan_propagates(int id) {
  long bad = 0;
  for (const eoskit::Function &f : eoskit::functions)
    for (float x : kOthers) {
      const float r1 = f.call(kNaN, x, 1e3f, id), r2 = f.call(x, kNaN, 1e3f, id);
      if ((!std::isnan(r1) || !std::isnan(r2)) && bad++ < 20)
        ADD_FAILURE() << "material " << id << ": " << f.label << " of (NaN, " << x << ") = " << r1
                      << ", of (" << x << ", NaN) = " << r2;
      if (std::isfinite(x) && x > 0.f) {
        const float r = f.call(x, x, x, id);
        if (!std::isfinite(r) && f.inputs != eoskit::Inputs::P_u && bad++ < 20)
          ADD_FAILURE() << "material " << id << ": " << f.label << " of (" << x << ", " << x
                        << ") = " << r;
      }
    }
#if defined(EOS_PLANETARY)
  const auto mat = (enum eos_planetary_material_id)id;
  const float args[4] = {1e5f, 1e6f, 1e3f, 1e3f};
  for (int k = 0; k < 4; ++k) {
    float a[4] = {args[0], args[1], args[2], args[3]};
    a[k] = kNaN;
    const float r = gas_density_from_pressure_and_internal_energy(a[0], a[1], a[2], a[3], mat);
    if (!std::isnan(r) && bad++ < 20)
      ADD_FAILURE() << "material " << id << ": rho(P, u) with NaN argument " << k << " = " << r;
  }
#endif
  EXPECT_EQ(bad, 0) << "material " << id;
}

class NanInputs : public eoskit::test::CleanEos {};

#if defined(EOS_PLANETARY)

TEST_F(NanInputs, EveryFunctionOfEveryFamily) {
  TempDir d;
  std::ofstream(d.file("sesame.txt")) << eoskit::test::ideal_gas_sesame_text(20240101);
  std::ofstream(d.file("hm80.txt")) << eoskit::test::smooth_hm80_text(20230710, -5, 5, 9, 20);
  const std::vector<int> ids = {0, 100, 101, 102, 103, 104, 202, 900};
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  planetary_custom_0_table_file: " +
                                             d.file("sesame.txt") +
                                             "\n  planetary_HM80_rock_table_file: " +
                                             d.file("hm80.txt") + "\n",
                                         ids.data(), ids.size()),
            EOS_SUCCESS)
      << eos_last_error_message();
  for (int id : ids) expect_nan_propagates(id);
}

#else

TEST_F(NanInputs, EveryFunction) {
#if defined(EOS_ISOTHERMAL_GAS)
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  isothermal_internal_energy: 3\n"), EOS_SUCCESS)
      << eos_last_error_message();
#else
  ASSERT_EQ(eos_init(nullptr), EOS_SUCCESS) << eos_last_error_message();
#endif
  expect_nan_propagates(0);
}

#endif

}  // namespace
