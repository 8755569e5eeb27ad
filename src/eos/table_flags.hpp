/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: counts of states outside the tables of their materials
 * (gas_out_of_table_from_internal_energy, eos_table_flag in eos.h), for the
 * reports of eoskit eval and the SPH driver. */
#ifndef EOSKIT_EOS_TABLE_FLAGS_HPP
#define EOSKIT_EOS_TABLE_FLAGS_HPP

#include <map>
#include <string>
#include <vector>

namespace eoskit {

class OutOfTableCounts {
 public:
  /* One state of material mat_id with these flags (0: inside its table). */
  void add(int mat_id, int flags);
  void merge(const OutOfTableCounts &other);
  /* States with any flag, over every material. */
  long outside() const;
  /* Every state counted, over every material. */
  long states() const;
  /* The counts as numbers (8 per material: ID, states, outside, the five
   * flag bits), for a checkpoint; restore() takes them back and throws
   * EOS_EINVAL when they are not such a list. */
  std::vector<long long> serialise() const;
  void restore(const std::vector<long long> &v);
  bool operator==(const OutOfTableCounts &o) const;
  /* One line per material with states outside its table, e.g.
   *   <prefix>material 300 (SESAME iron 2140): 3 of 10 states outside its
   *   table (density below 1, above 0; u below 2, above 0)
   * and "" when there are none. */
  std::string report(const std::string &prefix) const;

 private:
  struct Counts {
    long states = 0, outside = 0;
    long flag[5] = {}; /* per bit of eos_table_flag */
  };
  std::map<int, Counts> by_material_;
};

}  // namespace eoskit

#endif /* EOSKIT_EOS_TABLE_FLAGS_HPP */
