/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit sph: parameter file (or built-in demo) -> SPH run. */
#include "sph_command.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <ostream>
#include <vector>

#include <omp.h>

#include "eos.h"
#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "eoskit_config.h"
#include "io/ic_reader.hpp"
#include "io/snapshot_writer.hpp"
#include "sph/driver.hpp"
#include "sph/scenes.hpp"

namespace eoskit::cli {

namespace {

/* Initialises the EoS for the given MaterialIDs (only those are loaded). */
void init_eos(const char *parameter_file, const std::string &tables,
              const std::vector<int> &ids, bool quiet) {
  if (eos_is_initialised()) eos_clean();
  eos_init_options o{};
  o.parameter_file = parameter_file;
  o.table_directory = tables.empty() ? nullptr : tables.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
#if defined(EOS_PLANETARY)
  o.verbose = quiet ? 0 : 1; /* say which materials (only the ICs') are loaded */
#else
  (void)quiet;
#endif
  eos_error_handler_t *old = eos_set_error_handler(nullptr);
  const int rc = eos_init_with_options(&o);
  eos_set_error_handler(old);
  if (rc != EOS_SUCCESS) throw Error(rc, eos_last_error_message());
}

struct EosGuard {
  ~EosGuard() {
    if (eos_is_initialised()) eos_clean();
  }
};

void banner(std::ostream &out, const std::string &what, size_t n, const sph::RunConfig &c) {
  const sph::Kernel k(c.sph.kernel);
  out << "eoskit sph: " << what << ": " << n << " particles, " << sph::hydro_dimension
      << "D, " << k.name() << " kernel (eta = " << c.sph.eta << "), EoS " EOSKIT_EOS_NAME
      << ", gamma " EOSKIT_GAMMA_NAME ", " << omp_get_max_threads() << " thread"
      << (omp_get_max_threads() == 1 ? "" : "s") << ", t = " << c.time_begin << " -> "
      << c.time_end << "\n";
  if (c.gravity.enabled)
    out << "eoskit sph: self-gravity: G = " << c.gravity.G << " (internal units), softening "
        << c.gravity.epsilon << ", theta_cr " << c.gravity.theta << ", eta " << c.gravity.eta
        << "\n";
}

/* One warning for the sections of a SWIFT file that eoskit sph ignores
 * (self-gravity, cosmology, restarts, ... would change the run in SWIFT), one
 * for the keys it does not use in the sections it reads, with the closest
 * known key when one is near (a misspelling).  EoS: is checked by eos_init
 * (an unknown key there is an error). */
void warn_ignored(const Parameters &params, std::ostream &err) {
  std::vector<std::pair<std::string, std::vector<std::string>>> read = sph::run_config_keys();
  read.push_back({"InitialConditions", {"file_name", "periodic"}});
  read.push_back({"MetaData", {"run_name"}});
  /* Read as a whole elsewhere, or without effect on the run. */
  const std::set<std::string> whole = {"InternalUnitSystem", "EoS", "Scheduler"};
  std::string sections, keys;
  for (const std::string &name : params.sections()) {
    if (whole.count(name)) continue;
    const auto it = std::find_if(read.begin(), read.end(),
                                 [&](const auto &r) { return r.first == name; });
    if (it == read.end()) {
      sections += (sections.empty() ? "" : ", ") + name + " (line " +
                  std::to_string(params.line(name)) + ")";
      continue;
    }
    for (const auto &u : params.unknown_keys(name, it->second))
      keys += (keys.empty() ? "" : ", ") + u.key + " (line " + std::to_string(u.line) +
              (u.suggestion.empty() ? "" : ": did you mean " + u.suggestion + "?") + ")";
  }
  if (!sections.empty())
    err << "eoskit sph: warning: " << params.file()
        << ": sections eoskit sph does not implement are ignored: " << sections << "\n";
  if (!keys.empty())
    err << "eoskit sph: warning: " << params.file()
        << ": keys eoskit sph does not use are ignored: " << keys << "\n";
}

}  // namespace

int run_sph(const std::string &params_file, const SphCliOptions &opt, std::ostream &out,
            std::ostream &err) {
  try {
    if (opt.threads < 0) throw Error(EOS_EINVAL, "--threads must be >= 0");
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    /* Ctrl-C or a kill during a snapshot leaves no NAME.hdf5.tmp.<pid>. */
    const io::InterruptCleanup interrupts("eoskit sph");
    EosGuard guard;
    const std::string out_dir = opt.output_dir.empty() ? "." : opt.output_dir;

    sph::RunConfig config;
    config.quiet = opt.quiet;
    config.write_snapshots = !opt.no_snapshots;
    config.snapshot_dir = out_dir;
    config.output_dir = out_dir;
    io::ParticleSet particles;
    io::SimHeader header;
    std::string what;

    if (!params_file.empty() && !opt.demo.empty())
      throw Error(EOS_EINVAL, "give a parameter file or --demo " + opt.demo + ", not both");
    if (params_file.empty() && opt.restart)
      throw Error(EOS_EINVAL, "--restart needs the run's parameter file (eoskit sph PARAMS.yml "
                              "--restart)");
    if (params_file.empty()) {
      /* A built-in demo (no file: sod): SI internal units, the gas of MaterialID 0. */
      const std::string demo = opt.demo.empty() ? sph::default_demo_name() : opt.demo;
      const auto &names = sph::demo_names();
      if (std::find(names.begin(), names.end(), demo) == names.end())
        sph::make_demo_scene(demo); /* the error listing the valid names */
#if defined(EOS_ISOTHERMAL_GAS)
      throw Error(EOS_EINVAL,
                  "the built-in demo '" + demo + "' (a Sod shock tube) needs an adiabatic gas, "
                  "but this eoskit is configured with --with-equation-of-state=isothermal-gas: "
                  "give a parameter file (eoskit sph PARAMS.yml)");
#endif
      init_eos(nullptr, opt.tables, {sph::scene_material_id}, opt.quiet);
      sph::Scene scene = sph::make_demo_scene(demo, opt.demo_resolution);
      particles = std::move(scene.particles);
      header = scene.header;
      config.time_end = scene.time_end;
      config.dt_max = scene.time_end;
      config.dt_min = 1e-10 * scene.time_end;
      config.snapshot_first = 0.;
      config.snapshot_delta = scene.snapshot_delta;
      config.snapshot_basename = scene.snapshot_basename;
      what = "built-in demo '" + demo + "' (" + scene.name + ")";
      const UnitSystem units;
      const Parameters params;
      banner(out, what, particles.size(), config);
      const sph::RunSummary s = sph::run(
          particles, header, config, out,
          [&](const std::string &path, const io::ParticleSet &p, const io::SimHeader &h) {
            io::write_snapshot(path, p, h, units, params);
          });
      sph::print_summary(out, s);
      return 0;
    }

    const Parameters params = Parameters::from_file(params_file);
    warn_ignored(params, err);
    const UnitSystem units = UnitSystem::from_parameters(params);
    std::string ic = params.get_string("InitialConditions:file_name", "an HDF5 file name");
    /* Relative names are taken from the current directory (as SWIFT does),
     * else from the parameter file's folder. */
    if (!std::filesystem::path(ic).is_absolute() && !std::filesystem::exists(ic)) {
      const auto beside = std::filesystem::path(params_file).parent_path() / ic;
      if (std::filesystem::exists(beside)) ic = beside.string();
    }
#if defined(EOS_PLANETARY)
    const bool need_mat_ids = true;
#else
    const bool need_mat_ids = false;
#endif
    particles = io::read_initial_conditions(ic, units, header, need_mat_ids);
    header.periodic = params.get_flag("InitialConditions:periodic", header.periodic);

    std::string tables = opt.tables;
    if (tables.empty() && params.has("EoS:table_directory"))
      tables = params.get_string("EoS:table_directory", "a folder holding the EoS tables");
    const std::set<int> present = io::material_ids_present(particles);
    init_eos(params_file.c_str(), tables, std::vector<int>(present.begin(), present.end()),
             opt.quiet);
    /* eos_init read EoS: from the file itself (an unknown key there is an
     * error): its keys are used, not /UnusedParameters of the snapshots. */
    for (const std::string &key : params.keys("EoS"))
      (void)params.has("EoS:" + key); /* a lookup marks the key read */

    config.time_begin = header.time;
    config = sph::run_config_from_parameters(params, config);
    std::vector<std::string> warnings;
    config.gravity = sph::gravity_from_parameters(params, units, warnings);
    config.statistics = sph::statistics_from_parameters(params);
    config.units = units;
    config.restart = sph::restart_from_parameters(params);
    if (config.restart.enabled || opt.restart)
      config.restart.fingerprint = sph::restart_fingerprint(ic, params);
    if (opt.restart) config.resume_from = sph::restart_file(config.restart, out_dir);
    for (const std::string &w : warnings) err << "eoskit sph: warning: " << w << "\n";
    what = "'" + ic + "'";
    banner(out, what, particles.size(), config);
    const sph::RunSummary s = sph::run(
        particles, header, config, out,
        [&](const std::string &path, const io::ParticleSet &p, const io::SimHeader &h) {
          io::write_snapshot(path, p, h, units, params);
        });
    sph::print_summary(out, s);
    return 0;
  } catch (const Error &e) {
    err << "eoskit sph: " << e.what() << "\n";
    return 1;
  } catch (const std::exception &e) {
    err << "eoskit sph: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace eoskit::cli
