/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit benchmark: the cost and accuracy of self-gravity as N grows.
 *
 * For each N (Plummer spheres, G = M = a = 1, epsilon = 1e-3 a) it times the
 * octree (best of --repeats runs, OpenMP threads as configured) and compares
 * its accelerations with direct summation on 1000 random particles; it
 * prints one row per N and, with --tsv, writes them for
 * bench/gravity/plot_gravity.py (time per step against N, doc/gravity.md).
 * Usage: eoskit_gravity_bench [--n N1,N2,...] [--theta T] [--repeats R] [--tsv FILE] */
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gravity/gravity.hpp"
#include "gravity/plummer.hpp"

namespace grav = eoskit::gravity;

int main(int argc, char **argv) {
  std::vector<int> ns = {10000, 30000, 100000, 300000, 1000000};
  double theta = 0.5;
  int repeats = 3;
  std::string tsv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--n" && i + 1 < argc) {
      ns.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) ns.push_back(std::atoi(t.c_str()));
    } else if (a == "--theta" && i + 1 < argc) {
      theta = std::atof(argv[++i]);
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--tsv" && i + 1 < argc) {
      tsv = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--n N1,N2,...] [--theta T] [--repeats R] [--tsv FILE]\n",
                   argv[0]);
      return 2;
    }
  }
  FILE *out = tsv.empty() ? nullptr : std::fopen(tsv.c_str(), "w");
  if (!tsv.empty() && !out) {
    std::perror(tsv.c_str());
    return 1;
  }
  if (out)
    std::fprintf(out, "N\tthreads\ttheta\tseconds\tns_per_particle\tinteractions_per_particle\t"
                      "err_p50\terr_p99\terr_max\n");
  std::printf("gravity, Plummer spheres, theta %.2f, %d threads, best of %d\n", theta,
              omp_get_max_threads(), repeats);
  std::printf("%9s %10s %14s %14s %10s %10s %10s\n", "N", "seconds", "ns/particle",
              "interactions", "err p50", "err p99", "err max");
  for (int n : ns) {
    const grav::PlummerSphere ps = grav::plummer_sphere(n, 1., 1., 1., 1);
    grav::Settings s;
    s.G = 1;
    s.theta = theta;
    s.epsilon = 1e-3;
    double best = HUGE_VAL;
    grav::Result tree;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      tree = grav::accelerations(ps.x, ps.m, s);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::mt19937 rng(5);
    std::vector<int> sample;
    for (int k = 0; k < std::min(n, 1000); ++k) sample.push_back(int(rng() % n));
    const grav::Result direct = grav::accelerations_direct(ps.x, ps.m, s, sample);
    std::vector<double> err;
    for (int i : sample) {
      double d2 = 0, a2 = 0;
      for (int k = 0; k < 3; ++k) {
        d2 += (tree.a[i][k] - direct.a[i][k]) * (tree.a[i][k] - direct.a[i][k]);
        a2 += direct.a[i][k] * direct.a[i][k];
      }
      err.push_back(std::sqrt(d2 / a2));
    }
    std::sort(err.begin(), err.end());
    auto pct = [&](double p) { return err[std::min(err.size() - 1, size_t(p * (err.size() - 1)))]; };
    const double inter = double(tree.multipole_interactions + tree.pair_interactions) / n;
    std::printf("%9d %10.4f %14.1f %14.0f %10.2e %10.2e %10.2e\n", n, best, 1e9 * best / n, inter,
                pct(0.5), pct(0.99), err.back());
    if (out)
      std::fprintf(out, "%d\t%d\t%g\t%.6g\t%.6g\t%.6g\t%.4g\t%.4g\t%.4g\n", n, omp_get_max_threads(),
                   theta, best, 1e9 * best / n, inter, pct(0.5), pct(0.99), err.back());
  }
  if (out && std::fclose(out) != 0) {
    std::perror(tsv.c_str());
    return 1;
  }
  return 0;
}
