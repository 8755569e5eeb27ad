/* eoskit's tests, fake SWIFT tree: SWIFT's io_write_attribute_s() (the fake
 * prints the attribute instead of writing HDF5). */
#ifndef SWIFT_COMMON_IO_H
#define SWIFT_COMMON_IO_H
typedef long long hid_t;
void io_write_attribute_s(hid_t grp, const char *name, const char *str);
#endif
