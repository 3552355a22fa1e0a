#include "io/hdf5_reader.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "io/hdf5_writer.h"

namespace rlvsim {
namespace {

// Reads the strings of a string-class attribute or dataset, variable-length or
// fixed-length. read(memory_type, buffer) performs the H5Aread/H5Dread.
// Returns false on an HDF5 failure; *is_string tells whether the type was a string.
bool read_strings(hid_t file_type, hid_t space, const std::function<herr_t(hid_t, void*)>& read,
                  std::vector<std::string>& out, bool& is_string) {
  out.clear();
  const H5T_class_t type_class = H5Tget_class(file_type);
  if (type_class == H5T_NO_CLASS) return false;
  is_string = type_class == H5T_STRING;
  if (!is_string) return true;
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) return false;
  if (n == 0) return true;
  const htri_t variable = H5Tis_variable_str(file_type);
  if (variable < 0) return false;
  if (variable > 0) {
    DatatypeHandle memory_type(H5Tcopy(H5T_C_S1));
    if (!memory_type.valid() || H5Tset_size(memory_type.get(), H5T_VARIABLE) < 0 ||
        H5Tset_cset(memory_type.get(), H5Tget_cset(file_type)) < 0) {
      return false;
    }
    std::vector<char*> buffer(static_cast<std::size_t>(n), nullptr);
    if (read(memory_type.get(), buffer.data()) < 0) return false;
    for (const char* text : buffer) out.emplace_back(text != nullptr ? text : "");
    return H5Dvlen_reclaim(memory_type.get(), space, H5P_DEFAULT, buffer.data()) >= 0;
  }
  const std::size_t size = H5Tget_size(file_type);
  if (size == 0) return false;
  DatatypeHandle memory_type(H5Tcopy(file_type));
  if (!memory_type.valid()) return false;
  std::vector<char> buffer(static_cast<std::size_t>(n) * size, '\0');
  if (read(memory_type.get(), buffer.data()) < 0) return false;
  const bool space_padded = H5Tget_strpad(file_type) == H5T_STR_SPACEPAD;
  for (hssize_t i = 0; i < n; ++i) {
    const char* begin = buffer.data() + static_cast<std::size_t>(i) * size;
    std::string text(begin, strnlen(begin, size));
    if (space_padded) text.erase(text.find_last_not_of(' ') + 1);
    out.push_back(std::move(text));
  }
  return true;
}

enum class AttributeStatus { kAbsent, kRead, kWrongType, kFailed };

AttributeStatus read_string_attribute(hid_t object, const std::string& key, std::vector<std::string>& out) {
  const htri_t exists = H5Aexists(object, key.c_str());
  if (exists < 0) return AttributeStatus::kFailed;
  if (exists == 0) return AttributeStatus::kAbsent;
  AttributeHandle attribute(H5Aopen(object, key.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) return AttributeStatus::kFailed;
  DatatypeHandle type(H5Aget_type(attribute.get()));
  DataspaceHandle space(H5Aget_space(attribute.get()));
  if (!type.valid() || !space.valid()) return AttributeStatus::kFailed;
  bool is_string = false;
  const auto read = [&](hid_t memory_type, void* buffer) { return H5Aread(attribute.get(), memory_type, buffer); };
  if (!read_strings(type.get(), space.get(), read, out, is_string)) return AttributeStatus::kFailed;
  return is_string ? AttributeStatus::kRead : AttributeStatus::kWrongType;
}

// Reads a scalar numeric attribute converted to memory_type (double or long);
// integer_only rejects floating-point attributes.
AttributeStatus read_numeric_attribute(hid_t object, const std::string& key, hid_t memory_type, bool integer_only,
                                       void* value) {
  const htri_t exists = H5Aexists(object, key.c_str());
  if (exists < 0) return AttributeStatus::kFailed;
  if (exists == 0) return AttributeStatus::kAbsent;
  AttributeHandle attribute(H5Aopen(object, key.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) return AttributeStatus::kFailed;
  DatatypeHandle type(H5Aget_type(attribute.get()));
  DataspaceHandle space(H5Aget_space(attribute.get()));
  if (!type.valid() || !space.valid()) return AttributeStatus::kFailed;
  const H5T_class_t type_class = H5Tget_class(type.get());
  const bool numeric = type_class == H5T_INTEGER || (!integer_only && type_class == H5T_FLOAT);
  if (!numeric || H5Sget_simple_extent_npoints(space.get()) != 1) return AttributeStatus::kWrongType;
  return H5Aread(attribute.get(), memory_type, value) >= 0 ? AttributeStatus::kRead : AttributeStatus::kFailed;
}

// [rows], [columns] of a rank-1 or rank-2 dataset; false on failure or another rank.
bool dataset_shape(hid_t dataset, std::size_t& rows, std::size_t& columns) {
  DataspaceHandle space(H5Dget_space(dataset));
  if (!space.valid()) return false;
  std::array<hsize_t, 2> dims{0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) return false;
  rows = static_cast<std::size_t>(dims[0]);
  columns = rank == 2 ? static_cast<std::size_t>(dims[1]) : 1;
  return true;
}

// Reads rows first_row .. first_row + row_count - 1 (all columns) as doubles.
bool read_double_rows(hid_t dataset, std::size_t first_row, std::size_t row_count, std::size_t columns,
                      std::vector<double>& out) {
  out.assign(row_count * columns, 0.0);
  if (out.empty()) return true;
  DataspaceHandle file_space(H5Dget_space(dataset));
  if (!file_space.valid()) return false;
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  if (rank < 1 || rank > 2) return false;
  const std::array<hsize_t, 2> start{first_row, 0};
  const std::array<hsize_t, 2> count{row_count, columns};
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0) {
    return false;
  }
  const hsize_t n_values = out.size();
  DataspaceHandle memory_space(H5Screate_simple(1, &n_values, nullptr));
  if (!memory_space.valid()) return false;
  return H5Dread(dataset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT, out.data()) >= 0;
}

}  // namespace

struct TrajectoryReader::File {
  FileHandle handle;
  hid_t get() const { return handle.get(); }
};

TrajectoryReader::TrajectoryReader(TrajectoryReader&&) noexcept = default;
TrajectoryReader& TrajectoryReader::operator=(TrajectoryReader&&) noexcept = default;
TrajectoryReader::~TrajectoryReader() = default;

TrajectoryReader::TrajectoryReader(const std::string& path) : path_(path), file_(std::make_unique<File>()) {
  const std::string cannot_open = "cannot open trajectory file '" + path_ + "': ";
  std::error_code error;
  const auto status = std::filesystem::status(path_, error);
  if (!std::filesystem::exists(status)) throw std::runtime_error(cannot_open + "no such file");
  if (std::filesystem::is_directory(status)) throw std::runtime_error(cannot_open + "it is a folder");

  silence_hdf5_error_printing();
  const htri_t is_hdf5 = H5Fis_hdf5(path_.c_str());
  if (is_hdf5 == 0) throw std::runtime_error(cannot_open + "not an HDF5 file, so not an rlvsim trajectory file");
  if (is_hdf5 < 0) fail("check the HDF5 signature of", "/");

  file_->handle = FileHandle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_->handle.valid()) {
    const std::string reason = hdf5_error_reason();
    throw std::runtime_error(cannot_open + (reason.empty() ? "HDF5 cannot open it" : reason) + hdf5_lock_hint(reason));
  }

  std::vector<std::string> format;
  switch (read_string_attribute(file_->get(), TrajectoryWriter::kFormatAttribute, format)) {
    case AttributeStatus::kFailed: fail(std::string("read attribute '") + TrajectoryWriter::kFormatAttribute + "' of", "/");
    case AttributeStatus::kAbsent:
    case AttributeStatus::kWrongType:
      throw std::runtime_error(cannot_open + "an HDF5 file but not an rlvsim trajectory file (no string root attribute '" +
                               TrajectoryWriter::kFormatAttribute + "')");
    case AttributeStatus::kRead: break;
  }
  if (format.size() != 1 || format[0] != TrajectoryWriter::kFormatValue) {
    throw std::runtime_error(cannot_open + "file format '" + (format.empty() ? "" : format[0]) +
                             "' is not the one this program reads ('" + TrajectoryWriter::kFormatValue + "')");
  }
  const htri_t has_trajectory = H5Lexists(file_->get(), "trajectory", H5P_DEFAULT);
  if (has_trajectory < 0) fail("look for group", "/trajectory");
  if (has_trajectory == 0) throw std::runtime_error(cannot_open + "it has no /trajectory group");

  GroupHandle group(H5Gopen2(file_->get(), "trajectory", H5P_DEFAULT));
  if (!group.valid()) fail("open group", "/trajectory");
  H5G_info_t info{};
  if (H5Gget_info(group.get(), &info) < 0) fail("list group", "/trajectory");
  // Declaration order when the writer tracked creation order; name order otherwise.
  H5_index_t index = H5_INDEX_NAME;
  PropertyListHandle gcpl(H5Gget_create_plist(group.get()));
  unsigned order_flags = 0;
  if (gcpl.valid() && H5Pget_link_creation_order(gcpl.get(), &order_flags) >= 0 &&
      (order_flags & H5P_CRT_ORDER_INDEXED) != 0) {
    index = H5_INDEX_CRT_ORDER;
  }
  bool first = true;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail("list group", "/trajectory");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    if (H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0) {
      fail("list group", "/trajectory");
    }
    name.resize(static_cast<std::size_t>(length));
    DatasetHandle dataset(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT));
    if (!dataset.valid()) fail("open dataset", "/trajectory/" + name);
    Signal signal{name, 1, 0};
    if (!dataset_shape(dataset.get(), signal.rows, signal.columns)) {
      throw std::runtime_error("trajectory file '" + path_ + "': dataset '/trajectory/" + name +
                               "' is not a table of rank 1 or 2");
    }
    rows_ = first ? signal.rows : std::min(rows_, signal.rows);
    first = false;
    signals_.push_back(std::move(signal));
  }
}

std::vector<std::string> TrajectoryReader::signal_names() const {
  std::vector<std::string> names;
  for (const Signal& s : signals_) names.push_back(s.name);
  return names;
}

const TrajectoryReader::Signal& TrajectoryReader::signal(const std::string& name) const {
  for (const Signal& s : signals_) {
    if (s.name == name) return s;
  }
  std::string known;
  for (const Signal& s : signals_) known += (known.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument("trajectory file '" + path_ + "' has no signal '" + name + "' (it has: " + known + ")");
}

std::string TrajectoryReader::units(const std::string& name) const {
  signal(name);
  silence_hdf5_error_printing();
  const std::string object = "/trajectory/" + name;
  DatasetHandle dataset(H5Dopen2(file_->get(), object.c_str(), H5P_DEFAULT));
  if (!dataset.valid()) fail("open dataset", object);
  std::vector<std::string> value;
  const AttributeStatus status = read_string_attribute(dataset.get(), "units", value);
  if (status == AttributeStatus::kFailed || status == AttributeStatus::kWrongType) fail("read attribute 'units' of", object);
  return value.empty() ? std::string() : value[0];
}

std::string TrajectoryReader::description(const std::string& name) const {
  signal(name);
  silence_hdf5_error_printing();
  const std::string object = "/trajectory/" + name;
  DatasetHandle dataset(H5Dopen2(file_->get(), object.c_str(), H5P_DEFAULT));
  if (!dataset.valid()) fail("open dataset", object);
  std::vector<std::string> value;
  const AttributeStatus status = read_string_attribute(dataset.get(), "description", value);
  if (status == AttributeStatus::kFailed || status == AttributeStatus::kWrongType) {
    fail("read attribute 'description' of", object);
  }
  return value.empty() ? std::string() : value[0];
}

std::size_t TrajectoryReader::columns(const std::string& name) const { return signal(name).columns; }

std::vector<double> TrajectoryReader::read(const std::string& name) const { return read_rows(name, 0, rows_); }

std::vector<double> TrajectoryReader::read_rows(const std::string& name, std::size_t first_row,
                                                std::size_t row_count) const {
  const Signal& s = signal(name);
  if (first_row > rows_ || row_count > rows_ - first_row) {
    throw std::out_of_range("trajectory file '" + path_ + "': rows " + std::to_string(first_row) + " + " +
                            std::to_string(row_count) + " of signal '" + name + "' requested, the file has " +
                            std::to_string(rows_) + " rows");
  }
  silence_hdf5_error_printing();
  const std::string object = "/trajectory/" + name;
  DatasetHandle dataset(H5Dopen2(file_->get(), object.c_str(), H5P_DEFAULT));
  if (!dataset.valid()) fail("open dataset", object);
  std::vector<double> values;
  if (!read_double_rows(dataset.get(), first_row, row_count, s.columns, values)) fail("read dataset", object);
  return values;
}

std::optional<std::string> TrajectoryReader::root_attribute_string(const std::string& key) const {
  silence_hdf5_error_printing();
  std::vector<std::string> value;
  switch (read_string_attribute(file_->get(), key, value)) {
    case AttributeStatus::kAbsent: return std::nullopt;
    case AttributeStatus::kWrongType:
      throw std::invalid_argument("trajectory file '" + path_ + "': root attribute '" + key + "' is not a string");
    case AttributeStatus::kFailed: fail("read attribute '" + key + "' of", "/");
    case AttributeStatus::kRead: break;
  }
  if (value.size() != 1) {
    throw std::invalid_argument("trajectory file '" + path_ + "': root attribute '" + key + "' is not one string");
  }
  return value[0];
}

std::optional<double> TrajectoryReader::root_attribute_double(const std::string& key) const {
  silence_hdf5_error_printing();
  double value = 0.0;
  switch (read_numeric_attribute(file_->get(), key, H5T_NATIVE_DOUBLE, false, &value)) {
    case AttributeStatus::kAbsent: return std::nullopt;
    case AttributeStatus::kWrongType:
      throw std::invalid_argument("trajectory file '" + path_ + "': root attribute '" + key + "' is not one number");
    case AttributeStatus::kFailed: fail("read attribute '" + key + "' of", "/");
    case AttributeStatus::kRead: break;
  }
  return value;
}

std::optional<long> TrajectoryReader::root_attribute_long(const std::string& key) const {
  silence_hdf5_error_printing();
  long value = 0;
  switch (read_numeric_attribute(file_->get(), key, H5T_NATIVE_LONG, true, &value)) {
    case AttributeStatus::kAbsent: return std::nullopt;
    case AttributeStatus::kWrongType:
      throw std::invalid_argument("trajectory file '" + path_ + "': root attribute '" + key + "' is not one integer");
    case AttributeStatus::kFailed: fail("read attribute '" + key + "' of", "/");
    case AttributeStatus::kRead: break;
  }
  return value;
}

std::vector<std::string> TrajectoryReader::event_state_names() const {
  silence_hdf5_error_printing();
  const bool exists = H5Lexists(file_->get(), "events", H5P_DEFAULT) > 0 &&
                      H5Lexists(file_->get(), "events/state", H5P_DEFAULT) > 0;
  if (!exists) return {};
  DatasetHandle dataset(H5Dopen2(file_->get(), "events/state", H5P_DEFAULT));
  if (!dataset.valid()) fail("open dataset", "/events/state");
  std::vector<std::string> names;
  const AttributeStatus status = read_string_attribute(dataset.get(), "state_names", names);
  if (status == AttributeStatus::kFailed || status == AttributeStatus::kWrongType) {
    fail("read attribute 'state_names' of", "/events/state");
  }
  return names;
}

std::vector<std::string> TrajectoryReader::event_state_units() const {
  silence_hdf5_error_printing();
  const bool exists = H5Lexists(file_->get(), "events", H5P_DEFAULT) > 0 &&
                      H5Lexists(file_->get(), "events/state", H5P_DEFAULT) > 0;
  if (!exists) return {};
  DatasetHandle dataset(H5Dopen2(file_->get(), "events/state", H5P_DEFAULT));
  if (!dataset.valid()) fail("open dataset", "/events/state");
  std::vector<std::string> units;
  const AttributeStatus status = read_string_attribute(dataset.get(), "state_units", units);
  if (status == AttributeStatus::kFailed || status == AttributeStatus::kWrongType) {
    fail("read attribute 'state_units' of", "/events/state");
  }
  return units;
}

std::vector<TrajectoryReader::Event> TrajectoryReader::events() const {
  silence_hdf5_error_printing();
  // A file without /events (not written by this writer) simply has no events.
  if (H5Lexists(file_->get(), "events", H5P_DEFAULT) <= 0) return {};
  DatasetHandle names_dataset(H5Dopen2(file_->get(), "events/name", H5P_DEFAULT));
  if (!names_dataset.valid()) fail("open dataset", "/events/name");
  DatasetHandle time_dataset(H5Dopen2(file_->get(), "events/time", H5P_DEFAULT));
  if (!time_dataset.valid()) fail("open dataset", "/events/time");
  DatasetHandle state_dataset(H5Dopen2(file_->get(), "events/state", H5P_DEFAULT));
  if (!state_dataset.valid()) fail("open dataset", "/events/state");

  std::size_t name_rows = 0, time_rows = 0, state_rows = 0, columns = 0, state_columns = 0;
  if (!dataset_shape(names_dataset.get(), name_rows, columns)) fail("get the shape of dataset", "/events/name");
  if (!dataset_shape(time_dataset.get(), time_rows, columns)) fail("get the shape of dataset", "/events/time");
  if (!dataset_shape(state_dataset.get(), state_rows, state_columns)) fail("get the shape of dataset", "/events/state");
  // Complete events only (the three datasets are extended one after the other).
  const std::size_t n = std::min({name_rows, time_rows, state_rows});

  std::vector<std::string> names;
  if (n > 0) {
    DatatypeHandle type(H5Dget_type(names_dataset.get()));
    DataspaceHandle file_space(H5Dget_space(names_dataset.get()));
    if (!type.valid() || !file_space.valid()) fail("read dataset", "/events/name");
    const hsize_t start = 0, count = n;
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0) {
      fail("read dataset", "/events/name");
    }
    DataspaceHandle memory_space(H5Screate_simple(1, &count, nullptr));
    if (!memory_space.valid()) fail("read dataset", "/events/name");
    const auto read = [&](hid_t memory_type, void* buffer) {
      return H5Dread(names_dataset.get(), memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, buffer);
    };
    bool is_string = false;
    if (!read_strings(type.get(), memory_space.get(), read, names, is_string)) fail("read dataset", "/events/name");
    if (!is_string) throw std::runtime_error("trajectory file '" + path_ + "': dataset /events/name is not strings");
  }
  std::vector<double> times, states;
  if (!read_double_rows(time_dataset.get(), 0, n, 1, times)) fail("read dataset", "/events/time");
  if (!read_double_rows(state_dataset.get(), 0, n, state_columns, states)) fail("read dataset", "/events/state");

  std::vector<Event> result(n);
  for (std::size_t i = 0; i < n; ++i) {
    result[i].name = names[i];
    result[i].time = times[i];
    const auto row = states.begin() + static_cast<std::ptrdiff_t>(i * state_columns);
    result[i].state.assign(row, row + static_cast<std::ptrdiff_t>(state_columns));
  }
  return result;
}

void TrajectoryReader::fail(const std::string& operation, const std::string& object) const {
  const std::string reason = hdf5_error_reason();
  throw std::runtime_error("HDF5 file '" + path_ + "': cannot " + operation + " '" + object + "'" +
                           (reason.empty() ? "" : ": " + reason));
}

}  // namespace rlvsim
