/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the HDF5 layout of the table cache (src/tables/table_cache.*).
 *
 * One file per prepared material, <cache dir>/<file_prefix><MaterialID>.h5:
 *   /                 attributes key, format_version, code_version
 *   /Params           the family's C parameter struct as opaque bytes, with
 *                     every pointer member cleared (attribute checksum)
 *   /Arrays/<name>    one 1-D dataset per array the struct points into
 *                     (attributes checksum and count)
 * Every group, dataset and attribute name the cache reads or writes is named
 * here and nowhere else. */
#ifndef EOSKIT_TABLES_CACHE_SCHEMA_HPP
#define EOSKIT_TABLES_CACHE_SCHEMA_HPP

namespace eoskit::tables::cache_schema {

/* Bump whenever the layout or the meaning of any stored byte changes. */
inline constexpr int format_version = 2;

inline constexpr const char *file_prefix = "eoskit-cache-material-";
inline constexpr const char *file_suffix = ".h5";
inline constexpr const char *temp_infix = ".tmp."; /* <file>.tmp.<pid>.<n>, renamed */

namespace root_attr {
inline constexpr const char *key = "key";                       /* string: the full key */
inline constexpr const char *format_version = "format_version"; /* int */
inline constexpr const char *code_version = "code_version";     /* string: EOSKIT_VERSION */
}  // namespace root_attr

namespace group {
inline constexpr const char *arrays = "Arrays";
}  // namespace group

namespace dataset {
inline constexpr const char *params = "Params"; /* uint8[sizeof params struct] */
}  // namespace dataset

namespace attr {
inline constexpr const char *checksum = "checksum"; /* uint64: XXH64 of the bytes, seed 0 */
inline constexpr const char *count = "count";       /* uint64: number of elements */
}  // namespace attr

/* Array (dataset) names, per family. */
namespace til {
inline constexpr const char *cold_u = "cold_u";
inline constexpr const char *cold_ux = "cold_ux";
inline constexpr const char *cold_uxx_r = "cold_uxx_r";
inline constexpr const char *cold_uxx_l = "cold_uxx_l";
/* u and du/dy of every isentrope node, [2 (i ny + j) + k]; du/dx and
 * d2u/dxdy are recomputed from them on load. */
inline constexpr const char *isen_u_uy = "isen_u_uy";
}  // namespace til
namespace sesame {
inline constexpr const char *log_rho = "log_rho";
inline constexpr const char *log_T = "log_T";
inline constexpr const char *log_u = "log_u";
inline constexpr const char *P = "P";
inline constexpr const char *log_P = "log_P";
inline constexpr const char *c = "c";
inline constexpr const char *s = "s";
inline constexpr const char *log_c = "log_c";
inline constexpr const char *idx_rho = "idx_rho";
}  // namespace sesame
namespace hm80 {
inline constexpr const char *log_P = "log_P";
inline constexpr const char *log_T = "log_T";
inline constexpr const char *isen_log_u = "isen_log_u";
inline constexpr const char *isen_s = "isen_s";
}  // namespace hm80

}  // namespace eoskit::tables::cache_schema

#endif /* EOSKIT_TABLES_CACHE_SCHEMA_HPP */
