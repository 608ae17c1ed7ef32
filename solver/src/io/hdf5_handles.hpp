#pragma once
// RAII ownership of HDF5 identifiers (hid_t) and of HDF5's automatic error printing.
//
// Private to solver/src: the public snapshot API never exposes HDF5 types. Every failing HDF5
// call becomes a std::runtime_error naming the object; callers prefix the file name.

#include <stdexcept>
#include <string>
#include <utility>

#include <hdf5.h>

namespace shockbench::solver::hdf5 {

// One owned identifier and the H5?close function that releases it.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  // Closes now and reports failure: closing a file is where buffered data reaches the disk, so a
  // writer must see this error instead of losing it in a destructor.
  void close(const std::string& what) {
    if (id_ < 0) return;
    const herr_t status = closer_(std::exchange(id_, H5I_INVALID_HID));
    if (status < 0) throw std::runtime_error("closing " + what + " failed");
  }

 private:
  void reset() {
    if (id_ >= 0) closer_(std::exchange(id_, H5I_INVALID_HID));
  }

  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Wraps a freshly returned identifier, throwing if the call failed.
inline Handle checked(hid_t id, Handle::Closer closer, const std::string& what) {
  if (id < 0) throw std::runtime_error(what + " failed");
  return Handle(id, closer);
}
inline Handle file(hid_t id, const std::string& what) {
  return checked(id, H5Fclose, what);
}
inline Handle group(hid_t id, const std::string& what) {
  return checked(id, H5Gclose, what);
}
inline Handle dataset(hid_t id, const std::string& what) {
  return checked(id, H5Dclose, what);
}
inline Handle dataspace(hid_t id, const std::string& what) {
  return checked(id, H5Sclose, what);
}
inline Handle datatype(hid_t id, const std::string& what) {
  return checked(id, H5Tclose, what);
}
inline Handle attribute(hid_t id, const std::string& what) {
  return checked(id, H5Aclose, what);
}
inline Handle plist(hid_t id, const std::string& what) {
  return checked(id, H5Pclose, what);
}

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what + " failed");
}

// Silences HDF5's automatic error stack printing for the lifetime of the guard and restores the
// previous handler afterwards (HDF5 keeps it per library, not per call; restoring leaves the
// caller's setting untouched). Errors are reported through exceptions instead.
class ErrorPrintingOff {
 public:
  ErrorPrintingOff() {
    H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ErrorPrintingOff(const ErrorPrintingOff&) = delete;
  ErrorPrintingOff& operator=(const ErrorPrintingOff&) = delete;
  ~ErrorPrintingOff() { H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_); }

 private:
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
};

}  // namespace shockbench::solver::hdf5
