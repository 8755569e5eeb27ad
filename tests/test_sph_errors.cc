/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the SPH driver's error paths -- a bad state, a time step
 * below dt_min, a clock that cannot advance, absurd snapshot times, far-off
 * positions -- each stopping with a message that names the particle or the
 * key and the cause. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli/sph_command.hpp"
#include "eos/error.hpp"
#include "sph/driver.hpp"
#include "sph/neighbours.hpp"
#include "sph_test_util.hpp"

using namespace eoskit;
using namespace eoskit::sph;
using namespace eoskit::test;

namespace {
/* The message of the error (EOS_EDOM) a short run of p must stop with. */
std::string run_error(io::ParticleSet &p, io::SimHeader &hd, RunConfig c = quiet_config(0.01)) {
  try {
    run(p, hd, c, std::cerr, nullptr);
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EDOM) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the run did not stop";
  return "";
}
}  // namespace

TEST(SphDriver, NanStopsTheRunNamingTheParticle) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 41);
  p.u[5] = std::nan("");
  p.id[5] = 4242;
  const std::string m = run_error(p, hd);
  EXPECT_NE(m.find("particle 5 (ID 4242, MaterialID 0)"), std::string::npos) << m;
  EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
  EXPECT_NE(m.find("u = nan"), std::string::npos) << m;
}

TEST(SphDriver, InfiniteVelocityInTheIcsIsCaught) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 43);
  p.v[7][0] = INFINITY;
  const std::string m = run_error(p, hd);
  EXPECT_NE(m.find("initial conditions: particle 7 (ID 8, MaterialID 0)"), std::string::npos)
      << m;
  EXPECT_NE(m.find("v = (inf, "), std::string::npos) << m;
}

/* A NaN h is reported with the particle's state before density() sees it. */
TEST(SphDriver, NonFiniteSmoothingLengthNamesTheParticle) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 45);
  p.h[3] = std::nan("");
  const std::string m = run_error(p, hd);
  EXPECT_NE(m.find("initial conditions: particle 3 (ID 4, MaterialID 0)"), std::string::npos)
      << m;
  EXPECT_NE(m.find("h = nan"), std::string::npos) << m;
  EXPECT_NE(m.find("not computed yet"), std::string::npos) << m;
}

#if defined(EOS_PLANETARY)
/* A MaterialID that was not loaded evaluates to NaN: the first check stops it. */
TEST(SphDriver, UnloadedMaterialStopsTheRun) {
  ensure_eos(); /* material 0 only */
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 49);
  p.mat_id[9] = 101;
  const std::string m = run_error(p, hd);
  EXPECT_NE(m.find("initial conditions: particle 9 (ID 10, MaterialID 101)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("P = nan"), std::string::npos) << m;
}
#endif

/* The trial's segfault: one particle at u = 1e35 in an otherwise normal box.
 * Its sound speed (~1e17) asks for a step of ~1e-19, far below dt_min: the
 * run stops before the first step, naming the particle and the cause, as
 * SWIFT's does (it used to go on at dt_min and blow the neighbour grid). */
TEST(SphDriver, HugeEnergyIsRefusedBeforeTheFirstStep) {
  ensure_eos();
#if defined(EOS_ISOTHERMAL_GAS)
  GTEST_SKIP() << "u is fixed by EoS:isothermal_internal_energy in this build";
#endif
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 61);
  p.u[17] = 1e35;
  const std::string m = run_error(p, hd);
  EXPECT_EQ(m.find("sph: initial conditions: particle 17 (ID 18, MaterialID 0) needs a time "
                   "step of "),
            0u)
      << m;
  EXPECT_NE(m.find("below TimeIntegration:dt_min = 1e-12"), std::string::npos) << m;
  EXPECT_NE(m.find("its own sound speed c_s = "), std::string::npos) << m;
  EXPECT_NE(m.find("u = 1e+35) sets the signal velocity"), std::string::npos) << m;
}

/* A particle at 1e300 (or 1e8 with a coarse dt_min): its neighbours' step
 * is set by the approach speed; the message names the fastest particle. */
TEST(SphDriver, HugeVelocityNamesTheFastestParticle) {
  ensure_eos();
  for (double v : {1e300, 1e8}) {
    io::SimHeader hd;
    io::ParticleSet p = random_box(hd, 47);
    for (size_t i = 0; i < p.size(); ++i) p.id[i] = 1000 + 3 * (long long)i;
    const size_t fast = p.size() / 2;
    p.v[fast][0] = v;
    RunConfig c = quiet_config(0.01);
    c.dt_min = 1e-7;
    const std::string m = run_error(p, hd, c);
    EXPECT_NE(m.find("needs a time step of"), std::string::npos) << m;
    std::ostringstream who;
    who << "the fastest particle is " << fast << " (ID " << 1000 + 3 * fast
        << ", MaterialID 0): |v| = " << v;
    EXPECT_NE(m.find(who.str()), std::string::npos) << m;
  }
}

/* A fast particle that does not stop the run makes it slow (the trial's
 * 3017 h ETA): the progress line names the particle that sets dt and its
 * signal velocity. */
TEST(SphDriver, ProgressNamesTheParticleThatSetsDt) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 47);
  for (size_t i = 0; i < p.size(); ++i) p.id[i] = 1000 + 3 * (long long)i;
  const double v = 1e3;
  p.v[p.size() / 2][0] = v;
  RunConfig c = quiet_config(0.01);
  c.quiet = false;
  c.progress_interval = 0.;
  c.max_steps = 2;
  std::ostringstream progress;
  EXPECT_EQ(run(p, hd, c, progress, nullptr).steps, 2);
  const std::string out = progress.str();
  const size_t at = out.find("[sph] step 2 ");
  ASSERT_NE(at, std::string::npos) << out;
  size_t index = 0;
  long long id = 0;
  double v_sig = 0.;
  ASSERT_EQ(std::sscanf(out.c_str() + out.find("(particle ", at), "(particle %zu, ID %lld: v_sig %lf)",
                        &index, &id, &v_sig),
            3)
      << out;
  ASSERT_LT(index, p.size());
  EXPECT_EQ(id, p.id[index]) << out;
  EXPECT_GT(v_sig, v) << out; /* set by the approach of the fast particle */
}

/* A state that goes bad during the run is caught at that step: the writer
 * of the snapshot at t = 0.005 poisons one particle's u. */
TEST(SphDriver, StateGoingBadDuringTheRunStopsAtThatStep) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 47);
  RunConfig c = quiet_config(0.01);
  c.write_snapshots = true;
  c.snapshot_first = 0.;
  c.snapshot_delta = 0.005;
  long writes = 0;
  try {
    run(p, hd, c, std::cerr,
        [&](const std::string &, const io::ParticleSet &, const io::SimHeader &h) {
          ++writes;
          if (h.time > 0.) p.u[33] = std::nan("");
        });
    FAIL() << "the run did not stop";
  } catch (const Error &e) {
    const std::string m = e.what();
    EXPECT_EQ(e.status(), EOS_EDOM);
    long step = -1;
    ASSERT_EQ(std::sscanf(m.c_str(), "sph: step %ld (after the drift)", &step), 1) << m;
    EXPECT_GE(step, 2) << m;
    EXPECT_NE(m.find("particle 33 (ID 34, MaterialID 0) has a non-finite state"),
              std::string::npos)
        << m;
  }
  EXPECT_EQ(writes, 2);
}

/* The trial's hang: t = 1e10 has a resolution of 1.9e-6, so a step of
 * dt_max = 1e-7 leaves t unchanged.  Refused before the run. */
TEST(SphDriver, StepsBelowTheResolutionOfTimeAreRefused) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 63);
  RunConfig c = quiet_config(0.);
  c.time_begin = 1e10;
  c.time_end = 10000000001.;
  c.dt_max = 1e-7;
  c.dt_min = 0.;
  try {
    run(p, hd, c, std::cerr, nullptr);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EINVAL);
    EXPECT_NE(std::string(e.what()).find("TimeIntegration:dt_max = 1e-07 is below the "
                                         "resolution of t near 1e+10 (1.90734863e-06"),
              std::string::npos)
        << e.what();
  }
  c.dt_max = 0.;
  c.dt_min = 1e-9;
  try {
    run(p, hd, c, std::cerr, nullptr);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("TimeIntegration:dt_min = 1e-09 is below"),
              std::string::npos)
        << e.what();
  }
  /* The default dt_min follows the resolution: the run advances. */
  c.dt_min = 0.;
  c.max_steps = 2;
  const RunSummary s = run(p, hd, c, std::cerr, nullptr);
  EXPECT_EQ(s.steps, 2);
  EXPECT_GT(s.time_end, 1e10);
}

/* The trial's other hang: time_first 0, delta_time 1e-300, time_begin 1.
 * The first snapshot after time_begin is computed, not stepped to; a
 * delta_time below dt_min (or one giving over a million snapshots) is refused. */
TEST(SphDriver, SnapshotTimesAreCheckedAndFoundDirectly) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 65);
  RunConfig c = quiet_config(0.);
  c.time_begin = 1000.;
  c.time_end = 1000.0025;
  c.dt_min = 1e-9;
  c.write_snapshots = true;
  c.snapshot_first = 0.;
  c.snapshot_delta = 1e-300;
  EXPECT_THROW(
      {
        try {
          run(p, hd, c, std::cerr, nullptr);
        } catch (const Error &e) {
          EXPECT_NE(std::string(e.what()).find("Snapshots:delta_time = 1e-300 is below "
                                               "TimeIntegration:dt_min = 1e-09"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      Error);
  c.snapshot_delta = 2e-9;
  EXPECT_THROW(run(p, hd, c, std::cerr, nullptr), Error); /* 1.25 million snapshots */
  c.snapshot_delta = 1e-3;
  std::vector<double> times;
  run(p, hd, c, std::cerr,
      [&](const std::string &, const io::ParticleSet &, const io::SimHeader &h) {
        times.push_back(h.time);
      });
  ASSERT_EQ(times.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(times[k], 1000. + 1e-3 * k, 1e-9) << k;
}

/* A particle far outside the periodic box is wrapped exactly (x - L
 * floor(x / L) lost it outside the box, and the grid then read past its
 * cells); the grid itself refuses a position outside the box. */
TEST(SphDriver, FarOffPositionsAreWrappedIntoThePeriodicBox) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 67);
  /* 1e20 wraps to a multiple of the box width; the other one must not
   * land on the same point (in 1D two particles there would coincide). */
  p.x[5][0] = 1e20;
  p.x[6][0] = -3.3e5 - 0.375;
  RunConfig c = quiet_config(0.01);
  c.max_steps = 1;
  run(p, hd, c, std::cerr, nullptr);
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < D; ++d) {
      ASSERT_GE(p.x[i][d], 0.) << i;
      ASSERT_LT(p.x[i][d], hd.box[d]) << i;
    }
  CellGrid grid;
  std::vector<Vec3> x = {{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}};
  Domain dom = domain_of(hd);
  try {
    grid.build(x, dom, 0.1);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("particle 1 lies outside the periodic box"),
              std::string::npos)
        << e.what();
  }
}

/* A density failure says when it happened and which particles are extreme. */
TEST(SphDriver, DensityFailureNamesTheTimeAndTheExtremes) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 69);
  for (auto &h : p.h) h *= 0.1; /* far from the eta target */
  RunConfig c = quiet_config(0.01);
  c.sph.max_h_iterations = 1;
  try {
    run(p, hd, c, std::cerr, nullptr);
    FAIL() << "accepted";
  } catch (const Error &e) {
    const std::string m = e.what();
    EXPECT_EQ(e.status(), EOS_ENOCONV);
    EXPECT_EQ(m.find("sph: initial conditions: the smoothing length of particle "), 0u) << m;
    EXPECT_NE(m.find("did not converge in 1 iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("; the fastest particle is "), std::string::npos) << m;
  }
}

/* A periodic run needs a box: a zero box size (WoMa's "no box") is refused
 * for periodic runs only. */
TEST(SphDriver, PeriodicRunNeedsABox) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 71);
  hd.box = {0., 0., 0.};
  try {
    run(p, hd, quiet_config(0.01), std::cerr, nullptr);
    FAIL() << "accepted";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("the run is periodic but the box size along axis 0 is 0"),
              std::string::npos)
        << e.what();
  }
  hd.periodic = false;
  RunConfig c = quiet_config(0.01);
  c.max_steps = 1;
  EXPECT_EQ(run(p, hd, c, std::cerr, nullptr).steps, 1);
}

/* A SWIFT file: one warning for the sections eoskit sph does not implement
 * (Gravity would change a SWIFT run), one for the unused keys of the
 * sections it reads, with the key meant for a misspelling.  Both come before
 * the ICs are read (missing here, so the run stops after them). */
TEST(SphCli, IgnoredSectionsAndKeysAreWarnedOnce) {
  TempFile params(
      "MetaData:\n  run_name: w\nCosmology:\n  h: 0.7\nScheduler:\n  max_top_level_cells: 8\n"
      "SPH:\n  resolution_etta: 1.2\n  minimal_temperature: 100\nTimeIntegration:\n"
      "  time_end: 1\nFOF:\n  basename: fof\nInitialConditions:\n"
      "  file_name: /nonexistent/ics.hdf5\n");
  std::ostringstream out, err;
  cli::SphCliOptions o;
  o.quiet = true;
  EXPECT_EQ(cli::run_sph(params.path(), o, out, err), 1);
  const std::string e = err.str();
  EXPECT_NE(e.find("eoskit sph: warning: " + params.path() +
                   ": sections eoskit sph does not implement are ignored: Cosmology (line 3), "
                   "FOF (line 12)\n"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(": keys eoskit sph does not use are ignored: SPH:resolution_etta (line 8: "
                   "did you mean SPH:resolution_eta?), SPH:minimal_temperature (line 9)\n"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("/nonexistent/ics.hdf5"), std::string::npos) << e;
  ensure_eos();
}
