/* eoskit's tests, fake SWIFT tree: SWIFT's error(), message() and
 * warning() macros (error() prints and exits non-zero, as SWIFT aborts). */
#ifndef SWIFT_ERROR_H
#define SWIFT_ERROR_H
#include <stdio.h>
#include <stdlib.h>
#define message(s, ...) printf("[fake-swift] %s: " s "\n", __func__, ##__VA_ARGS__)
#define warning(s, ...) printf("[fake-swift] %s: WARNING: " s "\n", __func__, ##__VA_ARGS__)
#define error(s, ...)                                                                  \
  do {                                                                                 \
    fprintf(stderr, "[fake-swift] %s:%s():%i: " s "\n", __FILE__, __func__, __LINE__, \
            ##__VA_ARGS__);                                                            \
    exit(3);                                                                           \
  } while (0)
#endif
