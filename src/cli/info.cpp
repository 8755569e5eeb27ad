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

int run_info(std::ostream &out, std::ostream &err, const InfoOptions &opt) {
  /* Load every material the build supports, so that each row is probed. */
  std::vector<int> ids;
  for (const auto &m : module::materials()) ids.push_back(m.id);
  eos_init_options options{};
  options.parameter_file = opt.params.empty() ? nullptr : opt.params.c_str();
  options.table_directory = opt.tables.empty() ? nullptr : opt.tables.c_str();
  options.material_ids = ids.data();
  options.num_material_ids = ids.size();
  eos_set_error_handler(nullptr);
  const int rc = eos_init_with_options(&options);
  eos_set_default_error_handler();
  if (rc != EOS_SUCCESS) {
    err << "eoskit info: " << eos_last_error_message() << "\n";
    return 1;
  }
  out << describe();
  out << "Hydro dimension: " << EOSKIT_HYDRO_DIMENSION << "\n\n";
  out << "Functions (probed at each material's reference state: 'ok' = finite and "
         "consistent to 1e-4):\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "  %-4s %-24s %-12s", "ID", "material", "family");
  out << buf;
  for (const auto &f : functions) {
    std::snprintf(buf, sizeof buf, " %-9s", f.label);
    out << buf;
  }
  out << "\n";
  int status = 0;
  for (const auto &m : module::materials()) {
    std::snprintf(buf, sizeof buf, "  %-4d %-24.24s %-12.12s", m.id, m.name.c_str(),
                  m.family.c_str());
    out << buf;
    const auto results = probe_material(m);
    for (const auto &r : results) {
      std::snprintf(buf, sizeof buf, " %-9s", r.ok ? "ok" : "FAIL");
      out << buf;
      if (!r.ok) status = 1;
    }
    out << "\n";
  }
  out << "\n(" EOSKIT_ENTROPY
         " is "
#if defined(EOS_PLANETARY)
         "the specific entropy, J/K/kg in SI"
#else
         "SWIFT's entropic function P / rho^gamma; s is the specific entropy, J/K/kg in SI"
#endif
         ")\n";
  eos_clean();
  return status;
}

}  // namespace eoskit::cli
