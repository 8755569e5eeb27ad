/* eoskit: an HDF5 cache of prepared planetary materials (issue 4).
 *
 * A repeated start loads the arrays a builder prepared (cold curves,
 * isentropes, repaired log tables, index maps) and the family's parameter
 * struct from <cache dir>/eoskit-cache-material-<ID>.h5 instead of parsing
 * and preparing again.  The file stores its key (see make_key: the source
 * file's size and XXH64, or the Tillotson parameters and grids, the code
 * version, the cache format version, the exact unit factors and the struct
 * size); a load checks the key, every array's element count and XXH64
 * checksum, and then the builder's own checks (sizes, finite values,
 * monotone axes).  Any mismatch or HDF5 error is a miss, never an error: the
 * builder builds and stores again.  Stores write a temporary file in the
 * same folder and rename it over the old one; a store that fails (read-only
 * or missing folder, full disk) is reported when verbose and ignored.
 * Layout: tables/cache_schema.hpp. */
#ifndef EOSKIT_TABLES_TABLE_CACHE_HPP
#define EOSKIT_TABLES_TABLE_CACHE_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace eoskit {
class UnitSystem;
}

namespace eoskit::tables::cache {

/* XXH64 (Yann Collet's xxHash, 64-bit) of n bytes. */
std::uint64_t xxh64(const void *data, std::size_t n, std::uint64_t seed = 0);

/* "size=<bytes>;xxh64_1MiB_chain=<hex>" of a file's content (XXH64 of each
 * 1 MiB block, seeded with the previous block's hash); "" if it cannot be
 * read. */
std::string file_digest(const std::string &path);

/* The parts every key has: cache format version, EOSKIT_VERSION, the family,
 * the MaterialID, sizeof(the params struct) and the exact (hex-float) SI
 * factors of the internal units.  The builder appends its source part. */
std::string make_key(const char *family, int mat_id, std::size_t params_size,
                     const UnitSystem &units);

/* One array the params struct points into: a std::vector<float>,
 * std::vector<double> or std::vector<unsigned short> owned by the storage. */
struct Array {
  enum Kind { f32, f64, u16 } kind;
  const char *name;
  void *vec;
  /* Values allowed besides finite ones (f32/f64): -inf (log of 0). */
  bool allow_minus_inf = false;
};
inline Array array(const char *name, std::vector<float> &v, bool minus_inf = false) {
  return {Array::f32, name, &v, minus_inf};
}
inline Array array(const char *name, std::vector<double> &v) {
  return {Array::f64, name, &v, false};
}
inline Array array(const char *name, std::vector<unsigned short> &v) {
  return {Array::u16, name, &v, false};
}

/* <dir>/eoskit-cache-material-<id>.h5, or "" when dir is "". */
std::string cache_file(const std::string &dir, int mat_id);

/* Loads the entry at `file` into params (params_size bytes) and the arrays
 * (resized).  False, with the reason in `why`, on any HDF5 error, missing
 * file, key mismatch, wrong size, count or checksum, or a non-finite value;
 * the outputs are then unspecified (the caller builds afresh). */
bool load(const std::string &file, const std::string &key, void *params,
          std::size_t params_size, const std::vector<Array> &arrays, std::string &why);

/* Writes the entry (params with its pointers already cleared by the caller)
 * to a temporary file next to `file` and renames it.  False, with the reason
 * in `why`, on any failure (the temporary file is removed). */
bool store(const std::string &file, const std::string &key, const void *params,
           std::size_t params_size, const std::vector<Array> &arrays, std::string &why);

}  // namespace eoskit::tables::cache

#endif /* EOSKIT_TABLES_TABLE_CACHE_HPP */
