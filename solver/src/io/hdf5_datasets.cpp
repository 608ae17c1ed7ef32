// HDF5 files, groups and datasets with shape and type checks (hdf5_util.hpp).

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "io/hdf5_util.hpp"

namespace shockbench::solver::hdf5 {
namespace {

// Tracks (and indexes) creation order of links and attributes, so that h5py lists groups and
// attributes in the order they were written and the reader returns ordered lists unchanged.
void keep_creation_order(hid_t plist_id) {
  const unsigned flags = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
  check(H5Pset_link_creation_order(plist_id, flags), "setting link creation order");
  check(H5Pset_attr_creation_order(plist_id, flags), "setting attribute creation order");
}

std::string shape_string(const std::vector<hsize_t>& dims) {
  std::string s;
  for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? " x " : "") + std::to_string(dims[k]);
  return dims.empty() ? "scalar" : s;
}

std::string class_name(H5T_class_t cls) {
  switch (cls) {
    case H5T_INTEGER:
      return "integer";
    case H5T_FLOAT:
      return "float";
    case H5T_STRING:
      return "string";
    default:
      return "other";
  }
}

Handle open_dataset(const Location& group, const std::string& name) {
  const std::string path = group.child(name);
  if (!has_link(group, name)) throw std::runtime_error("missing dataset " + path);
  return dataset(H5Dopen2(group.id, name.c_str(), H5P_DEFAULT), "opening dataset " + path);
}

std::vector<hsize_t> shape_of(const Handle& dset, const std::string& path) {
  Handle space = dataspace(H5Dget_space(dset.get()), "reading the dataspace of " + path);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw std::runtime_error("reading the rank of dataset " + path + " failed");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0)
    check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr),
          "reading the shape of dataset " + path);
  return dims;
}

}  // namespace

Handle create_file(const std::filesystem::path& path, hid_t access) {
  Handle fcpl = plist(H5Pcreate(H5P_FILE_CREATE), "creating file properties");
  keep_creation_order(fcpl.get());  // applies to the root group
  return file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), access), "creating the file");
}

Handle open_file(const std::filesystem::path& path, bool writable) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("file not found");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error("not an HDF5 file");
  return file(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT),
              "opening the file");
}

Handle create_group(const Location& parent, const std::string& name) {
  Handle gcpl = plist(H5Pcreate(H5P_GROUP_CREATE), "creating group properties");
  keep_creation_order(gcpl.get());
  return group(H5Gcreate2(parent.id, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
               "creating group " + parent.child(name));
}

Handle open_group(const Location& parent, const std::string& name) {
  if (!has_link(parent, name)) throw std::runtime_error("missing group " + parent.child(name));
  return group(H5Gopen2(parent.id, name.c_str(), H5P_DEFAULT),
               "opening group " + parent.child(name));
}

bool has_link(const Location& parent, const std::string& name) {
  return H5Lexists(parent.id, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> link_names(const Location& group) {
  H5G_info_t info;
  check(H5Gget_info(group.id, &info), "reading group " + group.path);
  Handle gcpl = plist(H5Gget_create_plist(group.id), "reading the properties of " + group.path);
  unsigned flags = 0;
  const bool ordered =
      H5Pget_link_creation_order(gcpl.get(), &flags) >= 0 && (flags & H5P_CRT_ORDER_TRACKED);
  const H5_index_t index = ordered ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(group.id, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) throw std::runtime_error("listing group " + group.path + " failed");
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(group.id, ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    names.push_back(std::move(name));
  }
  return names;
}

Handle write_dataset(const Location& group, const std::string& name, const void* data, hsize_t rows,
                     hsize_t cols, hid_t file_type, hid_t mem_type) {
  return write_dataset_rows(group, name, data, 0, rows, rows, cols, file_type, mem_type,
                            H5P_DEFAULT);
}

Handle write_dataset_rows(const Location& group, const std::string& name, const void* data,
                          hsize_t first, hsize_t rows, hsize_t total, hsize_t cols, hid_t file_type,
                          hid_t mem_type, hid_t transfer) {
  const std::string path = group.child(name);
  if (first + rows > total)
    throw std::logic_error("dataset " + path + ": rows [" + std::to_string(first) + ", "
                           + std::to_string(first + rows) + ") exceed its "
                           + std::to_string(total));
  const int rank = cols == 0 ? 1 : 2;
  const hsize_t dims[2] = {total, cols};
  Handle space = dataspace(H5Screate_simple(rank, dims, nullptr), "creating a dataspace");
  Handle dset = dataset(H5Dcreate2(group.id, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        "creating dataset " + path);
  if (total == 0 || (rows > 0 && data == nullptr)) return dset;
  // A rank with no rows still takes part in a collective write, with an empty selection.
  const hsize_t start[2] = {first, 0};
  const hsize_t count[2] = {rows, cols};
  const hsize_t mem_dims[2] = {rows > 0 ? rows : 1, cols};
  Handle memory = dataspace(H5Screate_simple(rank, mem_dims, nullptr), "creating a dataspace");
  if (rows > 0) {
    check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "selecting rows of " + path);
  } else {
    check(H5Sselect_none(space.get()), "selecting no rows of " + path);
    check(H5Sselect_none(memory.get()), "selecting no rows of " + path);
  }
  const double placeholder = 0.0;  // a buffer for a rank that writes nothing
  check(H5Dwrite(dset.get(), mem_type, memory.get(), space.get(), transfer,
                 rows > 0 ? data : &placeholder),
        "writing dataset " + path);
  return dset;
}

std::vector<hsize_t> dataset_shape(const Location& group, const std::string& name) {
  return shape_of(open_dataset(group, name), group.child(name));
}

void read_dataset(const Location& group, const std::string& name, void* data, hsize_t rows,
                  hsize_t cols, hid_t mem_type) {
  const std::string path = group.child(name);
  Handle dset = open_dataset(group, name);
  const std::vector<hsize_t> expected =
      cols == 0 ? std::vector<hsize_t>{rows} : std::vector<hsize_t>{rows, cols};
  const std::vector<hsize_t> found = shape_of(dset, path);
  if (found != expected)
    throw std::runtime_error("dataset " + path + " has shape " + shape_string(found) + ", expected "
                             + shape_string(expected));
  Handle type = datatype(H5Dget_type(dset.get()), "reading the type of dataset " + path);
  const H5T_class_t want = H5Tget_class(mem_type);
  const H5T_class_t have = H5Tget_class(type.get());
  if (have != want)
    throw std::runtime_error("dataset " + path + " holds " + class_name(have) + " values, expected "
                             + class_name(want));
  if (rows > 0)
    check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "reading dataset " + path);
}

std::vector<double> read_double_dataset(const Location& group, const std::string& name) {
  const std::string path = group.child(name);
  const std::vector<hsize_t> shape = shape_of(open_dataset(group, name), path);
  if (shape.size() != 1) throw std::runtime_error("dataset " + path + " is not one-dimensional");
  Handle dset = open_dataset(group, name);
  if (shape[0] > 0 && H5Dget_storage_size(dset.get()) < shape[0] * sizeof(double))
    throw std::runtime_error("dataset " + path + " claims " + std::to_string(shape[0])
                             + " values but stores fewer");
  std::vector<double> values(shape[0]);
  read_dataset(group, name, values.data(), shape[0], 0, H5T_NATIVE_DOUBLE);
  return values;
}

void write_string_dataset(const Location& group, const std::string& name,
                          std::span<const std::string> values) {
  std::size_t size = 1;
  for (const auto& s : values) size = std::max(size, s.size());
  Handle type = datatype(H5Tcopy(H5T_C_S1), "copying the string type");
  check(H5Tset_size(type.get(), size), "setting a string size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "setting string padding");
  std::vector<char> buffer(size * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(buffer.data() + i * size, values[i].data(), values[i].size());
  write_dataset(group, name, buffer.data(), values.size(), 0, type.get(), type.get());
}

std::vector<std::string> read_string_dataset(const Location& group, const std::string& name) {
  const std::string path = group.child(name);
  Handle dset = open_dataset(group, name);
  const std::vector<hsize_t> dims = shape_of(dset, path);
  if (dims.size() != 1) throw std::runtime_error("dataset " + path + " is not one-dimensional");
  Handle type = datatype(H5Dget_type(dset.get()), "reading the type of dataset " + path);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    throw std::runtime_error("dataset " + path + " does not hold fixed-length strings");
  const std::size_t size = H5Tget_size(type.get());
  std::vector<char> buffer(size * dims[0]);
  if (dims[0] > 0)
    check(H5Dread(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
          "reading dataset " + path);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < dims[0]; ++i) {
    const char* begin = buffer.data() + i * size;
    out.emplace_back(begin, strnlen(begin, size));
  }
  return out;
}

}  // namespace shockbench::solver::hdf5
