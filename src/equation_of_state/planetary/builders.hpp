/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: building planetary materials (the cold path behind init.cpp).
 *
 * Each family has one builder that validates its parameters or table, does
 * all preparation (cold curves, isentropes, log tables), converts to
 * internal units and fills the family's C parameter struct.  Arrays the C
 * struct points into are owned by the returned MaterialStorage, which lives
 * until eos_clean(). */
#ifndef EOSKIT_PLANETARY_BUILDERS_HPP
#define EOSKIT_PLANETARY_BUILDERS_HPP

#include <memory>
#include <string>
#include <vector>

#include "eos/module.hpp"
#include "equation_of_state.h"
#include "registry.hpp"

namespace eoskit {
class Parameters;
class UnitSystem;
}  // namespace eoskit

namespace eoskit::planetary {

struct MaterialStorage {
  virtual ~MaterialStorage() = default;
};

struct BuildContext {
  const RegistryEntry &entry;
  const Parameters &params;
  const UnitSystem &units;
  std::string table_directory; /* "" when none was given */
  bool verbose;
  /* Folder of the HDF5 cache of prepared materials (tables/table_cache.hpp);
   * "" (the default): no cache. */
  std::string cache_directory = {};
};

/* The table file of a table material: EoS:planetary_<key>_table_file if set
 * (relative paths as given), else <table_directory>/<standard file name>.
 * A missing file is an error naming the key, every path tried and the
 * get_eos_tables.sh line that fetches it. */
std::string locate_table(const BuildContext &ctx);

/* Per family (families.def), in its builder file:
 *   build_<token>:    validates the parameters or table named by ctx, prepares
 *                     everything the kernels read and fills `out`;
 *   describe_<token>: the output policy, domain (with the reference state)
 *                     and seams of a built material, internal units. */
#define EOSKIT_FAMILY_BUILDER_(token, unused)                                              \
  std::unique_ptr<MaterialStorage> build_##token(const BuildContext &ctx, token##_params &out); \
  MaterialDescription describe_##token(const token##_params &p, const UnitSystem &units);
EOS_PLANETARY_FAMILIES(EOSKIT_FAMILY_BUILDER_, ~)
#undef EOSKIT_FAMILY_BUILDER_

/* The optional resampled grid of a prepared SESAME-style table
 * (EoS:table_resample_cells_per_octave, sesame_rs_cell): cpo cells per
 * octave, a power of 2 from 1 to 256.  Fills out and points p's rs_* fields
 * at it; false (p unchanged but rs_P = NULL) if it would need more than
 * kResampleMaxNodes nodes (out.n_rho x out.n_u say how many).  A cell
 * where the grid misses the exact kernel by more than `tolerance` at its
 * test points takes the exact path for that function (rs_exact; INFINITY:
 * every cell interpolated). */
struct SesameResampled {
  std::vector<float> P, c, T, s;
  std::vector<unsigned char> exact; /* per cell: SESAME_RS_EXACT_* bits */
  size_t n_rho = 0, n_u = 0;
  double exact_fraction = 0; /* share of the cells with an exact-path bit */
};
constexpr size_t kResampleMaxNodes = size_t(1) << 22;
constexpr double kResampleTolerance = 1e-2;
bool resample_sesame(SESAME_params &p, int cpo, SesameResampled &out,
                     double tolerance = kResampleTolerance);

}  // namespace eoskit::planetary

#endif /* EOSKIT_PLANETARY_BUILDERS_HPP */
