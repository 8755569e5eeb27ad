/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: checkpoint files (see restart.hpp). */
#include "restart.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "eos/error.hpp"
#include "eoskit_config.h"

namespace eoskit::sph {

namespace {

constexpr char kMagic[16] = "EOSKIT-RESTART\n";
constexpr std::uint32_t kVersion = 2; /* 2: the out-of-table counts at the end */
/* magic, version, fingerprint, payload size; then the payload and its checksum. */
constexpr size_t kHeader = sizeof kMagic + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);

std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)v);
  return b;
}

}  // namespace

std::uint64_t fnv1a(const void *data, size_t n, std::uint64_t h) {
  const unsigned char *p = static_cast<const unsigned char *>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

RestartConfig restart_from_parameters(const Parameters &params) {
  RestartConfig c;
  if (!params.has_section("Restarts")) return c;
  c.enabled = params.get_flag("Restarts:enable", true);
  c.delta_hours = params.get_positive("Restarts:delta_hours", c.delta_hours,
                                      "a positive number of hours");
  c.delta_steps = params.get_int("Restarts:delta_steps", c.delta_steps, "an integer >= 0");
  if (c.delta_steps < 0)
    params.invalid("Restarts:delta_steps", "negative", "an integer >= 0 (0: by delta_hours only)");
  c.subdir = params.get_string("Restarts:subdir", c.subdir, "a folder name");
  c.basename = params.get_string("Restarts:basename", c.basename, "a file name prefix");
  if (c.basename.empty()) params.invalid("Restarts:basename", "empty", "a file name prefix");
  c.stop_steps = params.get_int("Restarts:stop_steps", c.stop_steps, "an integer >= 1");
  if (c.stop_steps < 1) params.invalid("Restarts:stop_steps", "below 1", "an integer >= 1");
  c.onexit = params.get_flag("Restarts:onexit", c.onexit);
  return c;
}

std::string restart_file(const RestartConfig &c, const std::string &output_dir) {
  const std::filesystem::path dir =
      std::filesystem::path(output_dir.empty() ? "." : output_dir) / c.subdir;
  return (dir / (c.basename + ".rst")).string();
}

std::uint64_t restart_fingerprint(const std::string &ic_file, const Parameters &params) {
  std::ifstream in(ic_file, std::ios::binary);
  if (!in)
    throw Error(EOS_EFILE, "sph: cannot read the initial conditions '" + ic_file +
                               "' for the run's fingerprint");
  std::uint64_t h = fnv1a(nullptr, 0);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(buf, (size_t)in.gcount(), h);
  }
  for (const auto &kv : params.entries()) {
    if (kv.first.rfind("Restarts:", 0) == 0 || kv.first == "TimeIntegration:time_end") continue;
    const std::string line = kv.first + "=" + kv.second + "\n";
    h = fnv1a(line.data(), line.size(), h);
  }
  const std::string build = EOSKIT_EOS_NAME " " EOSKIT_GAMMA_NAME " " +
                            std::to_string(EOSKIT_HYDRO_DIMENSION);
  return fnv1a(build.data(), build.size(), h);
}

void write_restart_file(const std::string &path, std::uint64_t fingerprint,
                        const RestartBuffer &payload) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  if (ec)
    throw Error(EOS_EFILE, "sph: cannot create the restart folder '" +
                               target.parent_path().string() + "': " + ec.message());
  const std::string tmp = path + ".tmp." + std::to_string((long)getpid());
  auto fail = [&](const char *what) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(EOS_EFILE, "sph: cannot " + std::string(what) + " the restart file '" + tmp +
                               "': " + why);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail("create");
  const std::string &p = payload.bytes();
  const std::uint64_t size = p.size(), sum = fnv1a(p.data(), p.size());
  std::string head(kMagic, sizeof kMagic);
  head.append(reinterpret_cast<const char *>(&kVersion), sizeof kVersion);
  head.append(reinterpret_cast<const char *>(&fingerprint), sizeof fingerprint);
  head.append(reinterpret_cast<const char *>(&size), sizeof size);
  for (const std::string *part : {(const std::string *)&head, &p}) {
    const char *d = part->data();
    size_t left = part->size();
    while (left > 0) {
      const ssize_t w = ::write(fd, d, left);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        ::close(fd);
        fail("write");
      }
      d += w;
      left -= (size_t)w;
    }
  }
  if (::write(fd, &sum, sizeof sum) != (ssize_t)sizeof sum || ::fsync(fd) != 0) {
    ::close(fd);
    fail("write");
  }
  if (::close(fd) != 0) fail("close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  /* The rename itself on disk. */
  const int dfd = ::open(target.has_parent_path() ? target.parent_path().c_str() : ".", O_RDONLY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

RestartReader::RestartReader(const std::string &path, std::uint64_t fingerprint) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(EOS_EFILE, "sph: cannot open the restart file '" + path + "' (" +
                               std::strerror(errno) + "): nothing to continue");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string file = all.str();
  const std::string bad = "sph: restart file '" + path + "': ";
  if (file.size() < sizeof kMagic || file.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw Error(EOS_EINVAL, bad + "not an eoskit restart file (no EOSKIT-RESTART header)");
  if (file.size() < kHeader + sizeof(std::uint64_t))
    throw Error(EOS_EINVAL, bad + "truncated (" + std::to_string(file.size()) +
                                " bytes, shorter than its header)");
  std::uint32_t version;
  std::uint64_t fp, size, sum;
  size_t at = sizeof kMagic;
  std::memcpy(&version, file.data() + at, sizeof version);
  at += sizeof version;
  std::memcpy(&fp, file.data() + at, sizeof fp);
  at += sizeof fp;
  std::memcpy(&size, file.data() + at, sizeof size);
  if (version != kVersion)
    throw Error(EOS_EINVAL, bad + "format version " + std::to_string(version) +
                                ", this eoskit reads version " + std::to_string(kVersion));
  if (file.size() != kHeader + size + sizeof sum)
    throw Error(EOS_EINVAL, bad + (file.size() < kHeader + size + sizeof sum ? "truncated" : "too long") +
                                ": " + std::to_string(file.size()) + " bytes, the header says " +
                                std::to_string(kHeader + size + sizeof sum));
  std::memcpy(&sum, file.data() + kHeader + size, sizeof sum);
  bytes_ = file.substr(kHeader, size);
  if (fnv1a(bytes_.data(), bytes_.size()) != sum)
    throw Error(EOS_EINVAL, bad + "checksum mismatch (the file is damaged)");
  if (fp != fingerprint)
    throw Error(EOS_EINVAL, bad + "written by another run (fingerprint " + hex(fp) +
                                ", this run's initial conditions and parameters give " +
                                hex(fingerprint) + "): give the same initial conditions and "
                                "parameter file (only TimeIntegration:time_end and Restarts: "
                                "may change)");
}

void RestartReader::need(size_t n) const {
  if (pos_ + n > bytes_.size())
    throw Error(EOS_EINVAL, "sph: restart file '" + path_ + "': its payload ends early (" +
                                std::to_string(bytes_.size()) + " bytes)");
}

void RestartReader::mismatch(const char *what, size_t got, size_t want) const {
  throw Error(EOS_EINVAL, "sph: restart file '" + path_ + "': " + what + " has " +
                              std::to_string(got) + " entries, the run has " +
                              std::to_string(want) + " particles");
}

void RestartReader::finish() const {
  if (pos_ != bytes_.size())
    throw Error(EOS_EINVAL, "sph: restart file '" + path_ + "': " +
                                std::to_string(bytes_.size() - pos_) +
                                " bytes left over after the run's state");
}

}  // namespace eoskit::sph
