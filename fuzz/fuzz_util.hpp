/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit fuzzers: shared helpers.  The readers take a path, so each input
 * is written to a private temporary file first. */
#ifndef EOSKIT_FUZZ_UTIL_HPP
#define EOSKIT_FUZZ_UTIL_HPP

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace eoskit_fuzz {

/* A temporary file holding the input, removed when this goes out of scope. */
class TempFile {
 public:
  TempFile(const std::uint8_t *data, std::size_t size) {
    const char *dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/eoskit-fuzz-XXXXXX";
    const int fd = mkstemp(&path_[0]);
    if (fd < 0) std::abort();
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = write(fd, data + done, size - done);
      if (n <= 0) std::abort();
      done += std::size_t(n);
    }
    close(fd);
  }
  ~TempFile() { unlink(path_.c_str()); }
  TempFile(const TempFile &) = delete;
  TempFile &operator=(const TempFile &) = delete;
  const std::string &path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace eoskit_fuzz

#endif /* EOSKIT_FUZZ_UTIL_HPP */
