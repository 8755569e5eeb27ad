/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit speed benchmark (bench/speed): ns per call of the planetary kernels
 * against SWIFT's algorithms (reference/swift_reference.hpp: the SWIFT column,
 * ratio SWIFT / eoskit, SLOWER below 1), the fast inverses against the
 * sampling paths they replaced, the O(1) SESAME lookups against the direct method (SWIFT's binary
 * searches, sesame.h *_direct) measured side by side in the same run, the
 * batch API against the scalar loop, and initialisation times.
 *
 *   eoskit_speed_bench [--tables DIR] [--repeats N] [--n N]
 *
 * Timing: per-thread CPU time (CLOCK_THREAD_CPUTIME_ID, so time the thread
 * spends preempted by other processes on a shared machine is not counted);
 * each figure is the median of --repeats runs, and the runs of the two
 * sides of a ratio are interleaved (A B A B ...) so that both see the same
 * machine state.  Inputs are random states in random order, within the
 * tables and 5 % beyond them (the worst case for the branch predictor).
 * Every fast path is also checked against its reference (bit-for-bit) and
 * the number of differing results is printed. */
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "equation_of_state.h"
#include "equation_of_state/planetary/batch.h"
#include "equation_of_state/planetary/builders.hpp"
#include "swift_reference.hpp"

namespace {

double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}
double wall_ms() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

volatile float g_sink;

struct Inputs {
  std::vector<float> rho, u;
  std::vector<int> mat;
};

/* ns per element of f over the inputs, interleaved with g; returns both. */
std::pair<double, double> time_pair(const std::function<float(size_t)> &fa,
                                    const std::function<float(size_t)> &fb, size_t n,
                                    int repeats) {
  std::vector<double> ta, tb;
  for (int r = 0; r < repeats; ++r) {
    for (int side = 0; side < 2; ++side) {
      const auto &f = side ? fb : fa;
      const double t0 = cpu_ns();
      const float s = f(n);
      const double t1 = cpu_ns();
      g_sink = s;
      (side ? tb : ta).push_back((t1 - t0) / n);
    }
  }
  return {median(ta), median(tb)};
}

/* A loop of scalar calls, summed so that nothing is optimised away. */
template <class F>
std::function<float(size_t)> scalar_loop(const Inputs &in, F f) {
  return [&in, f](size_t n) {
    float s = 0;
    for (size_t k = 0; k < n; ++k) s += f(in.rho[k], in.u[k]);
    return s;
  };
}

/* Random (rho, u) of a SESAME-style table: cells uniform in index space, 5 %
 * of the points 0.5 e-folds beyond the rows' and the density range. */
Inputs sesame_inputs(const SESAME_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  for (size_t k = 0; k < n; ++k) {
    const int i = g() % (m.num_rho - 1), j = g() % (m.num_T - 1);
    float lr = m.log_rho[i] + U(g) * (m.log_rho[i + 1] - m.log_rho[i]);
    const float *row = m.log_u + (size_t)i * m.num_T;
    float lu = row[j] + U(g) * (row[j + 1] - row[j]);
    if (U(g) < 0.05f) lu += U(g) - 0.5f;
    if (U(g) < 0.05f) lr += U(g) - 0.5f;
    in.rho.push_back(std::exp(lr));
    in.u.push_back(std::exp(lu));
  }
  return in;
}

Inputs hm80_inputs(const HM80_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  for (size_t k = 0; k < n; ++k) {
    in.rho.push_back(std::exp(m.log_rho_min + U(g) * (m.num_rho - 1) * m.log_rho_step));
    in.u.push_back(std::exp(m.log_u_min + U(g) * (m.num_u - 1) * m.log_u_step));
  }
  return in;
}

/* The inverses' inputs from states (rho, u) of material m: T(rho, u), P(rho, T)
 * and P(rho, u) there, and a reference density within 5 % of rho (seeded by
 * the material's ID, the same in every section). */
struct InverseInputs {
  std::vector<float> P_T, T, P_u, rref;
};
InverseInputs til_inverse_inputs(const Til_params *m, const Inputs &in, size_t n, int id) {
  InverseInputs v{std::vector<float>(n), std::vector<float>(n), std::vector<float>(n),
                  std::vector<float>(n)};
  std::mt19937 g(id + 1000);
  std::uniform_real_distribution<float> U(-0.05f, 0.05f);
  for (size_t k = 0; k < n; ++k) {
    v.T[k] = Til_temperature_from_internal_energy(in.rho[k], in.u[k], m);
    v.P_T[k] = Til_pressure_from_density_and_temperature(in.rho[k], v.T[k], m);
    v.P_u[k] = Til_pressure_from_internal_energy(in.rho[k], in.u[k], m);
    v.rref[k] = in.rho[k] * std::exp(U(g));
  }
  return v;
}

/* Tillotson: 0.5 - 5 rho_0 (log), u from 0.01 u_iv to 3 u_cv (log): cold,
 * hybrid and hot states mixed. */
Inputs til_inputs(const Til_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  for (size_t k = 0; k < n; ++k) {
    in.rho.push_back(m.rho_0 * std::exp(std::log(0.5f) + U(g) * std::log(10.f)));
    in.u.push_back(0.01f * m.u_iv * std::exp(U(g) * std::log(300.f * m.u_cv / m.u_iv)));
  }
  return in;
}

long count_diff(const Inputs &in, const std::function<float(float, float)> &a,
                const std::function<float(float, float)> &b) {
  long d = 0;
  for (size_t k = 0; k < in.rho.size(); ++k) {
    const float x = a(in.rho[k], in.u[k]), y = b(in.rho[k], in.u[k]);
    if (std::memcmp(&x, &y, sizeof x) != 0) ++d;
  }
  return d;
}

long peak_rss_kb() {
  rusage r;
  getrusage(RUSAGE_SELF, &r);
  return r.ru_maxrss;
}

/* Bytes of a material's prepared arrays (what the kernels read). */
double prepared_bytes(const eos_material &m) {
  if (m.family == eos_family_SESAME) {
    const SESAME_params &t = m.p.SESAME;
    const double N = (double)t.num_rho * t.num_T;
    double b = 4. * (t.num_rho + t.num_T + 6 * N); /* log_u P log_P c s log_c */
    b += 2. * (t.idx_n_rho + 1); /* density map */
    return b;
  }
  if (m.family == eos_family_HM80) {
    const HM80_params &t = m.p.HM80;
    return 4. * (2. * t.num_rho * t.num_u + (double)t.num_s * (t.num_rho + 1));
  }
  if (m.family == eos_family_Til) {
    const Til_params &t = m.p.Til;
    return 16. * t.cold_n + 32. * t.isen_nx * t.isen_ny;
  }
  return 0;
}

/* One row of the SWIFT column: SWIFT's algorithm (swift_reference.hpp or
 * the direct method) and eoskit's kernel on the same inputs, interleaved;
 * the ratio SWIFT-time / eoskit-time, flagged when below 1.  `check` is
 * printed as it is (what the two sides agree on).  `model`: SWIFT has no
 * such function (its kernel calls error()), the SWIFT side is a cost model;
 * flagged MODEL instead of SLOWER, and not counted. */
int g_slower = 0;
void swift_row(const char *family, int id, const char *op,
               const std::function<float(size_t)> &swift,
               const std::function<float(size_t)> &eoskit, size_t n, int repeats,
               const std::string &check, bool model = false) {
  const auto t = time_pair(swift, eoskit, n, repeats);
  const double r = t.first / t.second;
  const bool slow = r < 1. && !model;
  g_slower += slow;
  auto fmt = [](double ns) {
    char b[32];
    if (ns >= 1e4)
      std::snprintf(b, sizeof b, "%7.2f us", ns / 1e3);
    else
      std::snprintf(b, sizeof b, "%7.1f ns", ns);
    return std::string(b);
  };
  std::printf("  %-6s %-4d %-16s | %s %s %6.2fx %-8s | %s\n", family, id, op,
              fmt(t.first).c_str(), fmt(t.second).c_str(), r,
              model ? "MODEL" : slow ? "SLOWER" : "", check.c_str());
}

/* A loop over precomputed argument tuples, summed. */
template <class F>
std::function<float(size_t)> index_loop(F f) {
  return [f](size_t n) {
    float s = 0;
    for (size_t k = 0; k < n; ++k) s += f(k);
    return s;
  };
}

/* s(rho, u) likewise. */
float sesame_s_direct(float rho, float u, const SESAME_params *m) {
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  const float lu = eos_minf(eos_maxf(sesame_log_input(u), m->log_u_lo), m->log_u_hi);
  sesame_cell c;
  sesame_locate_direct(m, sesame_log_input(rho), lu, &c);
  const float w = eos_minf(eos_maxf(c.w, 0.f), 1.f);
  const float a = sesame_row_s(m, c.i_rho, c.j1, c.o1, c.f1, lu);
  const float b = sesame_row_s(m, c.i_rho + 1, c.j2, c.o2, c.f2, lu);
  return a + w * (b - a);
}

std::string diff_str(long d, size_t n) {
  char b[64];
  std::snprintf(b, sizeof b, "%ld of %zu differ", d, n);
  return b;
}

/* Relative differences of two result vectors: "max |d|/x" and how many
 * exceed tol. */
std::string rel_str(const std::vector<float> &a, const std::vector<float> &b, double tol) {
  double mx = 0;
  long over = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = std::fabs((double)a[k] - b[k]) / std::fmax(std::fabs((double)b[k]), 1e-30);
    if (!(d <= tol)) ++over;
    if (d > mx || d != d) mx = d;
  }
  char s[96];
  std::snprintf(s, sizeof s, "max rel. diff %.1e, %ld of %zu above %.0e", mx, over, a.size(), tol);
  return s;
}

}  // namespace

int main(int argc, char **argv) {
  std::string tables = "../shared/eos_tables";
  int repeats = 9;
  size_t n = 1 << 15;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--tables" && k + 1 < argc)
      tables = argv[++k];
    else if (a == "--repeats" && k + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++k]));
    else if (a == "--n" && k + 1 < argc)
      n = (size_t)std::max(1024, std::atoi(argv[++k]));
    else {
      std::fprintf(stderr, "usage: %s [--tables DIR] [--repeats N] [--n N]\n", argv[0]);
      return a == "--help" ? 0 : 2;
    }
  }
  const std::vector<int> til_ids = {100, 101, 102, 103, 104};
  const std::vector<int> table_ids = {200, 201, 202, 300, 301, 302, 303, 305, 306, 307};
  std::vector<int> all = {0};
  all.insert(all.end(), til_ids.begin(), til_ids.end());
  all.insert(all.end(), table_ids.begin(), table_ids.end());

  /* ---- initialisation ---- */
  const long rss0 = peak_rss_kb();
  auto init = [&](const std::vector<int> &ids) {
    eos_init_options o{};
    o.table_directory = tables.c_str();
    o.material_ids = ids.data();
    o.num_material_ids = ids.size();
    const double t0 = wall_ms();
    if (eos_init_with_options(&o) != EOS_SUCCESS) {
      std::fprintf(stderr, "eos_init failed: %s\n", eos_last_error_message());
      std::exit(1);
    }
    return wall_ms() - t0;
  };
  std::printf("eoskit speed benchmark: %zu random states per run, median of %d runs, "
              "per-thread CPU time\n\n",
              n, repeats);
  std::printf("== initialisation (wall clock, from text, page cache warm) ==\n");
  {
    std::vector<double> t_til, t_tab, t_all;
    for (int r = 0; r < 3; ++r) {
      t_til.push_back(init(til_ids));
      eos_clean();
      t_tab.push_back(init(table_ids));
      eos_clean();
      t_all.push_back(init(all));
      eos_clean();
    }
    std::printf("  5 Tillotson materials          %8.1f ms\n", median(t_til));
    std::printf("  10 mirrored tables (3 HM80, 7 SESAME-style) %8.1f ms\n", median(t_tab));
    std::printf("  all 16 (ideal gas, 5 Til, 10 tables) in one init %8.1f ms (materials built "
                "concurrently)\n", median(t_all));
  }
  init(all);
  double bytes = 0, bytes_tables = 0;
  for (int s = 1; s <= eoskit_eos.num_loaded; ++s) {
    const double b = prepared_bytes(eoskit_eos.material[s]);
    bytes += b;
    if (eoskit_eos.material[s].family != eos_family_Til) bytes_tables += b;
  }
  std::printf("  prepared arrays: %.1f MB in all (tables incl. index maps %.1f MB, Tillotson %.1f MB)\n",
              bytes / 1e6, bytes_tables / 1e6, (bytes - bytes_tables) / 1e6);
  std::printf("  peak RSS after init: %.1f MB (%.1f MB before)\n", peak_rss_kb() / 1e3,
              rss0 / 1e3);
  {
    /* From the HDF5 cache (EoS:table_cache_directory): a fresh folder
     * filled by one init of all 15, then timed like the text inits (after
     * the RSS figure, so that it stays that of the text path). */
    char dir[] = "/tmp/eoskit_speed_cache_XXXXXX";
    if (!mkdtemp(dir)) {
      std::perror("mkdtemp");
      std::exit(1);
    }
    auto init_cached = [&](const std::vector<int> &ids) {
      eos_init_options o{};
      o.table_directory = tables.c_str();
      o.material_ids = ids.data();
      o.num_material_ids = ids.size();
      o.cache_directory = dir;
      const double t0 = wall_ms();
      if (eos_init_with_options(&o) != EOS_SUCCESS) {
        std::fprintf(stderr, "eos_init failed: %s\n", eos_last_error_message());
        std::exit(1);
      }
      return wall_ms() - t0;
    };
    std::vector<int> ids15 = til_ids;
    ids15.insert(ids15.end(), table_ids.begin(), table_ids.end());
    eos_clean();
    init_cached(ids15); /* fill */
    eos_clean();
    std::vector<double> c_til, c_tab, c_all;
    for (int r = 0; r < 5; ++r) {
      c_til.push_back(init_cached(til_ids));
      eos_clean();
      c_tab.push_back(init_cached(table_ids));
      eos_clean();
      c_all.push_back(init_cached(ids15));
      eos_clean();
    }
    std::printf("  from the HDF5 cache (median of 5): 5 Tillotson %.1f ms, 10 tables %.1f ms, "
                "all 15 in one init %.1f ms\n\n",
                median(c_til), median(c_tab), median(c_all));
    /* The cache files are eoskit-cache-material-<ID>.h5 (cache_schema.hpp). */
    for (int id : ids15)
      std::remove((std::string(dir) + "/eoskit-cache-material-" + std::to_string(id) + ".h5")
                      .c_str());
    std::remove(dir);
    init(all);
  }

  /* ---- the SWIFT column ---- */
  std::printf("== eoskit against SWIFT's published algorithms (reference/swift_reference.hpp; "
              "SESAME: the direct method),\n   same random states, interleaved; ratio = "
              "SWIFT time / eoskit time, SLOWER where eoskit is slower ==\n");
  std::printf("  %-6s %-4s %-16s | %10s %10s %7s %-8s | %s\n", "family", "ID", "operation",
              "SWIFT", "eoskit", "ratio", "", "check");
  const size_t n_inv = std::min<size_t>(n, 2048);
  for (int id : til_ids) {
    const Til_params *m = &eos_planetary_material(id)->p.Til;
    swiftref::SwiftTil sw(*m);
    sw.set_u_cold();
    const Inputs in = til_inputs(*m, n, id);
    auto sP = [&sw](float r, float u) { return sw.pressure(r, u); };
    auto eP = [m](float r, float u) { return Til_pressure_from_internal_energy(r, u, m); };
    std::vector<float> vs(n), ve(n);
    for (size_t k = 0; k < n; ++k) {
      vs[k] = sP(in.rho[k], in.u[k]);
      ve[k] = eP(in.rho[k], in.u[k]);
    }
    /* The same float formula; FMA contraction may round the two copies apart. */
    swift_row("Til", id, "P(rho,u)", scalar_loop(in, sP), scalar_loop(in, eP), n, repeats,
              rel_str(ve, vs, 1e-5));
    auto sc = [m](float r, float u) { return swiftref::swift_til_cs<float>(*m, r, u); };
    auto ec = [m](float r, float u) { return Til_soundspeed_from_internal_energy(r, u, m); };
    swift_row("Til", id, "c_s(rho,u)", scalar_loop(in, sc), scalar_loop(in, ec), n, repeats,
              "thermodynamic (eoskit) vs SWIFT's formula");
    auto sT = [&sw](float r, float u) { return sw.temperature(r, u); };
    auto eT = [m](float r, float u) { return Til_temperature_from_internal_energy(r, u, m); };
    swift_row("Til", id, "T(rho,u)", scalar_loop(in, sT), scalar_loop(in, eT), n, repeats,
              "cold curve: ODE + quintic (eoskit) vs Euler + linear");
    /* Inverses: (P, T) and (P, u) of the same states. */
    const InverseInputs inv = til_inverse_inputs(m, in, n_inv, id);
    const std::vector<float> &P_T = inv.P_T, &T = inv.T, &P_u = inv.P_u, &rref = inv.rref;
    int it = 0;
    bool err = false;
    swift_row("Til", id, "rho(P,T)",
              index_loop([&, sw](size_t k) {
                return sw.density_from_pressure_and_temperature(P_T[k], T[k], &it, &err);
              }),
              index_loop([&](size_t k) {
                return Til_density_from_pressure_and_temperature(P_T[k], T[k], m);
              }),
              n_inv, repeats, "bisection (SWIFT) vs eoskit's root");
    swift_row("Til", id, "rho(P,u)",
              index_loop([&, sw](size_t k) {
                return sw.density_from_pressure_and_internal_energy(P_u[k], in.u[k], &it);
              }),
              index_loop([&](size_t k) {
                return Til_density_from_pressure_and_internal_energy(P_u[k], in.u[k], rref[k],
                                                                    in.rho[k], m);
              }),
              n_inv, repeats, "bisection model (SWIFT) vs root nearest rho_ref");
  }
  for (int id : {200, 201, 202}) {
    const HM80_params *m = &eos_planetary_material(id)->p.HM80;
    const Inputs in = hm80_inputs(*m, n, id);
    auto sP = [m](float r, float u) { return swiftref::swift_hm80_lookup(*m, m->log_P, r, u); };
    auto eP = [m](float r, float u) { return HM80_pressure_from_internal_energy(r, u, m); };
    swift_row("HM80", id, "P(rho,u)", scalar_loop(in, sP), scalar_loop(in, eP), n, repeats,
              diff_str(count_diff(in, sP, eP), n));
    auto sc = [m](float r, float u) {
      return swiftref::swift_hm80_cs(m->swift_bulk_modulus, m->swift_P_min_for_c, m->swift_gamma,
                                     m->swift_bulk_modulus != 0.f
                                         ? 0.f
                                         : swiftref::swift_hm80_lookup(*m, m->log_P, r, u),
                                     r);
    };
    auto ec = [m](float r, float u) { return HM80_soundspeed_from_internal_energy(r, u, m); };
    swift_row("HM80", id, "c_s(rho,u)", scalar_loop(in, sc), scalar_loop(in, ec), n, repeats,
              m->swift_bulk_modulus != 0.f ? "thermodynamic vs SWIFT's sqrt(K/rho)"
                                           : "thermodynamic vs SWIFT's sqrt(gamma P/rho)");
    auto sT = [m](float r, float u) { return swiftref::swift_hm80_lookup(*m, m->log_T, r, u); };
    auto eT = [m](float r, float u) { return HM80_temperature_from_internal_energy(r, u, m); };
    /* SWIFT's HM80_temperature_from_internal_energy calls error() ("not yet
     * implemented"): the SWIFT side is its P method on the log T table. */
    swift_row("HM80", id, "T(rho,u)", scalar_loop(in, sT), scalar_loop(in, eT), n, repeats,
              diff_str(count_diff(in, sT, eT), n) + "; SWIFT has no HM80 T (error())", true);
  }
  for (int id : {300, 301, 302, 303, 305, 306, 307}) {
    const SESAME_params *m = &eos_planetary_material(id)->p.SESAME;
    const Inputs in = sesame_inputs(*m, n, id);
    auto sP = [m](float r, float u) {
      return SESAME_pressure_from_internal_energy_direct(r, u, m);
    };
    auto eP = [m](float r, float u) { return SESAME_pressure_from_internal_energy(r, u, m); };
    swift_row("SESAME", id, "P(rho,u)", scalar_loop(in, sP), scalar_loop(in, eP), n, repeats,
              diff_str(count_diff(in, sP, eP), n));
    auto sc = [m](float r, float u) {
      return SESAME_soundspeed_from_internal_energy_direct(r, u, m);
    };
    auto ec = [m](float r, float u) { return SESAME_soundspeed_from_internal_energy(r, u, m); };
    swift_row("SESAME", id, "c_s(rho,u)", scalar_loop(in, sc), scalar_loop(in, ec), n, repeats,
              diff_str(count_diff(in, sc, ec), n));
    auto sT = [m](float r, float u) { return swiftref::sesame_T_direct(r, u, m); };
    auto eT = [m](float r, float u) { return SESAME_temperature_from_internal_energy(r, u, m); };
    swift_row("SESAME", id, "T(rho,u)", scalar_loop(in, sT), scalar_loop(in, eT), n, repeats,
              diff_str(count_diff(in, sT, eT), n));
    auto ss = [m](float r, float u) { return sesame_s_direct(r, u, m); };
    auto es = [m](float r, float u) { return SESAME_entropy_from_internal_energy(r, u, m); };
    swift_row("SESAME", id, "s(rho,u)", scalar_loop(in, ss), scalar_loop(in, es), n, repeats,
              diff_str(count_diff(in, ss, es), n));
  }
  std::printf("  %d operation(s) SLOWER than SWIFT's algorithm (doc/benchmarks-speed.md says "
              "why)\n\n", g_slower);

  /* ---- inverses: the fast paths against the sampling paths they replace ---- */
  std::printf("== inverses: fast path vs the previous (sampling) path, same states; ratio = "
              "previous / fast ==\n");
  std::printf("  %-6s %-4s %-16s | %10s %10s %7s | %s\n", "family", "ID", "operation",
              "previous", "fast", "ratio", "same roots?");
  for (int id : til_ids) {
    const Til_params *m = &eos_planetary_material(id)->p.Til;
    const Inputs in = til_inputs(*m, n_inv, id);
    const InverseInputs inv = til_inverse_inputs(m, in, n_inv, id);
    const std::vector<float> &P_T = inv.P_T, &T = inv.T, &P_u = inv.P_u, &rref = inv.rref;
    std::vector<float> a(n_inv), b(n_inv), c(n_inv), d(n_inv);
    for (size_t k = 0; k < n_inv; ++k) {
      a[k] = (float)til_density_from_pressure_and_temperature_scan_d(m, P_T[k], T[k]);
      b[k] = (float)til_density_from_pressure_and_temperature_d(m, P_T[k], T[k]);
      c[k] = (float)til_density_from_pressure_and_internal_energy_scan_d(m, P_u[k], in.u[k],
                                                                          rref[k], in.rho[k]);
      d[k] = (float)til_density_from_pressure_and_internal_energy_d(m, P_u[k], in.u[k], rref[k],
                                                                     in.rho[k]);
    }
    auto row = [&](const char *op, const std::function<float(size_t)> &fa,
                   const std::function<float(size_t)> &fb, const std::string &chk) {
      const auto t = time_pair(fa, fb, n_inv, repeats);
      std::printf("  %-6s %-4d %-16s | %7.1f ns %7.1f ns %6.2fx | %s\n", "Til", id, op, t.first,
                  t.second, t.first / t.second, chk.c_str());
    };
    row("rho(P,T)", index_loop([&](size_t k) {
          return (float)til_density_from_pressure_and_temperature_scan_d(m, P_T[k], T[k]);
        }),
        index_loop([&](size_t k) {
          return (float)til_density_from_pressure_and_temperature_d(m, P_T[k], T[k]);
        }),
        rel_str(b, a, 1e-6));
    row("rho(P,u)", index_loop([&](size_t k) {
          return (float)til_density_from_pressure_and_internal_energy_scan_d(
              m, P_u[k], in.u[k], rref[k], in.rho[k]);
        }),
        index_loop([&](size_t k) {
          return (float)til_density_from_pressure_and_internal_energy_d(m, P_u[k], in.u[k],
                                                                         rref[k], in.rho[k]);
        }),
        rel_str(d, c, 1e-6));
  }
  std::printf("\n");

  /* ---- SESAME-style: O(1) maps vs direct ---- */
  std::printf("== SESAME-style P(rho,u), c_s(rho,u): O(1) index maps vs direct (SWIFT) ==\n");
  std::printf("  %-5s %-9s | %9s %9s %6s | %9s %9s %6s | %s\n", "ID", "size", "P direct",
              "P O(1)", "ratio", "c direct", "c O(1)", "ratio", "differing results");
  std::vector<int> sesame_ids = {300, 301, 302, 303, 305, 306, 307};
  for (int id : sesame_ids) {
    const SESAME_params *m = &eos_planetary_material(id)->p.SESAME;
    const Inputs in = sesame_inputs(*m, n, id);
    auto Pd = [m](float r, float u) { return SESAME_pressure_from_internal_energy_direct(r, u, m); };
    auto Pf = [m](float r, float u) { return SESAME_pressure_from_internal_energy(r, u, m); };
    auto cd = [m](float r, float u) { return SESAME_soundspeed_from_internal_energy_direct(r, u, m); };
    auto cf = [m](float r, float u) { return SESAME_soundspeed_from_internal_energy(r, u, m); };
    const auto P = time_pair(scalar_loop(in, Pd), scalar_loop(in, Pf), n, repeats);
    const auto c = time_pair(scalar_loop(in, cd), scalar_loop(in, cf), n, repeats);
    const long diff = count_diff(in, Pd, Pf) + count_diff(in, cd, cf);
    char size[32];
    std::snprintf(size, sizeof size, "%dx%d", m->num_rho, m->num_T);
    std::printf("  %-5d %-9s | %6.1f ns %6.1f ns %5.1fx | %6.1f ns %6.1f ns %5.1fx | %ld of %zu\n", id,
                size, P.first, P.second, P.first / P.second, c.first, c.second,
                c.first / c.second, diff, 2 * n);
  }

  /* ---- the optional resampled mode against the direct method ---- */
  std::printf("\n== SESAME-style, optional resampled mode (EoS:table_resample_cells_per_octave) "
              "vs direct; |dP|/P against the exact kernel ==\n");
  std::printf("  %-5s %-5s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %9s %6s %s\n", "ID", "cells",
              "P direct", "P resamp", "ratio", "c direct", "c resamp", "ratio", "median", "p95",
              "P batch", "ratio", "(to P resamp; differing)");
  for (int id : sesame_ids) {
    const SESAME_params *m = &eos_planetary_material(id)->p.SESAME;
    const Inputs in = sesame_inputs(*m, n, id);
    for (int cpo : {8, 16}) {
      eoskit::planetary::SesameResampled grid;
      SESAME_params r = *m;
      if (!eoskit::planetary::resample_sesame(r, cpo, grid)) continue;
      const SESAME_params *rp = &r;
      auto Pd = [m](float a, float b) { return SESAME_pressure_from_internal_energy_direct(a, b, m); };
      auto Pr = [rp](float a, float b) { return SESAME_pressure_from_internal_energy(a, b, rp); };
      auto cd = [m](float a, float b) { return SESAME_soundspeed_from_internal_energy_direct(a, b, m); };
      auto cr = [rp](float a, float b) { return SESAME_soundspeed_from_internal_energy(a, b, rp); };
      const auto P = time_pair(scalar_loop(in, Pd), scalar_loop(in, Pr), n, repeats);
      const auto c = time_pair(scalar_loop(in, cd), scalar_loop(in, cr), n, repeats);
      std::vector<double> e;
      for (size_t k = 0; k < n; ++k) {
        const double x = Pr(in.rho[k], in.u[k]), y = Pd(in.rho[k], in.u[k]);
        if (y > 0) e.push_back(std::fabs(x - y) / y);
      }
      std::sort(e.begin(), e.end());
      /* The batch form of the resampled P (vectorised lane with gathers). */
      std::vector<float> o(n);
      auto Pb = [&](size_t nn) {
        SESAME_batch_pressure_from_internal_energy(nn, in.rho.data(), in.u.data(), rp, o.data());
        return o[nn / 2];
      };
      const auto B = time_pair(scalar_loop(in, Pr), Pb, n, repeats);
      long bd = 0;
      for (size_t k = 0; k < n; ++k) {
        const float x = Pr(in.rho[k], in.u[k]);
        bd += std::memcmp(&x, &o[k], sizeof x) != 0;
      }
      std::printf("  %-5d %-5d | %6.1f ns %6.1f ns %5.1fx | %6.1f ns %6.1f ns %5.1fx | %9.1e %9.1e"
                  " | %6.1f ns %5.1fx %ld\n",
                  id, cpo, P.first, P.second, P.first / P.second, c.first, c.second,
                  c.first / c.second, e.empty() ? 0. : e[e.size() / 2],
                  e.empty() ? 0. : e[e.size() * 95 / 100], B.second, B.first / B.second, bd);
    }
  }

  /* ---- scalar figures of the other families ---- */
  std::printf("\n== scalar kernels, ns per call (public gas_* function, dispatch included) ==\n");
  auto pub = [&](int id, const Inputs &in, const char *what, auto fn) {
    auto f = [&in, id, fn](size_t nn) {
      float s = 0;
      for (size_t k = 0; k < nn; ++k)
        s += fn(in.rho[k], in.u[k], (enum eos_planetary_material_id)id);
      return s;
    };
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = cpu_ns();
      g_sink = f(n);
      t.push_back((cpu_ns() - t0) / n);
    }
    std::printf("  %-5d %-24s %7.1f ns\n", id, what, median(t));
  };
  for (int id : til_ids) {
    const Inputs in = til_inputs(eos_planetary_material(id)->p.Til, n, id);
    pub(id, in, "Til P(rho,u)", gas_pressure_from_internal_energy);
    pub(id, in, "Til c_s(rho,u)", gas_soundspeed_from_internal_energy);
    pub(id, in, "Til T(rho,u)", gas_temperature_from_internal_energy);
  }
  for (int id : {200, 201, 202}) {
    const Inputs in = hm80_inputs(eos_planetary_material(id)->p.HM80, n, id);
    pub(id, in, "HM80 P(rho,u)", gas_pressure_from_internal_energy);
    pub(id, in, "HM80 c_s(rho,u)", gas_soundspeed_from_internal_energy);
  }
  {
    Inputs in;
    std::mt19937 g(7);
    std::uniform_real_distribution<float> U(0.5f, 2.f);
    for (size_t k = 0; k < n; ++k) {
      in.rho.push_back(U(g));
      in.u.push_back(U(g) * 1e5f);
    }
    pub(0, in, "ideal gas P(rho,u)", gas_pressure_from_internal_energy);
    pub(0, in, "ideal gas c_s(rho,u)", gas_soundspeed_from_internal_energy);
  }

  /* ---- batch API ---- */
  std::printf("\n== batch API vs a loop of scalar gas_* calls, ns per particle ==\n");
  std::printf("  %-34s | %9s %9s %6s | %s\n", "case", "scalar", "batch", "ratio",
              "differing results");
  /* One row: the batch against the scalar loop on the states `in` (their
   * own count), and how many results differ (with FMA, -march=native, two
   * inlined copies of a kernel may contract a * b + c differently: the
   * largest relative difference is printed then). */
  auto batch_case = [&](const char *name, const Inputs &in, auto scalar, auto batch) {
    const size_t m = in.rho.size();
    std::vector<float> out(m);
    auto fs = [&](size_t nn) {
      float s = 0;
      for (size_t k = 0; k < nn; ++k)
        s += scalar(in.rho[k], in.u[k], (enum eos_planetary_material_id)in.mat[k]);
      return s;
    };
    auto fb = [&](size_t nn) {
      batch(nn, in.rho.data(), in.u.data(), in.mat.data(), out.data());
      return out[nn / 2];
    };
    const auto t = time_pair(fs, fb, m, repeats);
    batch(m, in.rho.data(), in.u.data(), in.mat.data(), out.data());
    long d = 0;
    double worst = 0;
    for (size_t k = 0; k < m; ++k) {
      const float x = scalar(in.rho[k], in.u[k], (enum eos_planetary_material_id)in.mat[k]);
      if (std::memcmp(&x, &out[k], sizeof x) != 0) {
        ++d;
        worst = std::max(worst, std::fabs((double)x - out[k]) / std::fabs((double)x));
      }
    }
    std::printf("  %-34s | %6.1f ns %6.1f ns %5.1fx | %ld of %zu", name, t.first, t.second,
                t.first / t.second, d, m);
    if (d > 0) std::printf(" (largest rel. diff. %.1e)", worst);
    std::printf("\n");
  };
  {
    Inputs til = til_inputs(eos_planetary_material(101)->p.Til, n, 5);
    til.mat.assign(n, 101);
    batch_case("Til granite P, one material", til, gas_pressure_from_internal_energy,
               eos_batch_pressure_from_internal_energy);
    batch_case("Til granite c_s, one material", til, gas_soundspeed_from_internal_energy,
               eos_batch_soundspeed_from_internal_energy);
    /* Issue 15's measure: 1e6 states, beyond the caches. */
    Inputs many = til_inputs(eos_planetary_material(101)->p.Til, 1000000, 6);
    many.mat.assign(many.rho.size(), 101);
    batch_case("Til granite P, 1e6 states", many, gas_pressure_from_internal_energy,
               eos_batch_pressure_from_internal_energy);
    Inputs idg;
    std::mt19937 g(9);
    std::uniform_real_distribution<float> U(0.5f, 2.f);
    for (size_t k = 0; k < n; ++k) {
      idg.rho.push_back(U(g));
      idg.u.push_back(U(g) * 1e5f);
    }
    idg.mat.assign(n, 0);
    batch_case("ideal gas P, one material", idg, gas_pressure_from_internal_energy,
               eos_batch_pressure_from_internal_energy);
    batch_case("ideal gas c_s, one material", idg, gas_soundspeed_from_internal_energy,
               eos_batch_soundspeed_from_internal_energy);
  }
  {
    /* 11 materials in random order: ideal gas, 5 Tillotson, HM80 ice, 4 SESAME. */
    const std::vector<int> mix = {0, 100, 101, 102, 103, 104, 201, 300, 301, 303, 307};
    std::vector<Inputs> per;
    for (int id : mix) {
      const eos_material *m = eos_planetary_material(id);
      if (m->family == eos_family_Til)
        per.push_back(til_inputs(m->p.Til, n, id));
      else if (m->family == eos_family_HM80)
        per.push_back(hm80_inputs(m->p.HM80, n, id));
      else if (m->family == eos_family_SESAME)
        per.push_back(sesame_inputs(m->p.SESAME, n, id));
      else {
        Inputs in;
        for (size_t k = 0; k < n; ++k) {
          in.rho.push_back(1.f + (k % 7));
          in.u.push_back(1e5f * (1 + k % 5));
        }
        per.push_back(in);
      }
    }
    Inputs in;
    std::mt19937 g(11);
    for (size_t k = 0; k < n; ++k) {
      const int w = g() % mix.size();
      in.rho.push_back(per[w].rho[k]);
      in.u.push_back(per[w].u[k]);
      in.mat.push_back(mix[w]);
    }
    batch_case("mixed 11 materials P, random order", in, gas_pressure_from_internal_energy,
               eos_batch_pressure_from_internal_energy);
    batch_case("mixed 11 materials c_s, random order", in, gas_soundspeed_from_internal_energy,
               eos_batch_soundspeed_from_internal_energy);
    batch_case("mixed 11 materials T, random order", in, gas_temperature_from_internal_energy,
               eos_batch_temperature_from_internal_energy);
  }
  eos_clean();
  return 0;
}
