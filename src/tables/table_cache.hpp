/* SPDX-License-Identifier: LGPL-3.0-or-later */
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
#include <new>
#include <string>
#include <utility>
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

/* Storage for the large prepared arrays.  Blocks of kBigBlock bytes or
 * more are mapped 2 MiB-aligned and advised as transparent huge pages:
 * first touch of 4 KiB pages costs a page fault each, which on virtual
 * machines costs more than computing the values (20 ms for the 5 MB of one
 * Tillotson isentrope table, 0.2 ms with huge pages).  Elements are left
 * uninitialised by resize(), since every user writes them all (a build, or
 * a cache read). */
constexpr std::size_t kBigBlock = std::size_t(1) << 20;
void *big_allocate(std::size_t bytes);
void big_deallocate(void *p, std::size_t bytes) noexcept;

template <class T>
struct BigAllocator {
  using value_type = T;
  BigAllocator() = default;
  template <class U>
  BigAllocator(const BigAllocator<U> &) {}
  T *allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T *>(big_allocate(n * sizeof(T)));
  }
  void deallocate(T *p, std::size_t n) noexcept { big_deallocate(p, n * sizeof(T)); }
  /* Default-initialisation: no zero fill on resize. */
  template <class U>
  void construct(U *p) noexcept {
    ::new (static_cast<void *>(p)) U;
  }
  template <class U, class... A>
  void construct(U *p, A &&...a) {
    ::new (static_cast<void *>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const BigAllocator<U> &) const { return true; }
  template <class U>
  bool operator!=(const BigAllocator<U> &) const { return false; }
};
template <class T>
using big_vector = std::vector<T, BigAllocator<T>>;

/* One array the params struct points into: a std::vector or big_vector of
 * float, double or unsigned short owned by the storage. */
struct Array {
  enum Kind { f32, f64, u16 } kind;
  const char *name;
  void *vec;
  /* Values allowed besides finite ones (f32/f64): -inf (log of 0). */
  bool allow_minus_inf;
  std::size_t (*count)(const void *vec);
  const void *(*data)(const void *vec);
  void *(*resize)(void *vec, std::size_t n);
};
template <class V>
Array make_array(Array::Kind kind, const char *name, V &v, bool minus_inf) {
  return {kind, name, &v, minus_inf,
          [](const void *p) { return static_cast<const V *>(p)->size(); },
          [](const void *p) -> const void * { return static_cast<const V *>(p)->data(); },
          [](void *p, std::size_t n) -> void * {
            auto *w = static_cast<V *>(p);
            w->resize(n);
            return w->data();
          }};
}
template <class A>
Array array(const char *name, std::vector<float, A> &v, bool minus_inf = false) {
  return make_array(Array::f32, name, v, minus_inf);
}
template <class A>
Array array(const char *name, std::vector<double, A> &v) {
  return make_array(Array::f64, name, v, false);
}
template <class A>
Array array(const char *name, std::vector<unsigned short, A> &v) {
  return make_array(Array::u16, name, v, false);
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
