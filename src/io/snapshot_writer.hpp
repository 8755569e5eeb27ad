/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: SWIFT-style HDF5 snapshots of the gas particles.
 *
 * The layout (see doc/hdf5_io.md and io/hdf5_schema.hpp) is SWIFT's: /Header,
 * /Units (internal units in cgs), /Cosmology, /PartType0 with unit exponent
 * and conversion attributes on every dataset, and /Parameters holding every
 * parameter as a "Section:key" string attribute.  A snapshot is a valid
 * initial-conditions file for read_initial_conditions(). */
#ifndef EOSKIT_IO_SNAPSHOT_WRITER_HPP
#define EOSKIT_IO_SNAPSHOT_WRITER_HPP

#include <csignal>
#include <string>

#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "io/particles.hpp"

namespace eoskit::io {

/* Writes `p` (internal units) to `path`.  The file is written under a
 * temporary name in the same folder and renamed to `path` only once complete,
 * so `path` is never left half-written.  x, v, m, h, u and id must have
 * p.size() entries; rho, P, s and T are written when not empty (and must then
 * have p.size() entries); mat_id must have p.size() entries, or be empty in a
 * non-planetary build (written as material 0).  Throws eoskit::Error
 * (EOS_EINVAL for inconsistent arrays, EOS_EFILE when the file cannot be
 * written). */
void write_snapshot(const std::string &path, const ParticleSet &p, const SimHeader &h,
                    const UnitSystem &internal, const Parameters &params);

/* The same layout with SWIFT's initial-conditions names where they differ
 * from the snapshot ones (SmoothingLength, InternalEnergy, Density: the
 * names SWIFT's IC reader asks for), so that SWIFT reads the file as ICs. */
void write_initial_conditions(const std::string &path, const ParticleSet &p, const SimHeader &h,
                              const UnitSystem &internal, const Parameters &params);

/* The file being written (one at a time): removed by InterruptCleanup's
 * signal handler until done() or destruction. */
class UnfinishedFile {
 public:
  explicit UnfinishedFile(const std::string &path);
  ~UnfinishedFile() { done(); }
  void done();
  UnfinishedFile(const UnfinishedFile &) = delete;
  UnfinishedFile &operator=(const UnfinishedFile &) = delete;
};

/* While alive, SIGINT and SIGTERM remove the unfinished file (a snapshot's
 * temporary file: finished snapshots are never touched), print
 * "<program>: interrupted by SIGINT/SIGTERM[; removed ...]" on stderr and
 * end the process by the same signal (a non-zero exit status).  A signal
 * that was ignored when it is created stays ignored. */
class InterruptCleanup {
 public:
  explicit InterruptCleanup(const char *program);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup &) = delete;
  InterruptCleanup &operator=(const InterruptCleanup &) = delete;

 private:
  struct sigaction *old_[2];
};

}  // namespace eoskit::io

#endif /* EOSKIT_IO_SNAPSHOT_WRITER_HPP */
