/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: eos_init_with_options() and eos_clean() from several threads
 * (every configuration).  Of concurrent initialisations exactly one
 * succeeds and the others return EOS_ESTATE; eos_clean() waits for an
 * initialisation in progress. */
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "eos.h"
#include "eoskit_config.h"
#include "test_util.hpp"

using eoskit::test::TempFile;

namespace {

/* A parameter file and (planetary) a material that takes some milliseconds
 * to build, so that the initialisations overlap. */
struct InitInputs {
  TempFile params{"InternalUnitSystem:\n  UnitMass_in_cgs: 1e3\n  UnitLength_in_cgs: 1e2\n"
                  "  UnitVelocity_in_cgs: 1e2\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n"
#if defined(EOS_ISOTHERMAL_GAS)
                  "EoS:\n  isothermal_internal_energy: 2.5\n"
#endif
  };
  int ids[2] = {0, 101};
  eos_init_options options() const {
    eos_init_options o{};
    o.parameter_file = params.c_str();
#if defined(EOS_PLANETARY)
    o.material_ids = ids;
    o.num_material_ids = 2;
#endif
    return o;
  }
};

/* n threads released together call eos_init_with_options; their statuses. */
std::vector<int> concurrent_inits(const InitInputs &s, int n) {
  std::atomic<int> ready{0};
  std::vector<int> status(n, -1);
  std::vector<std::thread> threads;
  for (int k = 0; k < n; ++k)
    threads.emplace_back([&, k] {
      const eos_init_options o = s.options();
      ++ready;
      while (ready.load() < n) std::this_thread::yield();
      status[k] = eos_init_with_options(&o);
    });
  for (auto &t : threads) t.join();
  return status;
}

class InitThreads : public eoskit::test::CleanEos {};

TEST_F(InitThreads, ExactlyOneOfConcurrentInitsSucceeds) {
  const InitInputs s;
  for (int round = 0; round < 5; ++round) {
    const std::vector<int> status = concurrent_inits(s, 4);
    int ok = 0, busy = 0;
    for (int st : status) {
      ok += st == EOS_SUCCESS;
      busy += st == EOS_ESTATE;
    }
    EXPECT_EQ(ok, 1) << "round " << round;
    EXPECT_EQ(busy, 3) << "round " << round;
    EXPECT_TRUE(eos_is_initialised());
    /* The one that succeeded set the units of the parameter file. */
    EXPECT_DOUBLE_EQ(eos_internal_units()->UnitMass_in_cgs, 1e3);
    eos_clean();
    EXPECT_FALSE(eos_is_initialised());
  }
}

/* eos_clean() racing an initialisation leaves either nothing or a whole
 * initialised EoS, never half of one; afterwards a clean init succeeds. */
TEST_F(InitThreads, CleanDuringInitIsSerialised) {
  const InitInputs s;
  for (int round = 0; round < 5; ++round) {
    std::atomic<bool> go{false};
    int status = -1;
    std::thread init([&] {
      const eos_init_options o = s.options();
      while (!go.load()) std::this_thread::yield();
      status = eos_init_with_options(&o);
    });
    std::thread clean([&] {
      while (!go.load()) std::this_thread::yield();
      eos_clean();
    });
    go = true;
    init.join();
    clean.join();
    EXPECT_EQ(status, EOS_SUCCESS);
    if (eos_is_initialised()) {
      EXPECT_DOUBLE_EQ(eos_internal_units()->UnitMass_in_cgs, 1e3);
    }
    eos_clean();
    const eos_init_options o = s.options();
    ASSERT_EQ(eos_init_with_options(&o), EOS_SUCCESS) << eos_last_error_message();
    eos_clean();
  }
}

}  // namespace
