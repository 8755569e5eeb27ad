/* eoskit eval: the scripting interface.  Input and output forms are stable. */
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
#include "eos/table_flags.hpp"

namespace eoskit::cli {

namespace {

struct Query {
  long line;
  int id;
  double rho, u; /* SI */
};

/* Parses one input line; returns false with a message for a malformed one,
 * true with `blank` set for blank or comment-only lines. */
bool parse_line(const std::string &raw, Query &q, bool &blank, std::string &problem) {
  const std::string text = raw.substr(0, raw.find('#'));
  std::istringstream in(text);
  std::vector<std::string> tok;
  for (std::string t; in >> t;) tok.push_back(t);
  blank = tok.empty();
  if (blank) return true;
  if (tok.size() != 3) {
    problem = "expected 3 fields 'MAT_ID RHO U', got " + std::to_string(tok.size());
    return false;
  }
  char *end = nullptr;
  const long id = std::strtol(tok[0].c_str(), &end, 10);
  if (*end != '\0' || id < 0 || id > 999) {
    problem = "MAT_ID '" + tok[0] + "' is not an integer in 0..999";
    return false;
  }
  q.id = int(id);
  const char *names[2] = {"RHO", "U"};
  double *vals[2] = {&q.rho, &q.u};
  for (int k = 0; k < 2; ++k) {
    *vals[k] = std::strtod(tok[k + 1].c_str(), &end);
    if (*end != '\0' || end == tok[k + 1].c_str()) {
      problem = std::string(names[k]) + " '" + tok[k + 1] + "' is not a number";
      return false;
    }
  }
  if (!std::isfinite(q.rho) || !(q.rho > 0.)) {
    problem = "RHO '" + tok[1] + "' must be a finite density > 0 (kg/m^3)";
    return false;
  }
  if (!std::isfinite(q.u) || q.u < 0.) {
    problem = "U '" + tok[2] + "' must be a finite specific internal energy >= 0 (J/kg)";
    return false;
  }
  return true;
}

}  // namespace

int run_eval(std::istream &in, std::ostream &out, std::ostream &err, const EvalOptions &opt) {
  /* Read everything first: the materials seen decide what is loaded. */
  std::vector<Query> queries;
  std::set<int> supported;
  for (const auto &m : module::materials()) supported.insert(m.id);
  int status = 0;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    Query q{n, 0, 0., 0.};
    bool blank = false;
    std::string problem;
    if (!parse_line(line, q, blank, problem)) {
      err << "eoskit eval: <stdin>:" << n << ": " << problem << "\n";
      status = 1;
      continue;
    }
    if (blank) continue;
    if (!supported.count(q.id)) {
      std::ostringstream ids;
      for (int id : supported) ids << (ids.tellp() > 0 ? ", " : "") << id;
      err << "eoskit eval: <stdin>:" << n << ": material " << q.id
          << " is not available in this build (" EOSKIT_EOS_NAME ": " << ids.str() << ")\n";
      status = 1;
      continue;
    }
    queries.push_back(q);
  }

  std::vector<int> ids;
  for (const auto &q : queries)
    if (std::find(ids.begin(), ids.end(), q.id) == ids.end()) ids.push_back(q.id);
  eos_init_options options{};
  options.parameter_file = opt.params.empty() ? nullptr : opt.params.c_str();
  options.table_directory = opt.tables.empty() ? nullptr : opt.tables.c_str();
  options.material_ids = ids.data();
  options.num_material_ids = ids.size();
#if defined(EOS_PLANETARY)
  options.verbose = 1;
#endif
  eos_set_error_handler(nullptr);
  const int rc = eos_init_with_options(&options);
  eos_set_default_error_handler();
  if (rc != EOS_SUCCESS) {
    err << "eoskit eval: " << eos_last_error_message() << "\n";
    return 1;
  }

#if defined(EOS_PLANETARY)
  {
    std::ostringstream loaded;
    int n = 0;
    for (const auto &m : module::materials())
      if (m.loaded) loaded << (n++ ? ", " : "") << m.id << " (" << m.name << ")";
    err << "eoskit eval: loaded " << n << " of " << supported.size()
        << " materials, only those in the input: " << (n ? loaded.str() : "none") << "\n";
  }
#endif
  const double f_rho = eos_internal_to_si(eos_quantity_density);
  const double f_u = eos_internal_to_si(eos_quantity_specific_energy);
  const double f_P = eos_internal_to_si(eos_quantity_pressure);
  const double f_c = eos_internal_to_si(eos_quantity_velocity);
  const double f_T = eos_internal_to_si(eos_quantity_temperature);
  const double f_s = eos_internal_to_si(eos_quantity_specific_entropy);
  char buf[256];
  OutOfTableCounts outside;
  for (const auto &q : queries) {
    const float rho = float(q.rho / f_rho), u = float(q.u / f_u);
    const double P = EOSKIT_CALL(gas_pressure_from_internal_energy, rho, u, q.id) * f_P;
    const double c = EOSKIT_CALL(gas_soundspeed_from_internal_energy, rho, u, q.id) * f_c;
    const double T = EOSKIT_CALL(gas_temperature_from_internal_energy, rho, u, q.id) * f_T;
    const double s =
        EOSKIT_CALL(gas_specific_entropy_from_internal_energy, rho, u, q.id) * f_s;
    std::snprintf(buf, sizeof buf, "%d %.9g %.9g %.9g %.9g %.9g %.9g\n", q.id, q.rho, q.u, P,
                  c, T, s);
    out << buf;
    outside.add(q.id, out_of_table(rho, u, q.id));
  }
  err << outside.report("eoskit eval: ");
  eos_clean();
  return status;
}

}  // namespace eoskit::cli
