/* eoskit: initialisation of the planetary module.
 *
 * Builds only the materials the run contains (eos_init_options.material_ids)
 * or, when those are not known, the ones flagged EoS:planetary_use_<name>. */
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

#include "eos/error.hpp"
#include "eos/ideal_gas_thermal.hpp"
#include "eos/module.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "equation_of_state.h"
#include "builders.hpp"
#include "registry.hpp"

extern "C" {
struct eoskit_parameters eoskit_eos;
}

namespace eoskit::module {

namespace {

UnitSystem init_units;
/* Owns the arrays (cold curves, tables) the loaded materials point into. */
std::vector<std::unique_ptr<planetary::MaterialStorage>> storages;

std::set<int> requested_materials(const Parameters &params, const eos_init_options &options) {
  std::set<int> ids;
  if (options.material_ids) {
    std::ostringstream unknown;
    for (size_t i = 0; i < options.num_material_ids; ++i) {
      const int id = options.material_ids[i];
      if (planetary::find_material(id))
        ids.insert(id);
      else
        unknown << (unknown.tellp() > 0 ? ", " : "") << id;
    }
    if (unknown.tellp() > 0) {
      std::ostringstream known;
      for (const auto &e : planetary::registry) known << " " << e.id;
      throw Error(EOS_EMATERIAL, "unknown planetary MaterialID(s): " + unknown.str() +
                                     " (known IDs:" + known.str() + ")");
    }
    return ids;
  }
  for (const auto &e : planetary::registry)
    if (params.get_flag(std::string("EoS:planetary_use_") + e.symbol, false)) ids.insert(e.id);
  return ids;
}

eos_material build_material(const planetary::BuildContext &ctx,
                            std::unique_ptr<planetary::MaterialStorage> &storage) {
  const planetary::RegistryEntry &entry = ctx.entry;
  eos_material m{};
  m.mat_id = entry.id;
  const std::string family = entry.family;
  if (family == "idg") {
    m.family = eos_family_idg;
    m.p.idg.thermal = make_ideal_gas_thermal(ctx.params, ctx.units);
    return m;
  }
  if (family == "Til") {
    m.family = eos_family_Til;
    storage = planetary::build_tillotson(ctx, m.p.Til);
    return m;
  }
  if (family == "HM80") {
    m.family = eos_family_HM80;
    storage = planetary::build_hm80(ctx, m.p.HM80);
    return m;
  }
  if (family == "SESAME") {
    m.family = eos_family_SESAME;
    storage = planetary::build_sesame(ctx, m.p.SESAME);
    return m;
  }
  throw Error(EOS_EMATERIAL, std::string("material ") + std::to_string(entry.id) + " (" +
                                 entry.name + ") has family '" + entry.family +
                                 "', which this build does not know");
}

}  // namespace

void init(const Parameters &params, const UnitSystem &units, const eos_init_options &options) {
  const std::set<int> ids = requested_materials(params, options);
  if (ids.size() > eos_planetary_max_loaded)
    throw Error(EOS_EINVAL, "too many planetary materials requested (" +
                                std::to_string(ids.size()) + ", at most " +
                                std::to_string(eos_planetary_max_loaded) + ")");
  const std::string cache_directory =
      options.cache_directory
          ? options.cache_directory
          : params.get_string("EoS:table_cache_directory", std::string(),
                              "a folder for the HDF5 cache of prepared materials");
  clean();
  /* The materials are independent: built concurrently (the builders' own
   * OpenMP loops then run inside one thread), installed in ID order, and
   * the first failure in ID order is the one reported, as in a serial
   * build. */
  const std::vector<int> list(ids.begin(), ids.end());
  const long n = (long)list.size();
  std::vector<eos_material> built(n);
  std::vector<std::unique_ptr<planetary::MaterialStorage>> owned(n);
  std::vector<std::exception_ptr> failed(n);
#pragma omp parallel for schedule(dynamic, 1) if (n > 1)
  for (long k = 0; k < n; ++k) {
    try {
      const planetary::BuildContext ctx{*planetary::find_material(list[k]), params, units,
                                        options.table_directory ? options.table_directory : "",
                                        options.verbose != 0, cache_directory};
      built[k] = build_material(ctx, owned[k]);
    } catch (...) {
      failed[k] = std::current_exception();
    }
  }
  for (long k = 0; k < n; ++k)
    if (failed[k]) std::rethrow_exception(failed[k]);
  int slot = 0;
  for (long k = 0; k < n; ++k) {
    ++slot;
    eoskit_eos.material[slot] = built[k];
    eoskit_eos.slot[list[k]] = (unsigned char)slot;
    if (owned[k]) storages.push_back(std::move(owned[k]));
    if (options.verbose)
      std::fprintf(stderr, "eoskit: loaded material %d (%s)\n", list[k],
                   planetary::find_material(list[k])->name);
  }
  eoskit_eos.num_loaded = slot;
  init_units = units;
}

void print(std::ostream &out) {
  out << "Planetary materials loaded: " << eoskit_eos.num_loaded << "\n";
  for (int s = 1; s <= eoskit_eos.num_loaded; ++s) {
    const eos_material &m = eoskit_eos.material[s];
    const auto *e = planetary::find_material(m.mat_id);
    out << "  " << m.mat_id << " " << e->name << " [" << e->family << "]\n";
    if (m.family == eos_family_idg) {
      std::ostringstream sub;
      print_ideal_gas_thermal(sub, m.p.idg.thermal, init_units);
      std::string line;
      std::istringstream lines(sub.str());
      while (std::getline(lines, line)) out << "    " << line << "\n";
    }
  }
}

void clean() {
  eoskit_eos = eoskit_parameters{};
  storages.clear();
}

/* A typical state of a loaded material (SI), where every function is
 * well defined and its inverses unique: the probe state of eoskit info. */
void reference_state(const eos_material &m, double &rho_si, double &u_si) {
  rho_si = 1.;
  u_si = 1e5;
  const double f_rho = init_units.to_si(eos_quantity_density);
  const double f_u = init_units.to_si(eos_quantity_specific_energy);
  if (m.family == eos_family_Til) {
    rho_si = 1.2 * m.p.Til.rho_0 * f_rho;
    u_si = 0.5 * m.p.Til.u_iv * f_u;
  } else if (m.family == eos_family_HM80) {
    /* Inside a cell 60 % of the way along each axis of the table. */
    const HM80_params &t = m.p.HM80;
    rho_si = std::exp(t.log_rho_min + (int(0.6 * t.num_rho) + 0.5) * t.log_rho_step) * f_rho;
    u_si = std::exp(t.log_u_min + (int(0.6 * t.num_u) + 0.5) * t.log_u_step) * f_u;
  } else if (m.family == eos_family_SESAME) {
    const SESAME_params &t = m.p.SESAME;
    const int i = int(0.6 * t.num_rho), j = int(0.6 * t.num_T);
    rho_si = std::exp(0.5 * (t.log_rho[i] + t.log_rho[i + 1])) * f_rho;
    u_si = std::exp(0.25 * (t.log_u[i * t.num_T + j] + t.log_u[i * t.num_T + j + 1] +
                            t.log_u[(i + 1) * t.num_T + j] +
                            t.log_u[(i + 1) * t.num_T + j + 1])) *
           f_u;
  }
}

std::vector<MaterialInfo> materials() {
  std::vector<MaterialInfo> out;
  for (const auto &e : planetary::registry) {
    const int slot = eoskit_eos.slot[e.id];
    MaterialInfo info{e.id, e.name, e.family, e.source, 1., 1e5, slot != 0};
    if (slot) reference_state(eoskit_eos.material[slot], info.rho_ref_si, info.u_ref_si);
    out.push_back(info);
  }
  return out;
}

}  // namespace eoskit::module
