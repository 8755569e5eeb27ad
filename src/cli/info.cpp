/* eoskit info: configuration, units and the material x function matrix. */
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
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

}  // namespace

int run_info(std::ostream &out, std::ostream &err, const InfoOptions &opt) {
  std::string why;
  if (!init_with(opt, {}, why)) {
    err << "eoskit info: " << why << "\n";
    return 1;
  }
  out << describe();
  out << "Hydro dimension: " << EOSKIT_HYDRO_DIMENSION << "\n\n";
  eos_clean();

  out << "Functions (each probed at the material's reference state: 'ok' = finite and "
         "consistent with that state to 1e-4):\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "  %-4s %-28s %-10s", "ID", "material", "family");
  out << buf;
  for (const auto &f : functions) {
    std::snprintf(buf, sizeof buf, " %-9s", f.label);
    out << buf;
  }
  out << "\n";
  int status = 0;
  std::vector<std::string> notes;
  /* One material at a time, so that a missing table costs only its row. */
  for (const auto &m : module::materials()) {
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
    for (const auto &r : probe_material(loaded)) {
      std::snprintf(buf, sizeof buf, " %-9s", r.ok ? "ok" : "FAIL");
      out << buf;
      if (!r.ok) status = 1;
    }
    out << "\n";
    eos_clean();
  }
  out << "\n(" EOSKIT_ENTROPY
         " is "
#if defined(EOS_PLANETARY)
         "the specific entropy, J/K/kg in SI"
#else
         "SWIFT's entropic function P / rho^gamma; s is the specific entropy, J/K/kg in SI"
#endif
         ")\n";
  for (size_t i = 0; i < notes.size(); ++i) out << "note " << i + 1 << ": " << notes[i] << "\n";
  return status;
}

int run_materials(std::ostream &out) {
  out << "# Materials of the " EOSKIT_EOS_NAME " build\n\n"
         "Generated from the registry by `eoskit materials` (a test keeps doc/materials.md "
         "equal to it).\n\n";
  out << "| ID | material | family | source |\n|---|---|---|---|\n";
  for (const auto &m : module::materials())
    out << "| " << m.id << " | " << m.name << " | " << m.family << " | " << m.source << " |\n";
#if defined(EOS_PLANETARY)
  out << "\nParameter keys (SWIFT's): `EoS:planetary_use_<symbol>: 1` selects a material when "
         "the run's MaterialIDs are not known; tables are found at "
         "`EoS:planetary_<key>_table_file` or by their standard name in the table folder.\n\n"
         "| ID | symbol | table key or parameter file key | standard file | version_date |\n"
         "|---|---|---|---|---|\n";
  for (const auto &e : planetary::registry) {
    const std::string family = e.family;
    std::string key = "-";
    if (family == "Til" && std::string(e.key).rfind("Til_custom", 0) == 0)
      key = std::string("`EoS:planetary_") + e.key + "_param_file`";
    else if (family == "HM80" || family == "SESAME")
      key = std::string("`EoS:planetary_") + e.key + "_table_file`";
    out << "| " << e.id << " | `" << e.symbol << "` | " << key << " | "
        << (e.table_file[0] ? e.table_file : "-") << " | "
        << (e.version_date ? std::to_string(e.version_date) : std::string("-")) << " |\n";
  }
#endif
  return 0;
}

}  // namespace eoskit::cli
