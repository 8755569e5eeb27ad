/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: turning C++ exceptions into status codes at the C boundary. */
#ifndef EOSKIT_EOS_REPORT_HPP
#define EOSKIT_EOS_REPORT_HPP

#include <string>

namespace eoskit {

/* Stores the message, calls the error handler, returns status. */
int report_error(int status, const std::string &message, const char *file, int line);

/* Inside a catch (...) block: reports the exception in flight and returns its
 * status (EOS_ENOMEM for bad_alloc, EOS_FAILURE for any other exception). */
int report_current_exception(const char *file, int line);

}  // namespace eoskit

#define EOSKIT_C_BOUNDARY(body)                                      \
  try {                                                              \
    body;                                                            \
    return EOS_SUCCESS;                                              \
  } catch (...) {                                                    \
    return ::eoskit::report_current_exception(__FILE__, __LINE__);   \
  }

#endif /* EOSKIT_EOS_REPORT_HPP */
