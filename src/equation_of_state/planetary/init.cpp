/* SPDX-License-Identifier: LGPL-3.0-or-later */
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
/* Requested materials that could not be built (allow_partial): the reason. */
std::vector<std::pair<int, std::string>> failures;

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
  eos_material m{};
  m.mat_id = ctx.entry.id;
  m.family = ctx.entry.family_id;
  switch (m.family) {
#define EOSKIT_BUILD_CASE_(token, unused)                 \
  case eos_family_##token:                                \
    storage = planetary::build_##token(ctx, m.p.token);   \
    break;
    EOS_PLANETARY_FAMILIES(EOSKIT_BUILD_CASE_, ~)
#undef EOSKIT_BUILD_CASE_
  }
  return m;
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
    if (failed[k] && !options.allow_partial) std::rethrow_exception(failed[k]);
  int slot = 0;
  for (long k = 0; k < n; ++k) {
    if (failed[k]) { /* allow_partial: keep the reason, load the rest */
      try {
        std::rethrow_exception(failed[k]);
      } catch (const std::exception &e) {
        failures.emplace_back(list[k], e.what());
      } catch (...) {
        failures.emplace_back(list[k], "an unknown failure");
      }
      continue;
    }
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

/* The description of a loaded material: its family's describe_<token>. */
MaterialDescription describe_material(const eos_material &m) {
  switch (m.family) {
#define EOSKIT_DESCRIBE_CASE_(token, unused) \
  case eos_family_##token:                   \
    return planetary::describe_##token(m.p.token, init_units);
    EOS_PLANETARY_FAMILIES(EOSKIT_DESCRIBE_CASE_, ~)
#undef EOSKIT_DESCRIBE_CASE_
  }
  throw Error(EOS_EMATERIAL, "material " + std::to_string(m.mat_id) + " is not loaded");
}

void print(std::ostream &out) {
  out << "Planetary materials loaded: " << eoskit_eos.num_loaded << "\n";
  for (int s = 1; s <= eoskit_eos.num_loaded; ++s) {
    const eos_material &m = eoskit_eos.material[s];
    const auto *e = planetary::find_material(m.mat_id);
    out << "  " << m.mat_id << " " << e->name << " [" << e->family << "]\n";
    std::istringstream lines(describe_material(m).details);
    for (std::string line; std::getline(lines, line);) out << "    " << line << "\n";
  }
}

void clean() {
  eoskit_eos = eoskit_parameters{};
  storages.clear();
  failures.clear();
}

MaterialDescription describe(int mat_id) {
  return describe_material(*eos_planetary_material(mat_id));
}

std::vector<MaterialInfo> materials() {
  const double f_rho = init_units.to_si(eos_quantity_density);
  const double f_u = init_units.to_si(eos_quantity_specific_energy);
  std::vector<MaterialInfo> out;
  for (const auto &e : planetary::registry) {
    const int slot = eoskit_eos.slot[e.id];
    MaterialInfo info{e.id, e.name, e.family, e.source, 1., 1e5, slot != 0};
    if (slot) {
      const MaterialDomain d = describe_material(eoskit_eos.material[slot]).domain;
      info.rho_ref_si = d.rho_ref * f_rho;
      info.u_ref_si = d.u_ref * f_u;
    }
    for (const auto &f : failures)
      if (f.first == e.id) info.error = f.second;
    out.push_back(info);
  }
  return out;
}

}  // namespace eoskit::module
