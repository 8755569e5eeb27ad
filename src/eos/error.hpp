/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the C++ error type of the cold path.
 *
 * Every failure the library can detect (bad parameter, broken table, corrupt
 * HDF5 file) is thrown as an eoskit::Error carrying a status code from
 * eos_errno.h and a message that names the file, line or particle and what was
 * expected.  The extern "C" entry points catch it and hand it to the error
 * handler (see eos_errno.h). */
#ifndef EOSKIT_EOS_ERROR_HPP
#define EOSKIT_EOS_ERROR_HPP

#include <stdexcept>
#include <string>

#include "eos_errno.h"

namespace eoskit {

class Error : public std::runtime_error {
 public:
  Error(int status, const std::string &message)
      : std::runtime_error(message), status_(status) {}
  /* One of the EOS_E* codes of eos_errno.h. */
  int status() const noexcept { return status_; }

 private:
  int status_;
};

}  // namespace eoskit

#endif /* EOSKIT_EOS_ERROR_HPP */
