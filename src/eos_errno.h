/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: status codes and the replaceable error handler (GSL-style).
 *
 * Functions that can fail come in a status-returning form: they return
 * EOS_SUCCESS (0) or one of the codes below, and before returning they call
 * the current error handler with a message that names the file, key, line or
 * particle at fault.  The default handler prints "eoskit: error: ..." to
 * stderr and returns; eos_set_error_handler(NULL) silences it.  The last
 * message stays readable through eos_last_error_message(). */
#ifndef EOSKIT_EOS_ERRNO_H
#define EOSKIT_EOS_ERRNO_H

#ifdef __cplusplus
extern "C" {
#endif

enum eos_status {
  EOS_SUCCESS = 0,
  EOS_FAILURE = 1, /* generic failure (should not normally be seen) */
  EOS_EINVAL = 2,  /* invalid argument or parameter value */
  EOS_EFILE = 3,   /* a file cannot be opened or read */
  EOS_EPARSE = 4,  /* a file is malformed (YAML, table, HDF5 layout) */
  EOS_EVERSION = 5, /* a table has the wrong version_date */
  EOS_ENOMEM = 6,  /* out of memory */
  EOS_EMATERIAL = 7, /* unknown or unavailable material ID */
  EOS_EDOM = 8,    /* input outside the domain of a function */
  EOS_ENOCONV = 9, /* an iteration did not converge */
  EOS_ESTATE = 10  /* eos_init not called, or called twice */
};

/* Signature of an error handler: the status code, a human-readable message
 * (file, line or key and what was expected) and the source location. */
typedef void eos_error_handler_t(int status, const char *message,
                                 const char *source_file, int source_line);

/* Installs a new handler and returns the previous one.  NULL turns reporting
 * off (the status codes and eos_last_error_message() still work). */
eos_error_handler_t *eos_set_error_handler(eos_error_handler_t *handler);

/* Restores the default handler (print to stderr and return). */
eos_error_handler_t *eos_set_default_error_handler(void);

/* The message of the last error reported in this thread ("" if none). */
const char *eos_last_error_message(void);

/* A short fixed description of a status code ("invalid argument", ...). */
const char *eos_strerror(int status);

#ifdef __cplusplus
}
#endif

#endif /* EOSKIT_EOS_ERRNO_H */
