// Typed HDF5 attributes: scalars, small arrays, ordered key -> value lists (hdf5_util.hpp).

#include <cstring>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "io/hdf5_util.hpp"

namespace shockbench::solver::hdf5 {
namespace {

// Fixed-length, null-padded string type of `size` bytes (HDF5 rejects size 0).
Handle string_type(std::size_t size) {
  Handle type = datatype(H5Tcopy(H5T_C_S1), "copying the string type");
  check(H5Tset_size(type.get(), size == 0 ? 1 : size), "setting a string size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "setting string padding");
  return type;
}

void write_raw(const Location& loc, const std::string& name, hid_t file_type, hid_t mem_type,
               hid_t space, const void* data) {
  const std::string what = "attribute " + loc.path + ":" + name;
  if (H5Aexists(loc.id, name.c_str()) > 0)
    check(H5Adelete(loc.id, name.c_str()), "replacing " + what);
  Handle attr =
      attribute(H5Acreate2(loc.id, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                "creating " + what);
  if (H5Sget_simple_extent_npoints(space) > 0)  // empty arrays have nothing to write
    check(H5Awrite(attr.get(), mem_type, data), "writing " + what);
}

void write_scalar(const Location& loc, const std::string& name, hid_t file_type, hid_t mem_type,
                  const void* data) {
  Handle space = dataspace(H5Screate(H5S_SCALAR), "creating a scalar dataspace");
  write_raw(loc, name, file_type, mem_type, space.get(), data);
}

template <typename T>
void write_array(const Location& loc, const std::string& name, std::span<const T> values,
                 hid_t file_type, hid_t mem_type) {
  const hsize_t n = values.size();
  Handle space = dataspace(H5Screate_simple(1, &n, nullptr), "creating a dataspace");
  write_raw(loc, name, file_type, mem_type, space.get(), values.data());
}

std::string attr_what(const Location& loc, const std::string& name) {
  return "attribute " + loc.path + ":" + name;
}

Handle open_attribute(const Location& loc, const std::string& name) {
  if (H5Aexists(loc.id, name.c_str()) <= 0)
    throw std::runtime_error("missing " + attr_what(loc, name));
  return attribute(H5Aopen(loc.id, name.c_str(), H5P_DEFAULT), "opening " + attr_what(loc, name));
}

// Number of elements of an attribute (1 for a scalar).
hssize_t element_count(const Handle& attr, const std::string& what) {
  Handle space = dataspace(H5Aget_space(attr.get()), "reading the dataspace of " + what);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error("reading the size of " + what + " failed");
  return n;
}

// Reads `count` strings of an attribute (fixed-length or variable-length storage).
std::vector<std::string> read_strings(const Handle& attr, hssize_t count, const std::string& what) {
  Handle type = datatype(H5Aget_type(attr.get()), "reading the type of " + what);
  if (H5Tget_class(type.get()) != H5T_STRING) throw std::runtime_error(what + " is not a string");
  std::vector<std::string> out;
  if (count == 0) return out;
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem = datatype(H5Tcopy(H5T_C_S1), "copying the string type");
    check(H5Tset_size(mem.get(), H5T_VARIABLE), "setting a string size");
    std::vector<char*> ptrs(static_cast<std::size_t>(count), nullptr);
    check(H5Aread(attr.get(), mem.get(), ptrs.data()), "reading " + what);
    for (char* p : ptrs) {
      out.emplace_back(p ? p : "");
      H5free_memory(p);
    }
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::vector<char> buffer(size * static_cast<std::size_t>(count));
  check(H5Aread(attr.get(), type.get(), buffer.data()), "reading " + what);
  for (hssize_t i = 0; i < count; ++i) {
    const char* begin = buffer.data() + static_cast<std::size_t>(i) * size;
    out.emplace_back(begin, strnlen(begin, size));  // null padding or termination ends it
  }
  return out;
}

template <typename T>
std::vector<T> read_numbers(const Location& loc, const std::string& name, H5T_class_t cls,
                            hid_t mem_type) {
  const std::string what = attr_what(loc, name);
  Handle attr = open_attribute(loc, name);
  Handle type = datatype(H5Aget_type(attr.get()), "reading the type of " + what);
  const H5T_class_t found = H5Tget_class(type.get());
  // Integers may be read as doubles; floats are never silently truncated to integers.
  if (found != cls && !(cls == H5T_FLOAT && found == H5T_INTEGER))
    throw std::runtime_error(what + " has the wrong type (expected "
                             + (cls == H5T_FLOAT ? "a number)" : "an integer)"));
  std::vector<T> out(static_cast<std::size_t>(element_count(attr, what)));
  if (!out.empty()) check(H5Aread(attr.get(), mem_type, out.data()), "reading " + what);
  return out;
}

}  // namespace

void write_attribute(const Location& loc, const std::string& name, const AttributeValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) {
    Handle type = string_type(s->size());
    std::string padded = *s;
    padded.resize(H5Tget_size(type.get()), '\0');
    write_scalar(loc, name, type.get(), type.get(), padded.data());
  } else if (const auto* d = std::get_if<double>(&value)) {
    write_scalar(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d);
  } else {
    write_scalar(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &std::get<std::int64_t>(value));
  }
}
void write_attribute(const Location& loc, const std::string& name, const char* value) {
  write_attribute(loc, name, AttributeValue(std::string(value)));
}
void write_attribute(const Location& loc, const std::string& name, float value) {
  write_scalar(loc, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, &value);
}
void write_attribute(const Location& loc, const std::string& name, int value) {
  write_scalar(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value);
}

void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const double> values) {
  write_array(loc, name, values, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::int64_t> values) {
  write_array(loc, name, values, H5T_STD_I64LE, H5T_NATIVE_INT64);
}
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::uint64_t> values) {
  write_array(loc, name, values, H5T_STD_U64LE, H5T_NATIVE_UINT64);
}
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::uint32_t> values) {
  write_array(loc, name, values, H5T_STD_U32LE, H5T_NATIVE_UINT32);
}
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::string> values) {
  std::size_t size = 1;
  for (const auto& s : values) size = std::max(size, s.size());
  Handle type = string_type(size);
  std::vector<char> buffer(size * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(buffer.data() + i * size, values[i].data(), values[i].size());
  const hsize_t n = values.size();
  Handle space = dataspace(H5Screate_simple(1, &n, nullptr), "creating a dataspace");
  write_raw(loc, name, type.get(), type.get(), space.get(), buffer.data());
}

void write_attributes(const Location& loc, const AttributeList& list) {
  std::set<std::string> seen;
  for (const auto& [key, value] : list) {
    if (key.empty())
      throw std::invalid_argument("metadata key in " + loc.path + " must not be empty");
    if (!seen.insert(key).second)
      throw std::invalid_argument("metadata key '" + key + "' appears twice in " + loc.path);
    write_attribute(loc, key, value);
  }
}

std::vector<std::string> attribute_names(const Location& loc) {
  // Creation order if the object tracks it (every group this code creates), else name order.
  H5_index_t index = H5_INDEX_NAME;
  if (H5Iget_type(loc.id) == H5I_GROUP) {
    Handle gcpl = plist(H5Gget_create_plist(loc.id), "reading the properties of " + loc.path);
    unsigned flags = 0;
    if (H5Pget_attr_creation_order(gcpl.get(), &flags) >= 0 && (flags & H5P_CRT_ORDER_TRACKED))
      index = H5_INDEX_CRT_ORDER;
  }
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check(H5Aiterate2(loc.id, index, H5_ITER_INC, nullptr, collect, &names),
        "listing the attributes of " + loc.path);
  return names;
}

AttributeValue read_attribute(const Location& loc, const std::string& name) {
  const std::string what = attr_what(loc, name);
  Handle attr = open_attribute(loc, name);
  if (element_count(attr, what) != 1) throw std::runtime_error(what + " is not a single value");
  Handle type = datatype(H5Aget_type(attr.get()), "reading the type of " + what);
  switch (H5Tget_class(type.get())) {
    case H5T_STRING:
      return read_strings(attr, 1, what).front();
    case H5T_INTEGER:
      return read_int64(loc, name);
    case H5T_FLOAT:
      return read_double(loc, name);
    default:
      throw std::runtime_error(what + " is not a string, integer or float");
  }
}

AttributeList read_attributes(const Location& loc) {
  AttributeList list;
  for (const auto& name : attribute_names(loc)) list.emplace_back(name, read_attribute(loc, name));
  return list;
}

double read_double(const Location& loc, const std::string& name) {
  const auto v = read_numbers<double>(loc, name, H5T_FLOAT, H5T_NATIVE_DOUBLE);
  if (v.size() != 1) throw std::runtime_error(attr_what(loc, name) + " is not a single value");
  return v.front();
}
std::int64_t read_int64(const Location& loc, const std::string& name) {
  const auto v = read_numbers<std::int64_t>(loc, name, H5T_INTEGER, H5T_NATIVE_INT64);
  if (v.size() != 1) throw std::runtime_error(attr_what(loc, name) + " is not a single value");
  return v.front();
}
std::string read_string(const Location& loc, const std::string& name) {
  const std::string what = attr_what(loc, name);
  Handle attr = open_attribute(loc, name);
  if (element_count(attr, what) != 1) throw std::runtime_error(what + " is not a single value");
  return read_strings(attr, 1, what).front();
}
std::vector<double> read_double_array(const Location& loc, const std::string& name) {
  return read_numbers<double>(loc, name, H5T_FLOAT, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> read_int64_array(const Location& loc, const std::string& name) {
  return read_numbers<std::int64_t>(loc, name, H5T_INTEGER, H5T_NATIVE_INT64);
}
std::vector<std::string> read_string_array(const Location& loc, const std::string& name) {
  const std::string what = attr_what(loc, name);
  Handle attr = open_attribute(loc, name);
  return read_strings(attr, element_count(attr, what), what);
}

}  // namespace shockbench::solver::hdf5
