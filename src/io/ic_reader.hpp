/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: reader of SWIFT-format HDF5 initial conditions (gas, PartType0).
 *
 * Reads /Header, the optional /Units and /PartType0, converts every field from
 * the file's units to the internal ones, and validates everything a run
 * relies on.  Any problem -- a file that is not HDF5, truncated or corrupted,
 * a missing or misshapen dataset, a bad value, duplicate IDs, an unknown
 * MaterialID -- is thrown as eoskit::Error naming the file, the dataset and
 * the first offending particle.  See doc/hdf5_io.md. */
#ifndef EOSKIT_IO_IC_READER_HPP
#define EOSKIT_IO_IC_READER_HPP

#include <string>

#include "eos/units.hpp"
#include "io/particles.hpp"

namespace eoskit::io {

/* Reads the gas particles of `path` in the units `internal`, and fills
 * `header` (box, dimension, time in internal units; periodic from the
 * optional Header:Periodic, else false).  With `require_material_ids` a
 * missing MaterialIDs dataset is an error; without it the particles get
 * material 0.  MaterialIDs, when present, must be known to the build.
 * Throws eoskit::Error with EOS_EFILE (cannot open, not HDF5), EOS_EPARSE
 * (layout, shapes, types, unreadable data), EOS_EINVAL (values, IDs,
 * header flags) or EOS_EMATERIAL (unknown MaterialIDs). */
ParticleSet read_initial_conditions(const std::string &path, const UnitSystem &internal,
                                    SimHeader &header, bool require_material_ids);

}  // namespace eoskit::io

#endif /* EOSKIT_IO_IC_READER_HPP */
