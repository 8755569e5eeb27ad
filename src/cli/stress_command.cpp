/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit stress (see doc/stress.md). */
#include "cli/stress_command.hpp"

#include <cstdlib>
#include <ostream>
#include <sstream>
#include <vector>

#include "stress/stress.hpp"

namespace eoskit::cli {

namespace {

/* "100,101,300-303" -> {100, 101, 300, 301, 302, 303}; false on bad syntax. */
bool parse_ids(const std::string &text, std::vector<int> &ids, std::string &why) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto dash = item.find('-', 1);
    char *end = nullptr;
    const long lo = std::strtol(item.c_str(), &end, 10);
    long hi = lo;
    if (dash != std::string::npos) {
      if (end != item.c_str() + dash) goto bad;
      hi = std::strtol(item.c_str() + dash + 1, &end, 10);
    }
    if (*end != '\0' || lo < 0 || hi < lo || hi > 999) goto bad;
    for (long id = lo; id <= hi; ++id) ids.push_back(int(id));
    continue;
  bad:
    why = "--materials: '" + item + "' is not a MaterialID or a range A-B of MaterialIDs (0-999)";
    return false;
  }
  if (ids.empty()) {
    why = "--materials: no MaterialID given";
    return false;
  }
  return true;
}

}  // namespace

int run_stress(const StressOptions &opt, std::ostream &out, std::ostream &err) {
  stress::Options o;
  o.long_mode = opt.long_mode;
  o.params = opt.params;
  o.tables = opt.tables;
  o.seed = opt.seed;
  o.threads = opt.threads;
  std::string why;
  if (!opt.materials.empty() && !parse_ids(opt.materials, o.materials, why)) {
    err << "eoskit stress: " << why << "\n";
    return 2;
  }
  const stress::Report r = stress::run(o, why);
  if (!why.empty()) {
    err << "eoskit stress: " << why << "\n";
    return 2;
  }
  stress::print(r, out);
  return r.violations() ? 1 : 0;
}

}  // namespace eoskit::cli
