/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the HDF5 cache of prepared planetary materials.  See
 * table_cache.hpp; the layout is in cache_schema.hpp. */
#include "tables/table_cache.hpp"

#include <hdf5.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "eos/units.hpp"
#include "eoskit_config.h"
#include "io/hdf5_util.hpp"
#include "tables/cache_schema.hpp"

namespace eoskit::tables::cache {

namespace {

namespace S = eoskit::tables::cache_schema;
using io::Handle;

constexpr std::uint64_t P1 = 0x9E3779B185EBCA87ULL, P2 = 0xC2B2AE3D27D4EB4FULL,
                        P3 = 0x165667B19E3779F9ULL, P4 = 0x85EBCA77C2B2AE63ULL,
                        P5 = 0x27D4EB2F165667C5ULL;

inline std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
inline std::uint64_t rd64(const unsigned char *p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v; /* little-endian hosts: XXH64's canonical byte order */
}
inline std::uint32_t rd32(const unsigned char *p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline std::uint64_t round64(std::uint64_t acc, std::uint64_t in) {
  acc += in * P2;
  return rotl(acc, 31) * P1;
}
inline std::uint64_t merge64(std::uint64_t acc, std::uint64_t v) {
  acc ^= round64(0, v);
  return acc * P1 + P4;
}

hid_t native_type(Array::Kind k) {
  switch (k) {
    case Array::f32: return H5T_NATIVE_FLOAT;
    case Array::f64: return H5T_NATIVE_DOUBLE;
    default: return H5T_NATIVE_USHORT;
  }
}
std::size_t elem_size(Array::Kind k) {
  return k == Array::f32 ? sizeof(float) : k == Array::f64 ? sizeof(double)
                                                           : sizeof(unsigned short);
}
std::size_t vec_count(const Array &a) { return a.count(a.vec); }
void *vec_resize(const Array &a, std::size_t n) { return a.resize(a.vec, n); }
const void *vec_data(const Array &a) { return a.data(a.vec); }

/* Finite (or, if minus_inf, -inf) everywhere, tested on the bits without
 * branches so that the loop vectorises (std::isfinite per element costs as
 * much as the checksum). */
template <class T, class U>
bool all_allowed(const T *v, std::size_t n, bool minus_inf) {
  static_assert(sizeof(T) == sizeof(U), "bit width");
  constexpr int mant = std::numeric_limits<T>::digits - 1;
  constexpr U exp_mask = ((U(1) << (sizeof(U) * 8 - 1 - mant)) - 1) << mant;
  const T ninf = -std::numeric_limits<T>::infinity();
  U ninf_bits;
  std::memcpy(&ninf_bits, &ninf, sizeof ninf);
  const U *b = reinterpret_cast<const U *>(v);
  U bad = 0;
  if (!minus_inf) {
    for (std::size_t i = 0; i < n; ++i) bad |= (U)((b[i] & exp_mask) == exp_mask);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      bad |= (U)(((b[i] & exp_mask) == exp_mask) & (b[i] != ninf_bits));
  }
  return bad == 0;
}

bool write_u64_attr(hid_t obj, const char *name, std::uint64_t v) {
  Handle sp(H5Screate(H5S_SCALAR), H5Sclose);
  Handle at(H5Acreate2(obj, name, H5T_STD_U64LE, sp.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return at.ok() && H5Awrite(at.get(), H5T_NATIVE_UINT64, &v) >= 0;
}
bool read_u64_attr(hid_t obj, const char *name, std::uint64_t &v) {
  Handle at(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return at.ok() && H5Aread(at.get(), H5T_NATIVE_UINT64, &v) >= 0;
}
bool write_int_attr(hid_t obj, const char *name, int v) {
  Handle sp(H5Screate(H5S_SCALAR), H5Sclose);
  Handle at(H5Acreate2(obj, name, H5T_STD_I32LE, sp.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return at.ok() && H5Awrite(at.get(), H5T_NATIVE_INT, &v) >= 0;
}
bool read_int_attr(hid_t obj, const char *name, int &v) {
  Handle at(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return at.ok() && H5Aread(at.get(), H5T_NATIVE_INT, &v) >= 0;
}
bool write_str_attr(hid_t obj, const char *name, const std::string &s) {
  Handle ty(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!ty.ok() || H5Tset_size(ty.get(), s.empty() ? 1 : s.size()) < 0) return false;
  Handle sp(H5Screate(H5S_SCALAR), H5Sclose);
  Handle at(H5Acreate2(obj, name, ty.get(), sp.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  std::string buf = s.empty() ? std::string(1, '\0') : s;
  return at.ok() && H5Awrite(at.get(), ty.get(), buf.data()) >= 0;
}
bool read_str_attr(hid_t obj, const char *name, std::string &s) {
  Handle at(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!at.ok()) return false;
  Handle ft(H5Aget_type(at.get()), H5Tclose);
  if (!ft.ok() || H5Tget_class(ft.get()) != H5T_STRING || H5Tis_variable_str(ft.get()) != 0)
    return false;
  const std::size_t n = H5Tget_size(ft.get());
  if (n == 0 || n > (1u << 20)) return false;
  Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!mt.ok() || H5Tset_size(mt.get(), n) < 0) return false;
  std::string buf(n, '\0');
  if (H5Aread(at.get(), mt.get(), &buf[0]) < 0) return false;
  s.assign(buf.c_str(), strnlen(buf.c_str(), n));
  return true;
}

/* A 1-D dataset of n elements with its checksum and count. */
bool write_dataset(hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                   const void *data, std::size_t n, std::size_t elem) {
  const hsize_t dims[1] = {(hsize_t)n};
  Handle sp(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle ds(H5Dcreate2(loc, name, file_type, sp.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (!ds.ok()) return false;
  if (n > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    return false;
  return write_u64_attr(ds.get(), S::attr::checksum, xxh64(data, n * elem)) &&
         write_u64_attr(ds.get(), S::attr::count, (std::uint64_t)n) && ds.close();
}

hid_t file_type_of(Array::Kind k) {
  switch (k) {
    case Array::f32: return H5T_IEEE_F32LE;
    case Array::f64: return H5T_IEEE_F64LE;
    default: return H5T_STD_U16LE;
  }
}

/* Reads a 1-D dataset: extent, count attribute, element class and size
 * must match; the checksum is verified over the bytes read. */
bool read_dataset(hid_t loc, const char *name, Array::Kind kind_or_bytes, bool bytes,
                  std::size_t want_n, void *out_or_null, const Array *arr, std::string &why) {
  Handle ds(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) return why = std::string("no dataset ") + name, false;
  Handle sp(H5Dget_space(ds.get()), H5Sclose);
  hsize_t dims[1] = {0};
  if (!sp.ok() || H5Sget_simple_extent_ndims(sp.get()) != 1 ||
      H5Sget_simple_extent_dims(sp.get(), dims, nullptr) != 1)
    return why = std::string(name) + ": not a 1-D dataset", false;
  std::uint64_t count = 0, sum = 0;
  if (!read_u64_attr(ds.get(), S::attr::count, count) ||
      !read_u64_attr(ds.get(), S::attr::checksum, sum))
    return why = std::string(name) + ": checksum or count attribute missing", false;
  if (count != dims[0]) return why = std::string(name) + ": count does not match extent", false;
  Handle ft(H5Dget_type(ds.get()), H5Tclose);
  const hid_t want_type = bytes ? H5T_STD_U8LE : file_type_of(kind_or_bytes);
  if (!ft.ok() || H5Tequal(ft.get(), want_type) <= 0)
    return why = std::string(name) + ": unexpected element type", false;
  const std::size_t n = (std::size_t)dims[0];
  const std::size_t elem = bytes ? 1 : elem_size(kind_or_bytes);
  if (bytes && n != want_n) return why = std::string(name) + ": wrong size", false;
  void *dst = bytes ? out_or_null : vec_resize(*arr, n);
  const hid_t mt = bytes ? H5T_NATIVE_UCHAR : native_type(kind_or_bytes);
  if (n > 0 && H5Dread(ds.get(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, dst) < 0)
    return why = std::string(name) + ": read failed" + io::hdf5_reason(), false;
  if (xxh64(dst, n * elem) != sum) return why = std::string(name) + ": checksum mismatch", false;
  if (!bytes) {
    const bool ok = arr->kind == Array::f32
                        ? all_allowed<float, std::uint32_t>(static_cast<const float *>(dst), n,
                                                           arr->allow_minus_inf)
                    : arr->kind == Array::f64
                        ? all_allowed<double, std::uint64_t>(static_cast<const double *>(dst), n,
                                                             arr->allow_minus_inf)
                        : true;
    if (!ok) return why = std::string(name) + ": non-finite value", false;
  }
  return true;
}

constexpr std::size_t kHugePage = std::size_t(2) << 20;
std::size_t mapped_length(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void *big_allocate(std::size_t bytes) {
  if (bytes < kBigBlock) return ::operator new(bytes);
  if (bytes > std::size_t(-1) / 2 - 2 * kHugePage) throw std::bad_alloc();
  const std::size_t len = mapped_length(bytes);
  /* Over-map by one huge page, then trim to a 2 MiB-aligned range. */
  void *p = mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                 -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t a = (b + kHugePage - 1) & ~(std::uintptr_t)(kHugePage - 1);
  if (a > b) munmap(p, a - b);
  if (b + kHugePage > a) munmap(reinterpret_cast<void *>(a + len), b + kHugePage - a);
#ifdef MADV_HUGEPAGE
  madvise(reinterpret_cast<void *>(a), len, MADV_HUGEPAGE); /* a hint: failure is harmless */
#endif
  return reinterpret_cast<void *>(a);
}

void big_deallocate(void *p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kBigBlock)
    ::operator delete(p);
  else
    munmap(p, mapped_length(bytes));
}

std::uint64_t xxh64(const void *data, std::size_t len, std::uint64_t seed) {
  const unsigned char *p = static_cast<const unsigned char *>(data);
  const unsigned char *const end = p + len;
  std::uint64_t h;
  if (len >= 32) {
    std::uint64_t v1 = seed + P1 + P2, v2 = seed + P2, v3 = seed, v4 = seed - P1;
    const unsigned char *const limit = end - 32;
    do {
      v1 = round64(v1, rd64(p));
      v2 = round64(v2, rd64(p + 8));
      v3 = round64(v3, rd64(p + 16));
      v4 = round64(v4, rd64(p + 24));
      p += 32;
    } while (p <= limit);
    h = rotl(v1, 1) + rotl(v2, 7) + rotl(v3, 12) + rotl(v4, 18);
    h = merge64(h, v1);
    h = merge64(h, v2);
    h = merge64(h, v3);
    h = merge64(h, v4);
  } else {
    h = seed + P5;
  }
  h += (std::uint64_t)len;
  while (p + 8 <= end) {
    h ^= round64(0, rd64(p));
    h = rotl(h, 27) * P1 + P4;
    p += 8;
  }
  if (p + 4 <= end) {
    h ^= (std::uint64_t)rd32(p) * P1;
    h = rotl(h, 23) * P2 + P3;
    p += 4;
  }
  while (p < end) {
    h ^= (std::uint64_t)(*p) * P5;
    h = rotl(h, 11) * P1;
    ++p;
  }
  h ^= h >> 33;
  h *= P2;
  h ^= h >> 29;
  h *= P3;
  h ^= h >> 32;
  return h;
}

std::string file_digest(const std::string &path) {
  std::FILE *f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  /* Blocks of 1 MiB through one reused buffer (no page faults of a
   * file-sized allocation), chained: block k is hashed with the hash of
   * block k-1 as its seed. */
  static thread_local std::vector<unsigned char> buf(1u << 20);
  std::uint64_t h = 0, size = 0;
  std::size_t got;
  while ((got = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    h = xxh64(buf.data(), got, h);
    size += got;
  }
  const bool ok = !std::ferror(f);
  std::fclose(f);
  if (!ok) return "";
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
  return "size=" + std::to_string(size) + ";xxh64_1MiB_chain=" + hex;
}

std::string make_key(const char *family, int mat_id, std::size_t params_size,
                     const UnitSystem &units) {
  std::string k = "format=" + std::to_string(S::format_version) + ";eoskit=" + EOSKIT_VERSION +
                  ";family=" + family + ";id=" + std::to_string(mat_id) +
                  ";sizeof_params=" + std::to_string(params_size) + ";units=";
  for (int q = 0; q < eos_quantity_count; ++q) {
    char b[40];
    std::snprintf(b, sizeof b, "%s%a", q ? "," : "", units.to_si((eos_quantity)q));
    k += b;
  }
  return k;
}

std::string cache_file(const std::string &dir, int mat_id) {
  if (dir.empty()) return "";
  return dir + "/" + S::file_prefix + std::to_string(mat_id) + S::file_suffix;
}

bool load(const std::string &file, const std::string &key, void *params,
          std::size_t params_size, const std::vector<Array> &arrays, std::string &why) {
  if (access(file.c_str(), R_OK) != 0) return why = "no cache file " + file, false;
  io::QuietHdf5 quiet;
  /* STRONG: closing the file closes whatever a failed read left open. */
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.ok() || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0)
    return why = "cannot set up HDF5" + io::hdf5_reason(), false;
  Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!f.ok()) return why = "cannot open " + file + io::hdf5_reason(), false;
  int fmt = -1;
  std::string stored_key, version;
  if (!read_int_attr(f.get(), S::root_attr::format_version, fmt) || fmt != S::format_version)
    return why = "format version differs", false;
  if (!read_str_attr(f.get(), S::root_attr::code_version, version) || version != EOSKIT_VERSION)
    return why = "code version differs", false;
  if (!read_str_attr(f.get(), S::root_attr::key, stored_key))
    return why = "no key", false;
  if (stored_key != key) return why = "key differs (stale: source, parameters or units changed)", false;
  if (!read_dataset(f.get(), S::dataset::params, Array::f32, true, params_size, params, nullptr,
                    why))
    return false;
  Handle g(H5Gopen2(f.get(), S::group::arrays, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) return why = "no group Arrays", false;
  for (const Array &a : arrays)
    if (!read_dataset(g.get(), a.name, a.kind, false, 0, nullptr, &a, why)) return false;
  return true;
}

bool store(const std::string &file, const std::string &key, const void *params,
           std::size_t params_size, const std::vector<Array> &arrays, std::string &why) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp = file + S::temp_infix + std::to_string((long)getpid()) + "." +
                          std::to_string(counter++);
  io::QuietHdf5 quiet;
  bool ok = false;
  {
    /* The newest format: superblock, object headers and B-trees carry
     * HDF5's own checksums, so corrupt metadata is an HDF5 error on open. */
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.ok() || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST) < 0) {
      why = "cannot set the HDF5 file format" + io::hdf5_reason();
      return false;
    }
    Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!f.ok()) {
      why = "cannot create " + tmp + io::hdf5_reason();
      return false;
    }
    ok = write_int_attr(f.get(), S::root_attr::format_version, S::format_version) &&
         write_str_attr(f.get(), S::root_attr::code_version, EOSKIT_VERSION) &&
         write_str_attr(f.get(), S::root_attr::key, key) &&
         write_dataset(f.get(), S::dataset::params, H5T_STD_U8LE, H5T_NATIVE_UCHAR, params,
                       params_size, 1);
    if (ok) {
      Handle g(H5Gcreate2(f.get(), S::group::arrays, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               H5Gclose);
      ok = g.ok();
      for (const Array &a : arrays) {
        if (!ok) break;
        ok = write_dataset(g.get(), a.name, file_type_of(a.kind), native_type(a.kind),
                           vec_data(a), vec_count(a), elem_size(a.kind));
      }
      ok = g.close() && ok;
    }
    ok = f.close() && ok;
    if (!ok) why = "writing " + tmp + " failed" + io::hdf5_reason();
  }
  if (ok && std::rename(tmp.c_str(), file.c_str()) != 0) {
    why = "cannot rename " + tmp + " to " + file + ": " + std::strerror(errno);
    ok = false;
  }
  if (!ok) std::remove(tmp.c_str());
  return ok;
}

}  // namespace eoskit::tables::cache
