/* eoskit info: configuration, units and the material x function matrix. */
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
#include "eos/state.hpp"
#include "probe.hpp"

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

}  // namespace eoskit::cli
