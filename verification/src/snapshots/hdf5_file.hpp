#pragma once
// Read-only access to another code's HDF5 file through the HDF5 C API: attributes and datasets
// of any numeric type read as double (HDF5 converts float, int and unsigned), shapes checked,
// and every failure a ParameterError naming the file and the object ("/PartType0/Densities has
// shape 10, expected 12"), since a bad snapshot is bad input. HDF5's own error printing is off
// while a File is open.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <hdf5.h>

namespace shockbench::verification::h5 {

// True if `path` starts with the HDF5 signature (the file exists and is readable).
bool is_hdf5(const std::filesystem::path& path);

class File {
 public:
  // Opens read-only; throws ParameterError if the file is missing, not HDF5 or unreadable.
  explicit File(const std::filesystem::path& path);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Whether a group or dataset exists at an absolute path ("/PartType0/Masses").
  bool has(const std::string& object) const;
  // The links of a group, for messages ("it holds /Header, /PartType1").
  std::vector<std::string> children(const std::string& group) const;
  bool has_attribute(const std::string& object, const std::string& name) const;

  // A numeric attribute: every element (a scalar is one). Throws if it is not numeric.
  std::vector<double> attribute_numbers(const std::string& object, const std::string& name) const;
  // The first element of a numeric attribute, or nothing if absent.
  std::optional<double> attribute_number(const std::string& object, const std::string& name) const;
  // A string attribute (fixed or variable length), or nothing if absent.
  std::optional<std::string> attribute_text(const std::string& object,
                                            const std::string& name) const;

  // The dimensions of a dataset (empty for a scalar dataset).
  std::vector<hsize_t> shape(const std::string& dataset) const;
  // A numeric dataset of the expected shape as doubles, row-major. Throws if it is missing,
  // not numeric, of another shape, or claims more values than the file can hold.
  std::vector<double> numbers(const std::string& dataset, const std::vector<hsize_t>& shape) const;
  // A scalar (or one-element) numeric dataset, or nothing if absent.
  std::optional<double> scalar(const std::string& dataset) const;
  // A one-dimensional numeric dataset of any length, or nothing if absent.
  std::optional<std::vector<double>> vector(const std::string& dataset) const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  hid_t open_object(const std::string& object) const;
  std::vector<double> read_all(hid_t dataset, const std::string& name, std::size_t count) const;

  std::filesystem::path path_;
  hid_t id_ = H5I_INVALID_HID;
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
};

// "10 x 3", "scalar": a shape for messages.
std::string shape_text(const std::vector<hsize_t>& shape);

}  // namespace shockbench::verification::h5
