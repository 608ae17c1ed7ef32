#include "snapshots/hdf5_file.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification::h5 {
namespace {

// Releases an HDF5 identifier at the end of a scope.
class Id {
 public:
  Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

bool numeric(hid_t type) {
  const H5T_class_t c = H5Tget_class(type);
  return c == H5T_INTEGER || c == H5T_FLOAT;
}

// Deflate's best ratio is about 1032:1, so no compressed dataset holds more than this many bytes
// per byte of file: a corrupt shape cannot make the reader allocate more than the file can hold.
constexpr double kMostExpansion = 1100.0;

}  // namespace

bool is_hdf5(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  if (!in.read(signature, 8)) return false;
  return std::memcmp(signature, "\x89HDF\r\n\x1a\n", 8) == 0;
}

std::string shape_text(const std::vector<hsize_t>& shape) {
  if (shape.empty()) return "scalar";
  std::string out;
  for (hsize_t d : shape) out += (out.empty() ? "" : " x ") + std::to_string(d);
  return out;
}

File::File(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("no such file");
  if (std::filesystem::is_directory(path, ec)) fail("is a folder, not a snapshot file");
  H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id_ < 0) {
    H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_);
    fail(is_hdf5(path) ? "truncated or corrupt HDF5 file (HDF5 cannot open it)"
                       : "not an HDF5 file");
  }
}

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
  H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_);
}

void File::fail(const std::string& what) const {
  throw ParameterError(path_.string() + ": " + what);
}

bool File::has(const std::string& object) const {
  if (object == "/") return true;
  std::string at;
  std::stringstream parts(object);
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty()) continue;
    at += "/" + part;
    if (H5Lexists(id_, at.c_str(), H5P_DEFAULT) <= 0) return false;
    if (H5Oexists_by_name(id_, at.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return !at.empty();
}

std::vector<std::string> File::children(const std::string& group) const {
  std::vector<std::string> names;
  if (!has(group)) return names;
  Id g(H5Gopen2(id_, group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) return names;
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks && i < 64; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) break;
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    names.push_back((group == "/" ? "/" : group + "/") + name);
  }
  return names;
}

hid_t File::open_object(const std::string& object) const {
  return H5Oopen(id_, object.c_str(), H5P_DEFAULT);
}

bool File::has_attribute(const std::string& object, const std::string& name) const {
  if (!has(object)) return false;
  return H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<double> File::attribute_numbers(const std::string& object,
                                            const std::string& name) const {
  const std::string where = "attribute '" + name + "' of " + object;
  if (!has_attribute(object, name)) fail(where + " is missing");
  Id attr(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(where + " cannot be opened");
  Id type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || !numeric(type.get())) fail(where + " is not a number");
  Id space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t count = space.valid() ? H5Sget_simple_extent_npoints(space.get()) : -1;
  if (count < 1 || count > 4096) fail(where + " has " + std::to_string(count) + " values");
  std::vector<double> values(static_cast<std::size_t>(count));
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0) fail(where + " cannot be read");
  return values;
}

std::optional<double> File::attribute_number(const std::string& object,
                                             const std::string& name) const {
  if (!has_attribute(object, name)) return std::nullopt;
  return attribute_numbers(object, name).front();
}

std::optional<std::string> File::attribute_text(const std::string& object,
                                                const std::string& name) const {
  if (!has_attribute(object, name)) return std::nullopt;
  const std::string where = "attribute '" + name + "' of " + object;
  Id attr(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Id type(H5Aget_type(attr.get()), H5Tclose);
  if (!attr.valid() || !type.valid() || H5Tget_class(type.get()) != H5T_STRING)
    fail(where + " is not a string");
  Id space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(where + " is not one string");
  if (H5Tis_variable_str(type.get()) > 0) {
    Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attr.get(), mem.get(), &text) < 0) fail(where + " cannot be read");
    std::string out = text != nullptr ? text : "";
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > 65536) fail(where + " has an unreadable size");
  std::vector<char> buffer(size, '\0');
  if (H5Aread(attr.get(), type.get(), buffer.data()) < 0) fail(where + " cannot be read");
  return std::string(buffer.data(), strnlen(buffer.data(), size));
}

std::vector<hsize_t> File::shape(const std::string& dataset) const {
  if (!has(dataset)) fail("dataset " + dataset + " is missing");
  Id d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(dataset + " is not a dataset");
  Id space(H5Dget_space(d.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0 || rank > 8) fail("dataset " + dataset + " has an unreadable shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::vector<double> File::read_all(hid_t dataset, const std::string& name,
                                   std::size_t count) const {
  Id type(H5Dget_type(dataset), H5Tclose);
  if (!type.valid() || !numeric(type.get())) fail("dataset " + name + " does not hold numbers");
  const double bytes = double(count) * double(H5Tget_size(type.get()));
  Id plist(H5Dget_create_plist(dataset), H5Pclose);
  const H5D_layout_t layout = plist.valid() ? H5Pget_layout(plist.get()) : H5D_LAYOUT_ERROR;
  std::error_code ec;
  const double file_bytes = double(std::filesystem::file_size(path_, ec));
  if ((layout == H5D_CONTIGUOUS && double(H5Dget_storage_size(dataset)) < bytes)
      || bytes > kMostExpansion * file_bytes + 4096.0) {
    fail("dataset " + name + " claims " + std::to_string(count)
         + " values but the file cannot hold them (truncated or corrupt)");
  }
  std::vector<double> values(count);
  if (count > 0
      && H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    fail("dataset " + name + " cannot be read (truncated or corrupt)");
  }
  return values;
}

std::vector<double> File::numbers(const std::string& dataset,
                                  const std::vector<hsize_t>& expected) const {
  const std::vector<hsize_t> found = shape(dataset);
  if (found != expected)
    fail("dataset " + dataset + " has shape " + shape_text(found) + ", expected "
         + shape_text(expected));
  Id d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  std::size_t count = 1;
  for (hsize_t n : found) count *= static_cast<std::size_t>(n);
  return read_all(d.get(), dataset, count);
}

std::optional<double> File::scalar(const std::string& dataset) const {
  if (!has(dataset)) return std::nullopt;
  const std::vector<hsize_t> found = shape(dataset);
  if (!(found.empty() || (found.size() == 1 && found[0] == 1)))
    fail("dataset " + dataset + " has shape " + shape_text(found) + ", expected one value");
  Id d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  return read_all(d.get(), dataset, 1).front();
}

std::optional<std::vector<double>> File::vector(const std::string& dataset) const {
  if (!has(dataset)) return std::nullopt;
  const std::vector<hsize_t> found = shape(dataset);
  if (found.size() > 1)
    fail("dataset " + dataset + " has shape " + shape_text(found) + ", expected one dimension");
  return numbers(dataset, found);
}

}  // namespace shockbench::verification::h5
