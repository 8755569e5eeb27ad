/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: writers of SWIFT's two planetary text-table formats, the inverse
 * of table_reader.hpp.
 *
 * The header is SWIFT's (11 '#' lines for HM80, 12 for SESAME-style, the
 * first one "# Material <name>"), then the version_date, the grid and the
 * data in the file order the readers expect (HM80: i_rho outer, i_u inner;
 * SESAME: T outer, rho inner).  Every number is written in its shortest
 * form that reads back to the same double (std::to_chars), so that
 * read_*_table() returns the written arrays bit for bit; NaN is written
 * "nan" (its sign and payload are not kept), infinities "inf" / "-inf".
 * What a reader would refuse is refused before anything is written.  See
 * doc/tables.md. */
#ifndef EOSKIT_TABLES_TABLE_WRITER_HPP
#define EOSKIT_TABLES_TABLE_WRITER_HPP

#include <string>

#include "tables/table_reader.hpp"

namespace eoskit {
namespace tables {

/* Writes `t` (num_rho, num_T, rho, T, u, P, c, s, version_date; path and
 * rho_line are ignored) to `path`.  Throws eoskit::Error: EOS_EINVAL naming
 * the field and index when the table is not one read_sesame_table() reads
 * (a count outside 2..kMaxAxisPoints, an array of the wrong size, an axis
 * entry that is not finite, negative or not strictly increasing, a
 * version_date that is not a YYYYMMDD date, a material name with a line
 * break); EOS_EFILE when the file cannot be written (nothing is left at
 * `path` then). */
void write_sesame_table(const std::string &path, const SesameTable &t,
                        const std::string &material);

/* Writes `t` (num_rho, num_u, log_rho_min/max, log_u_min/max, P, T,
 * version_date; the steps are the reader's, derived from the limits).  The
 * same errors as write_sesame_table(); the limits must be finite with
 * max > min. */
void write_hm80_table(const std::string &path, const Hm80Table &t, const std::string &material);

}  // namespace tables
}  // namespace eoskit

#endif /* EOSKIT_TABLES_TABLE_WRITER_HPP */
