#pragma once
// Typed attribute and dataset access on top of the HDF5 C API, for the snapshot reader/writer.
//
// Every failure throws std::runtime_error with a message naming the object by its path in the
// file (e.g. "dataset /PartType0/Densities has 10 rows, expected 12"); the snapshot functions
// prefix the file name. Strings are fixed-length, null-padded ASCII, as SWIFT writes them (yt
// and swiftsimio decode them as bytes).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/hdf5_handles.hpp"
#include <hdf5.h>

#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver::hdf5 {

// An open object and its path in the file, for messages.
struct Location {
  hid_t id;
  std::string path;  // "/" for the root group, "/Header", "/PartType0/Densities", ...
  std::string child(const std::string& name) const {
    return path == "/" ? "/" + name : path + "/" + name;
  }
};

// Files. create_file truncates; groups created in it keep link and attribute creation order.
Handle create_file(const std::filesystem::path& path, hid_t access = H5P_DEFAULT);
// Opens read-only (or read-write), first telling a missing file from a non-HDF5 one.
Handle open_file(const std::filesystem::path& path, bool writable);

// Groups. create_group keeps link and attribute creation order, so ordered lists stay ordered.
Handle create_group(const Location& parent, const std::string& name);
Handle open_group(const Location& parent, const std::string& name);  // throws if missing
bool has_link(const Location& parent, const std::string& name);
std::vector<std::string> link_names(const Location& group);  // creation order when tracked

// Attributes.
void write_attribute(const Location& loc, const std::string& name, const AttributeValue& value);
void write_attribute(const Location& loc, const std::string& name, const char* value);
void write_attribute(const Location& loc, const std::string& name, float value);
void write_attribute(const Location& loc, const std::string& name, int value);
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const double> values);
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::int64_t> values);
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::uint64_t> values);
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::uint32_t> values);
void write_array_attribute(const Location& loc, const std::string& name,
                           std::span<const std::string> values);
// Writes each pair in order; keys must be non-empty and unique (std::invalid_argument).
void write_attributes(const Location& loc, const AttributeList& list);

std::vector<std::string> attribute_names(const Location& loc);  // creation order when tracked
AttributeValue read_attribute(const Location& loc, const std::string& name);  // scalar only
AttributeList read_attributes(const Location& loc);
double read_double(const Location& loc, const std::string& name);
std::int64_t read_int64(const Location& loc, const std::string& name);
std::string read_string(const Location& loc, const std::string& name);
std::vector<double> read_double_array(const Location& loc, const std::string& name);
std::vector<std::int64_t> read_int64_array(const Location& loc, const std::string& name);
std::vector<std::string> read_string_array(const Location& loc, const std::string& name);

// Datasets of `rows` x `cols` elements (cols == 0: one-dimensional), row-major `data`.
// file_type is the on-disk type (e.g. H5T_IEEE_F64LE), mem_type the native one.
Handle write_dataset(const Location& group, const std::string& name, const void* data, hsize_t rows,
                     hsize_t cols, hid_t file_type, hid_t mem_type);
// Rows [first, first + rows) of a dataset of `total` rows that the ranks of a shared file write
// together: every rank calls it with its own rows (possibly none) and the same name, total and
// types; `transfer` is the collective transfer list (H5P_DEFAULT in a file of one writer).
Handle write_dataset_rows(const Location& group, const std::string& name, const void* data,
                          hsize_t first, hsize_t rows, hsize_t total, hsize_t cols, hid_t file_type,
                          hid_t mem_type, hid_t transfer);
// Reads into `data` (rows x cols elements), checking rank, shape and type class first.
void read_dataset(const Location& group, const std::string& name, void* data, hsize_t rows,
                  hsize_t cols, hid_t mem_type);
// A one-dimensional dataset of doubles, whatever its length; its storage must hold that length
// (a corrupt shape cannot make the reader allocate more than the file holds).
std::vector<double> read_double_dataset(const Location& group, const std::string& name);
// Shape of a dataset: its dimensions (rank = size()).
std::vector<hsize_t> dataset_shape(const Location& group, const std::string& name);

// Fixed-length strings as a dataset (one row per string).
void write_string_dataset(const Location& group, const std::string& name,
                          std::span<const std::string> values);
std::vector<std::string> read_string_dataset(const Location& group, const std::string& name);

}  // namespace shockbench::solver::hdf5
