/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: counts of states outside the tables of their materials. */
#include "table_flags.hpp"

#include <sstream>

#include "eos.h"
#include "module.hpp"

namespace eoskit {

void OutOfTableCounts::add(int mat_id, int flags) {
  Counts &c = by_material_[mat_id];
  ++c.states;
  if (!flags) return;
  ++c.outside;
  for (int b = 0; b < 5; ++b) c.flag[b] += (flags >> b) & 1;
}

void OutOfTableCounts::merge(const OutOfTableCounts &other) {
  for (const auto &[id, o] : other.by_material_) {
    Counts &c = by_material_[id];
    c.states += o.states;
    c.outside += o.outside;
    for (int b = 0; b < 5; ++b) c.flag[b] += o.flag[b];
  }
}

long OutOfTableCounts::outside() const {
  long n = 0;
  for (const auto &kv : by_material_) n += kv.second.outside;
  return n;
}

std::string OutOfTableCounts::report(const std::string &prefix) const {
  std::map<int, std::string> names;
  for (const auto &m : module::materials()) names[m.id] = m.name;
  std::ostringstream out;
  for (const auto &[id, c] : by_material_) {
    if (!c.outside) continue;
    out << prefix << "material " << id << " (" << names[id] << "): " << c.outside << " of "
        << c.states << " states outside its table (density below " << c.flag[0] << ", above "
        << c.flag[1] << "; u below " << c.flag[2] << ", above " << c.flag[3];
    if (c.flag[4]) out << "; not loaded " << c.flag[4];
    out << ")\n";
  }
  return out.str();
}

}  // namespace eoskit
