/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the replaceable error handler of eos_errno.h. */
#include <cstdio>
#include <string>

#include "error.hpp"
#include "report.hpp"

namespace {

void default_handler(int status, const char *message, const char *, int) {
  std::fprintf(stderr, "eoskit: error: %s [%s]\n", message, eos_strerror(status));
}

eos_error_handler_t *current_handler = default_handler;
thread_local std::string last_message;

}  // namespace

extern "C" {

eos_error_handler_t *eos_set_error_handler(eos_error_handler_t *handler) {
  eos_error_handler_t *previous = current_handler;
  current_handler = handler;
  return previous;
}

eos_error_handler_t *eos_set_default_error_handler(void) {
  return eos_set_error_handler(default_handler);
}

const char *eos_last_error_message(void) { return last_message.c_str(); }

const char *eos_strerror(int status) {
  switch (status) {
    case EOS_SUCCESS: return "success";
    case EOS_FAILURE: return "failure";
    case EOS_EINVAL: return "invalid argument or parameter";
    case EOS_EFILE: return "file cannot be read";
    case EOS_EPARSE: return "malformed file";
    case EOS_EVERSION: return "wrong table version";
    case EOS_ENOMEM: return "out of memory";
    case EOS_EMATERIAL: return "unknown or unavailable material";
    case EOS_EDOM: return "input outside the domain";
    case EOS_ENOCONV: return "iteration did not converge";
    case EOS_ESTATE: return "wrong initialisation state";
    default: return "unknown error code";
  }
}

}  // extern "C"

namespace eoskit {

int report_error(int status, const std::string &message, const char *file, int line) {
  last_message = message;
  if (current_handler) current_handler(status, last_message.c_str(), file, line);
  return status;
}

int report_current_exception(const char *file, int line) {
  try {
    throw;
  } catch (const Error &e) {
    return report_error(e.status(), e.what(), file, line);
  } catch (const std::bad_alloc &) {
    return report_error(EOS_ENOMEM, "out of memory", file, line);
  } catch (const std::exception &e) {
    return report_error(EOS_FAILURE, e.what(), file, line);
  }
}

}  // namespace eoskit
