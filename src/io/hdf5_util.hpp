/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: small RAII helpers around the HDF5 C API, shared by the IC reader,
 * the snapshot writer and the table cache. */
#ifndef EOSKIT_IO_HDF5_UTIL_HPP
#define EOSKIT_IO_HDF5_UTIL_HPP

#include <hdf5.h>

#include <string>
#include <utility>

namespace eoskit::io {

/* Turns HDF5's automatic error-stack printing off while alive: failures are
 * reported through eoskit's own messages (with hdf5_reason()). */
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5 &) = delete;
  QuietHdf5 &operator=(const QuietHdf5 &) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
};

/* An HDF5 identifier closed by its own close function. */
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle &&o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle &operator=(Handle &&o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  ~Handle() { close(); }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  /* Closes now; false if HDF5 reports a failure (e.g. while flushing). */
  bool close() {
    const bool good = id_ < 0 || !close_ || close_(id_) >= 0;
    id_ = -1;
    return good;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

/* HDF5's own reason for the last failure, as " (HDF5: ...)", or "" (the
 * innermost description of the error stack, which is then cleared). */
inline std::string hdf5_reason() {
  std::string desc;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t *e, void *data) -> herr_t {
        if (e->desc && *e->desc) *static_cast<std::string *>(data) = e->desc;
        return 0;
      },
      &desc);
  H5Eclear2(H5E_DEFAULT);
  return desc.empty() ? std::string() : " (HDF5: " + desc + ")";
}

}  // namespace eoskit::io

#endif /* EOSKIT_IO_HDF5_UTIL_HPP */
