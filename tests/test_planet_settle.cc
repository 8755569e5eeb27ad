// SPDX-License-Identifier: LGPL-3.0-or-later
/* eoskit tests: a planet of `eoskit planet` settled in the SPH driver (issue
 * 14 item 3).  The Tillotson Earth-like planet of examples/Planets/earth_like.yml
 * (iron core 100, granite mantle 101, T = K rho^2), placed as equal-mass
 * particles, run with self-gravity and no external help (no damping, no
 * entropy fixing) for SETTLE_CROSSINGS sound-crossing times
 * t_sc = integral dr / c_s.  At every crossing the particles are compared
 * with the profile (planet::radial_match: median |rho_SPH / rho_profile - 1|
 * without the outer smoothing length, rms speed / v_esc); the test asserts
 * the last.  EOSKIT_SETTLE_N sets the particle count (default 3000). */
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "eos.h"
#include "planet/config.hpp"
#include "planet/particles.hpp"
#include "planet/profile.hpp"
#include "sph/driver.hpp"

namespace eoskit {
namespace {

constexpr double kCrossings = 10.;     /* the run: 10 t_sc (doc/planets.md: the series) */
constexpr double kMaxMedian = 0.02;    /* the 2 % */
constexpr double kMaxRmsSpeed = 0.005; /* of v_esc (0.8e-2 at 2 t_sc: it must decay) */

TEST(PlanetSettle, EarthLikePlanetSettlesToItsProfile) {
  if (sph::hydro_dimension != 3) GTEST_SKIP() << "self-gravity needs a 3D build";
  const int ids[] = {100, 101};
  eos_init_options o{};
  o.material_ids = ids;
  o.num_material_ids = 2;
  ASSERT_EQ(eos_init_with_options(&o), EOS_SUCCESS) << eos_last_error_message();
  planet::PlanetFile f =
      planet::read_planet_file(EOSKIT_SOURCE_DIR "/examples/Planets/earth_like.yml");
  planet::bind_relations(f);
  const planet::Profile prof = planet::make_profile(f.bodies[0].spec);
  const double t_sc = planet::sound_crossing_time(prof);

  size_t N = 3000;
  if (const char *e = std::getenv("EOSKIT_SETTLE_N")) N = (size_t)std::atof(e);
  planet::ParticleOptions po;
  po.number = N;
  const planet::Particles pp = planet::place_particles(prof, po);
  io::ParticleSet p;
  for (size_t i = 0; i < pp.size(); ++i) {
    p.x.push_back(pp.x[i]);
    p.v.push_back({0., 0., 0.});
    p.m.push_back(pp.m[i]);
    p.h.push_back(pp.h[i]);
    p.u.push_back(pp.u[i]);
    p.id.push_back((long long)i + 1);
    p.mat_id.push_back(pp.mat_id[i]);
  }
  io::SimHeader header;
  header.dimension = 3;
  header.periodic = false;

  sph::RunConfig c;                      /* SI internal units */
  c.time_end = kCrossings * t_sc;
  c.dt_max = 0.1 * t_sc;
  c.dt_min = 1e-6 * t_sc;
  c.sph.cfl = 0.2;                       /* SWIFT's planetary examples */
  c.snapshot_first = 0.;
  c.snapshot_delta = t_sc;               /* a measurement at every crossing */
  c.quiet = true;
  c.gravity.enabled = true;
  c.gravity.G = planet::newton_G;        /* the profile's G */
  c.gravity.eta = 0.025;
  c.gravity.theta = 0.5;
  c.gravity.epsilon = 0.02 * planet::R_earth;

  std::vector<planet::RadialMatch> series;
  std::vector<double> times;
  const sph::RunSummary s = sph::run(
      p, header, c, std::cerr,
      [&](const std::string &, const io::ParticleSet &q, const io::SimHeader &h) {
        series.push_back(planet::radial_match(prof, q.x, q.v, q.m, q.rho, q.h, q.mat_id));
        times.push_back(h.time);
      });
  ASSERT_EQ(series.size(), (size_t)kCrossings + 1);
  std::printf("measured: settling %zu particles of the Earth-like planet, t_sc = %.1f s, "
              "v_esc = %.0f m/s, %ld steps, |dE/E| = %.2g:\n",
              p.size(), t_sc, series[0].v_esc, s.steps, s.energy_error);
  for (size_t k = 0; k < series.size(); ++k)
    std::printf("  t = %4.1f t_sc: median |drho/rho| %.4f (p95 %.4f, bias %+.4f, %zu inside R - h), "
                "rms speed %.3g m/s = %.2e v_esc\n",
                times[k] / t_sc, series[k].median, series[k].p95, series[k].bias,
                series[k].count, series[k].rms_speed, series[k].rms_speed / series[k].v_esc);
  const planet::RadialMatch &end = series.back();
  EXPECT_GT(end.count, p.size() / 2);
  EXPECT_LE(end.median, kMaxMedian);
  EXPECT_LT(end.rms_speed, kMaxRmsSpeed * end.v_esc);
  eos_clean();
}

}  // namespace
}  // namespace eoskit
