/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit info: configuration, units and the material x function matrix. */
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
#include "eos/parameters.hpp"
#include "eos/state.hpp"
#include "probe.hpp"
#if defined(EOS_PLANETARY)
#include "equation_of_state/planetary/registry.hpp"
#endif

namespace eoskit::cli {

namespace {

/* Initialises with exactly the given materials (none: just the units and
 * module parameters); on failure leaves the message in `why`. */
bool init_with(const InfoOptions &opt, const std::vector<int> &ids, std::string &why) {
  static const int none = -1;
  eos_init_options options{};
  options.parameter_file = opt.params.empty() ? nullptr : opt.params.c_str();
  options.table_directory = opt.tables.empty() ? nullptr : opt.tables.c_str();
  options.material_ids = ids.empty() ? &none : ids.data();
  options.num_material_ids = ids.size();
  eos_set_error_handler(nullptr);
  const int rc = eos_init_with_options(&options);
  eos_set_default_error_handler();
  if (rc != EOS_SUCCESS) why = eos_last_error_message();
  return rc == EOS_SUCCESS;
}

/* "190-199, 900-909" from sorted IDs. */
std::string id_ranges(const std::vector<int> &ids) {
  std::string out;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(ids[i]);
    if (j > i) out += "-" + std::to_string(ids[j]);
    i = j + 1;
  }
  return out;
}

#if defined(EOS_PLANETARY)
/* A custom slot is configured when the parameter file names its file. */
bool configured(const planetary::RegistryEntry &e, const Parameters &params) {
  return e.kind != planetary::MaterialKind::custom || params.has(planetary::file_key(e));
}

/* A published table can be found: a table folder was given, or its key. */
bool locatable(const planetary::RegistryEntry &e, const Parameters &params,
               const InfoOptions &opt) {
  return e.kind != planetary::MaterialKind::table || !opt.tables.empty() ||
         params.has(planetary::file_key(e));
}
#endif

/* describe() without the count of materials loaded now: info loads none up
 * front, but each one on its own below. */
std::string describe_configuration() {
  std::istringstream in(describe());
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("Planetary materials loaded:", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

int run_info(std::ostream &out, std::ostream &err, const InfoOptions &opt) {
  std::string why;
  if (!init_with(opt, {}, why)) {
    err << "eoskit info: " << why << "\n";
    return 1;
  }
  out << describe_configuration();
  out << "Hydro dimension: " << EOSKIT_HYDRO_DIMENSION << "\n\n";
  eos_clean();
#if defined(EOS_PLANETARY)
  const Parameters params = opt.params.empty() ? Parameters() : Parameters::from_file(opt.params);
#endif

  out << "Functions (each material is loaded on its own, probed at its reference state and "
         "released; 'ok' = finite and consistent with that state to 1e-4):\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "  %-4s %-28s %-10s", "ID", "material", "family");
  out << buf;
  for (const auto &f : functions) {
    std::snprintf(buf, sizeof buf, " %-9s", f.label);
    out << buf;
  }
  out << "\n";
  int status = 0, n_ok = 0, n_failing = 0;
  std::vector<std::string> notes;
  std::vector<int> unconfigured, no_folder;
  std::vector<std::string> unconfigured_keys, families;
  const auto all = module::materials();
  /* One material at a time, so that a missing table costs only its row. */
  for (const auto &m : all) {
#if defined(EOS_PLANETARY)
    const planetary::RegistryEntry &e = *planetary::find_material(m.id);
    if (!locatable(e, params, opt)) {
      no_folder.push_back(m.id);
      continue;
    }
    if (!configured(e, params)) {
      if (std::find(families.begin(), families.end(), e.family) == families.end()) {
        families.push_back(e.family); /* one example key per family */
        unconfigured_keys.push_back(planetary::file_key(e));
      }
      unconfigured.push_back(m.id);
      continue;
    }
#endif
    std::snprintf(buf, sizeof buf, "  %-4d %-28.28s %-10.10s", m.id, m.name.c_str(),
                  m.family.c_str());
    out << buf;
    if (!init_with(opt, {m.id}, why)) {
      out << " (not loaded: see note " << notes.size() + 1 << ")\n";
      notes.push_back(std::to_string(m.id) + ": " + why);
      continue;
    }
    /* materials() also knows the reference state of a loaded material. */
    MaterialInfo loaded = m;
    for (const auto &l : module::materials())
      if (l.id == m.id) loaded = l;
    bool all_ok = true;
    for (const auto &r : probe_material(loaded)) {
      std::snprintf(buf, sizeof buf, " %-9s", r.ok ? "ok" : "FAIL");
      out << buf;
      all_ok = all_ok && r.ok;
    }
    out << "\n";
    if (all_ok) ++n_ok; else ++n_failing, status = 1;
    eos_clean();
  }
  if (!unconfigured.empty()) {
    out << "  " << id_ranges(unconfigured) << ": custom slots, not configured (to use one, set "
        << "its file key in the parameter file, e.g.";
    for (size_t i = 0; i < unconfigured_keys.size(); ++i)
      out << (i ? " or " : " ") << unconfigured_keys[i];
    out << "; 'eoskit materials' lists every key)\n";
  }
  if (!no_folder.empty())
    out << "  " << id_ranges(no_folder) << ": tables, not looked for: no table folder "
        << "(eoskit info --tables DIR, e.g. examples/EoSTables after get_eos_tables.sh)\n";
  out << "\n(" EOSKIT_ENTROPY
         " is "
#if defined(EOS_PLANETARY)
         "the specific entropy, J/K/kg in SI"
#else
         "SWIFT's entropic function P / rho^gamma; s is the specific entropy, J/K/kg in SI"
#endif
         ")\n";
  out << "Probed " << all.size() - unconfigured.size() - no_folder.size() << " of the "
      << all.size()
      << " materials: " << n_ok << " loaded with every function ok, " << n_failing
      << " loaded with a failing function, " << notes.size() << " not loaded (notes below)";
  if (!unconfigured.empty()) out << "; " << unconfigured.size() << " custom slots not configured";
  if (!no_folder.empty()) out << "; " << no_folder.size() << " tables without a table folder";
  out << ".\n";
  for (size_t i = 0; i < notes.size(); ++i) out << "note " << i + 1 << ": " << notes[i] << "\n";
  return status;
}

int run_materials(std::ostream &out, MaterialsFormat format) {
#if defined(EOS_PLANETARY)
  if (format == MaterialsFormat::list) {
    out << "# The planetary material registry (src/equation_of_state/planetary/materials.def)\n"
           "# for get_eos_tables.sh; generated by 'eoskit materials --list' (a test keeps it\n"
           "# current).  Columns: ID symbol kind family table-file bytes sha256 [sha256...];\n"
           "# '-' where there is none.\n";
    for (const auto &e : planetary::registry)
      out << e.id << " " << e.symbol << " " << planetary::kind_name(e.kind) << " " << e.family
          << " " << (e.table_file[0] ? e.table_file : "-") << " "
          << (e.table_bytes ? std::to_string(e.table_bytes) : std::string("-")) << " "
          << (e.table_sha256[0] ? e.table_sha256 : "-") << "\n";
    return 0;
  }
#else
  if (format == MaterialsFormat::list) {
    out << "# eoskit materials --list: only the planetary build has a material registry\n";
    return 0;
  }
#endif
  out << "# Materials of the " EOSKIT_EOS_NAME " build\n\n"
         "Generated from the registry by `eoskit materials` (a test keeps doc/materials.md "
         "equal to it).\n\n";
  out << "| ID | material | family | source |\n|---|---|---|---|\n";
  for (const auto &m : module::materials())
    out << "| " << m.id << " | " << m.name << " | " << m.family << " | " << m.source << " |\n";
#if defined(EOS_PLANETARY)
  out << "\nParameter keys (SWIFT's): `EoS:planetary_use_<symbol>: 1` selects a material when "
         "the run's MaterialIDs are not known; tables are found at "
         "`EoS:planetary_<key>_table_file` or by their standard name in the table folder. "
         "Kinds: `preset` (parameters built in), `custom` (your own parameter file or table, "
         "named by the key), `table` (a published table: "
         "`examples/EoSTables/get_eos_tables.sh --only ID` fetches it and checks its size "
         "and SHA-256).\n\n"
         "| ID | symbol | kind | table key or parameter file key | standard file | "
         "version_date | bytes | SHA-256 |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const auto &e : planetary::registry) {
    const std::string key = planetary::file_key(e);
    std::string sums = e.table_sha256;
    for (size_t at = 0; (at = sums.find(' ', at)) != std::string::npos; at += 4)
      sums.replace(at, 1, "`, `");
    out << "| " << e.id << " | `" << e.symbol << "` | " << planetary::kind_name(e.kind) << " | "
        << (key.empty() ? "-" : "`" + key + "`") << " | "
        << (e.table_file[0] ? e.table_file : "-") << " | "
        << (e.version_date ? std::to_string(e.version_date) : std::string("-")) << " | "
        << (e.table_bytes ? std::to_string(e.table_bytes) : std::string("-")) << " | "
        << (sums.empty() ? "-" : "`" + sums + "`") << " |\n";
  }
#endif
  return 0;
}

}  // namespace eoskit::cli
