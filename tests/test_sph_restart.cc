/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: checkpoints and `eoskit sph --restart` (Restarts:): a run
 * killed by SIGKILL and continued ends with the same snapshot, dataset by
 * dataset, as an uninterrupted run; checkpoints of another run or
 * truncated ones are refused and nothing is overwritten. */
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/sph_command.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "io/hdf5_schema.hpp"
#include "io/snapshot_writer.hpp"
#include "sph/restart.hpp"
#include "sph_test_util.hpp"

extern char **environ;

namespace {

using namespace eoskit;
using namespace eoskit::test;
using sph::RunSummary;

std::string slurp(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/* Every dataset of /PartType0 as its raw bytes (in the file's type). */
std::map<std::string, std::string> datasets(const std::string &path) {
  std::map<std::string, std::string> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t g = H5Gopen2(f, io::schema::group::gas, H5P_DEFAULT);
  H5G_info_t info;
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
    const hid_t t = H5Dget_type(d), s = H5Dget_space(d);
    std::string bytes((size_t)H5Sget_simple_extent_npoints(s) * H5Tget_size(t), '\0');
    H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &bytes[0]);
    out[name] = bytes;
    H5Sclose(s);
    H5Tclose(t);
    H5Dclose(d);
  }
  H5Gclose(g);
  H5Fclose(f);
  return out;
}

/* Every file below `dir` with its bytes (what a refused restart must leave). */
std::map<std::string, std::string> files(const std::string &dir) {
  std::map<std::string, std::string> out;
  for (const auto &e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().string()] = slurp(e.path().string());
  return out;
}

/* The initial conditions and parameter file of a small run in `dir`. */
std::string make_run(const TempDir &dir, const std::string &extra = "") {
  io::SimHeader hd;
  io::ParticleSet p;
  std::string gravity;
  double t_end;
  if (D == 3) {
    /* A cold Plummer gas sphere (G = 1), self-gravity on. */
    p = gas_ball(300, 0.05, hd);
    /* G = 1 in internal units: 1 kg, 1 m, T = sqrt(1 / G_SI) s. */
    gravity = "Gravity:\n  eta: 0.025\n  MAC: geometric\n  theta_cr: 0.5\n"
              "  max_physical_baryon_softening: 0.05\n";
    t_end = 1.5;
  } else {
    p = random_box(hd, 9);
    t_end = 0.1;
  }
  std::ostringstream u;
  u.precision(17);
  if (D == 3)
    u << "InternalUnitSystem:\n  UnitMass_in_cgs: 1000\n  UnitLength_in_cgs: 100\n"
      << "  UnitVelocity_in_cgs: " << 100. * std::sqrt(6.67430e-11)
      << "\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n";
  const std::string units = u.str();
  const std::string ic = dir.file("ic.hdf5");
  const Parameters up = Parameters::from_string(units, "units");
  io::write_initial_conditions(ic, p, hd, UnitSystem::from_parameters(up), Parameters());
  std::ostringstream y;
  y << units << gravity << "InitialConditions:\n  file_name: " << ic
    << "\n  periodic: " << (hd.periodic ? 1 : 0) << "\nTimeIntegration:\n  time_end: " << t_end
    << "\n  dt_min: 1e-12\n  dt_max: " << t_end / 150 << "\nSPH:\n  h_max: 5\n"
    << "Snapshots:\n  basename: snap\n  delta_time: " << t_end / 2
    << "\nStatistics:\n  delta_time: " << t_end / 40
    << "\nRestarts:\n  enable: 1\n  delta_steps: 10\n  basename: ball\n"
    << "EoS:\n  isothermal_internal_energy: 1.5\n"
    << extra;
  const std::string params = dir.file("run.yml");
  std::ofstream(params) << y.str();
  return params;
}

int run_in_process(const std::string &params, const std::string &out_dir, bool restart,
                   std::string *err_text = nullptr) {
  cli::SphCliOptions o;
  o.quiet = true;
  o.threads = 1;
  o.output_dir = out_dir;
  o.restart = restart;
  std::ostringstream out, err;
  const int rc = cli::run_sph(params, o, out, err);
  if (err_text) *err_text = err.str() + out.str();
  if (rc != 0 && !err_text) ADD_FAILURE() << err.str();
  return rc;
}

}  // namespace

TEST(SphRestart, KilledRunContinuesBitForBit) {
  const char *top = std::getenv("top_builddir");
  if (!top) GTEST_SKIP() << "top_builddir is not set (run through make check): the eoskit "
                            "program is needed to kill a run";
  const std::string eoskit = std::string(top) + "/src/eoskit";
  TempDir dir;
  const std::string params = make_run(dir);
  const std::string whole = dir.file("whole"), killed = dir.file("killed");

  std::string whole_summary;
  ASSERT_EQ(run_in_process(params, whole, false, &whole_summary), 0) << whole_summary;

  /* The same run as a program, killed once its first checkpoint is there. */
  const std::string rst = killed + "/restart/ball.rst";
  std::vector<std::string> args = {eoskit, "sph", params, "--output", killed, "--quiet",
                                   "--threads", "1"};
  std::vector<char *> argv;
  for (std::string &a : args) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  pid_t pid;
  ASSERT_EQ(posix_spawn(&pid, eoskit.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  bool seen = false;
  int status = 0;
  for (int k = 0; k < 60000 && !seen; ++k) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    seen = std::filesystem::exists(rst);
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (seen) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(seen) << "no checkpoint appeared (" << rst << ")";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  EXPECT_FALSE(std::filesystem::exists(killed + "/snap_0002.hdf5"));

  std::string summary;
  ASSERT_EQ(run_in_process(params, killed, true, &summary), 0) << summary;
  std::printf("%s", summary.c_str());
  EXPECT_NE(summary.find("continued from step "), std::string::npos) << summary;
  const auto a = datasets(whole + "/snap_0002.hdf5"), b = datasets(killed + "/snap_0002.hdf5");
  ASSERT_GE(a.size(), 10u);
  EXPECT_EQ(a.count(io::schema::field::potentials.name), D == 3 ? 1u : 0u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto &kv : a) {
    ASSERT_TRUE(b.count(kv.first)) << kv.first;
    EXPECT_TRUE(kv.second == b.at(kv.first)) << kv.first << " differs";
  }
  /* The summary's out-of-table line counts the whole run in both. */
  auto outside_line = [](const std::string &text) {
    const size_t at = text.find("outside the tables");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_NE(outside_line(whole_summary), "") << whole_summary;
  EXPECT_EQ(outside_line(summary), outside_line(whole_summary));
  /* The statistics file too, line for line. */
  const std::string sa = slurp(whole + "/statistics.txt");
  EXPECT_GT(std::count(sa.begin(), sa.end(), '\n'), 70);
  EXPECT_EQ(sa, slurp(killed + "/statistics.txt"));
}

TEST(SphRestart, ForeignOrTruncatedCheckpointsAreRefused) {
  TempDir dir;
  const std::string params = make_run(dir);
  const std::string out = dir.file("out");
  ASSERT_EQ(run_in_process(params, out, false), 0);
  const std::string rst = out + "/restart/ball.rst";
  ASSERT_TRUE(std::filesystem::exists(rst));
  const auto before = files(out);
  std::string err;

  /* Another run: a parameter changed. */
  TempDir other;
  std::string changed = slurp(params);
  changed.replace(changed.find("h_max: 5"), 8, "h_max: 4");
  std::ofstream(other.file("run.yml")) << changed;
  EXPECT_EQ(run_in_process(other.file("run.yml"), out, true, &err), 1);
  EXPECT_NE(err.find("written by another run"), std::string::npos) << err;
  EXPECT_NE(err.find(rst), std::string::npos) << err;
  EXPECT_TRUE(files(out) == before);

  /* Only time_end may change: accepted. */
  std::string longer = slurp(params);
  const size_t at = longer.find("time_end: ");
  longer.insert(longer.find('\n', at), "1");
  std::ofstream(other.file("longer.yml")) << longer;
  EXPECT_EQ(sph::restart_fingerprint(dir.file("ic.hdf5"),
                                     Parameters::from_file(other.file("longer.yml"))),
            sph::restart_fingerprint(dir.file("ic.hdf5"), Parameters::from_file(params)));

  /* Truncated. */
  const std::string full = slurp(rst);
  std::ofstream(rst, std::ios::binary | std::ios::trunc) << full.substr(0, full.size() / 2);
  const auto truncated = files(out);
  EXPECT_EQ(run_in_process(params, out, true, &err), 1);
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  EXPECT_TRUE(files(out) == truncated);

  /* A flipped byte in the payload. */
  std::string flipped = full;
  flipped[flipped.size() / 2] ^= 1;
  std::ofstream(rst, std::ios::binary | std::ios::trunc) << flipped;
  EXPECT_EQ(run_in_process(params, out, true, &err), 1);
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;

  /* Not a restart file, and none at all. */
  std::ofstream(rst, std::ios::trunc) << "hello";
  EXPECT_EQ(run_in_process(params, out, true, &err), 1);
  EXPECT_NE(err.find("not an eoskit restart file"), std::string::npos) << err;
  std::filesystem::remove(rst);
  EXPECT_EQ(run_in_process(params, out, true, &err), 1);
  EXPECT_NE(err.find("cannot open the restart file"), std::string::npos) << err;
}

TEST(SphRestart, StopFileEndsTheRunWithACheckpoint) {
  TempDir dir;
  const std::string params = make_run(dir, "");
  std::string text = slurp(params);
  text.replace(text.find("delta_steps: 10"), 15, "delta_steps: 0\n  stop_steps: 5");
  std::ofstream(params) << text;
  const std::string out = dir.file("out");
  std::filesystem::create_directories(out + "/restart");
  std::ofstream(out + "/restart/stop") << "";
  ASSERT_EQ(run_in_process(params, out, false), 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/restart/ball.rst"));
  EXPECT_FALSE(std::filesystem::exists(out + "/restart/stop"));
  EXPECT_FALSE(std::filesystem::exists(out + "/snap_0002.hdf5"));
  /* Continued to the end. */
  ASSERT_EQ(run_in_process(params, out, true), 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/snap_0002.hdf5"));
}

TEST(SphRestart, BadKeysAreErrors) {
  for (const char *bad : {"Restarts:\n  delta_steps: -1\n", "Restarts:\n  stop_steps: 0\n",
                          "Restarts:\n  basename: ''\n", "Restarts:\n  delta_hours: 0\n"}) {
    const Parameters p = Parameters::from_string(bad, "r.yml");
    try {
      sph::restart_from_parameters(p);
      ADD_FAILURE() << bad;
    } catch (const Error &e) {
      EXPECT_NE(std::string(e.what()).find("r.yml:2: Restarts:"), std::string::npos) << e.what();
    }
  }
  const sph::RestartConfig off =
      sph::restart_from_parameters(Parameters::from_string("Restarts:\n  enable: 0\n", "r.yml"));
  EXPECT_FALSE(off.enabled);
  const sph::RestartConfig on = sph::restart_from_parameters(
      Parameters::from_string("Restarts:\n  subdir: rs\n", "r.yml"));
  EXPECT_TRUE(on.enabled);
  EXPECT_EQ(sph::restart_file(on, "out"), "out/rs/eoskit.rst");
}

/* eoskit sph reads Gravity:, Statistics: and Restarts: now: only other
 * sections and keys it does not use are warned about. */
TEST(SphCli, GravityStatisticsAndRestartsAreRecognised) {
  TempDir dir;
  const std::string params = make_run(dir, "Cosmology:\n  h: 0.7\n");
  std::string text = slurp(params);
  text.replace(text.find("  enable: 1\n"), 12, "  enable: 1\n  max_run_time: 24\n");
  if (D == 3) text.replace(text.find("MAC: geometric"), 14, "MAC: adaptive\n  epsilon_fmm: 0.001");
  std::ofstream(params) << text;
  std::string err;
  ASSERT_EQ(run_in_process(params, dir.file("out"), false, &err), 0) << err;
  EXPECT_NE(err.find("sections eoskit sph does not implement are ignored: Cosmology (line"),
            std::string::npos) << err;
  for (const char *section : {"Gravity (line", "Statistics (line", "Restarts (line"})
    EXPECT_EQ(err.find(section), std::string::npos) << section << ": " << err;
  EXPECT_NE(err.find("keys eoskit sph does not use are ignored: Restarts:max_run_time"),
            std::string::npos) << err;
  if (D == 3) {
    EXPECT_NE(err.find("Gravity:MAC = 'adaptive': eoskit's tree uses the geometric criterion"),
              std::string::npos) << err;
    EXPECT_NE(err.find("self-gravity: G = 1"), std::string::npos) << err;
  }
}
