/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: counts of states outside the tables of their materials. */
#include "table_flags.hpp"

#include <sstream>
#include <utility>

#include "eos.h"
#include "error.hpp"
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

long OutOfTableCounts::states() const {
  long n = 0;
  for (const auto &kv : by_material_) n += kv.second.states;
  return n;
}

std::vector<long long> OutOfTableCounts::serialise() const {
  std::vector<long long> v;
  for (const auto &[id, c] : by_material_) {
    v.insert(v.end(), {id, c.states, c.outside});
    for (long f : c.flag) v.push_back(f);
  }
  return v;
}

void OutOfTableCounts::restore(const std::vector<long long> &v) {
  constexpr size_t per = 8;
  if (v.size() % per != 0)
    throw Error(EOS_EINVAL, "out-of-table counts: " + std::to_string(v.size()) +
                                " numbers (expected 8 per material)");
  std::map<int, Counts> m;
  for (size_t k = 0; k < v.size(); k += per) {
    Counts &c = m[static_cast<int>(v[k])];
    c.states = static_cast<long>(v[k + 1]);
    c.outside = static_cast<long>(v[k + 2]);
    for (int b = 0; b < 5; ++b) c.flag[b] = static_cast<long>(v[k + 3 + b]);
  }
  by_material_ = std::move(m);
}

bool OutOfTableCounts::operator==(const OutOfTableCounts &o) const {
  return serialise() == o.serialise();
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
