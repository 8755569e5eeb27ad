/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: checkpoint files (SWIFT's Restarts: section).
 *
 * A checkpoint holds the whole state of a run after a step (particles,
 * hydro and gravity fields, time, step, snapshot and statistics counters),
 * so that `eoskit sph --restart` continues bit for bit.  Layout: the magic
 * "EOSKIT-RESTART\n", a format version, the run's fingerprint (FNV-1a 64 of
 * the initial conditions' bytes, the parameters except Restarts: and
 * TimeIntegration:time_end, and the build's EoS, gamma and dimension), the
 * payload size, the payload, and its FNV-1a 64 checksum.  Written to
 * NAME.tmp.<pid>, fsync'ed, then renamed over NAME (and the folder fsync'ed),
 * so a kill at any moment leaves the previous checkpoint whole. */
#ifndef EOSKIT_SPH_RESTART_HPP
#define EOSKIT_SPH_RESTART_HPP

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "eos/parameters.hpp"

namespace eoskit::sph {

struct RestartConfig {
  bool enabled = false;            /* Restarts:enable (SWIFT's default 1 once the section is there) */
  double delta_hours = 5.;         /* Restarts:delta_hours: wall-clock hours between checkpoints */
  long delta_steps = 0;            /* Restarts:delta_steps (eoskit): steps between checkpoints, 0 off */
  std::string subdir = "restart";  /* Restarts:subdir, below the output folder */
  std::string basename = "eoskit"; /* Restarts:basename: the file is subdir/basename.rst */
  long stop_steps = 100;           /* Restarts:stop_steps: steps between looks for subdir/stop */
  bool onexit = false;             /* Restarts:onexit: a checkpoint at the end of the run */
  std::uint64_t fingerprint = 0;   /* of this run (restart_fingerprint) */
};

/* Reads Restarts: (absent: no checkpoints). */
RestartConfig restart_from_parameters(const Parameters &params);

/* subdir/basename.rst below output_dir. */
std::string restart_file(const RestartConfig &c, const std::string &output_dir);

/* FNV-1a 64 of the IC file's bytes and the parameters (see above).  Throws
 * EOS_EFILE naming the IC file when it cannot be read. */
std::uint64_t restart_fingerprint(const std::string &ic_file, const Parameters &params);

std::uint64_t fnv1a(const void *data, size_t n, std::uint64_t h = 14695981039346656037ull);

/* The payload, written and read field by field in the same order. */
class RestartBuffer {
 public:
  template <class T>
  void put(const T &v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain data only");
    bytes_.append(reinterpret_cast<const char *>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T> &v) {
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(T));
  }
  const std::string &bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class RestartReader {
 public:
  /* Reads and checks the file: magic, version, checksum, size and the
   * fingerprint against `fingerprint`; EOS_EFILE / EOS_EINVAL naming the
   * file and what is wrong. */
  RestartReader(const std::string &path, std::uint64_t fingerprint);
  template <class T>
  void get(T &v) {
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
  }
  template <class T>
  void get(std::vector<T> &v) {
    std::uint64_t n = 0;
    get(n);
    if (n > (bytes_.size() - pos_) / sizeof(T)) need(bytes_.size() + 1);
    v.resize(n);
    if (n) std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  /* A vector that must hold n entries (the run's particle count). */
  template <class T>
  void get(std::vector<T> &v, size_t n, const char *what) {
    get(v);
    if (v.size() != n) mismatch(what, v.size(), n);
  }
  /* Throws unless every byte was read. */
  void finish() const;
  const std::string &path() const { return path_; }

 private:
  void need(size_t n) const;
  [[noreturn]] void mismatch(const char *what, size_t got, size_t want) const;
  std::string path_, bytes_;
  size_t pos_ = 0;
};

/* Writes the file atomically (see above); EOS_EFILE naming the file. */
void write_restart_file(const std::string &path, std::uint64_t fingerprint,
                        const RestartBuffer &payload);

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_RESTART_HPP */
