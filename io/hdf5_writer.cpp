#include "io/hdf5_writer.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <set>
#include <stdexcept>

namespace rlvsim {
namespace {

// Variable-length UTF-8 string type, for attributes and /events/name.
DatatypeHandle make_vlen_string_type() {
  DatatypeHandle type(H5Tcopy(H5T_C_S1));
  if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    return DatatypeHandle();
  }
  return type;
}

// Chunked, extendible-along-rows, unfiltered dataset of shape (0[, columns]).
DatasetHandle create_extendible_dataset(hid_t parent, const std::string& name, hid_t type, std::size_t columns,
                                        bool two_dimensional, std::size_t chunk_rows) {
  const int rank = two_dimensional ? 2 : 1;
  const std::array<hsize_t, 2> dims{0, static_cast<hsize_t>(columns)};
  // A (N, 0) table cannot have a fixed 0-wide dimension with a 1-wide chunk.
  const std::array<hsize_t, 2> max_dims{H5S_UNLIMITED, columns > 0 ? static_cast<hsize_t>(columns) : H5S_UNLIMITED};
  const std::array<hsize_t, 2> chunk{static_cast<hsize_t>(chunk_rows),
                                     static_cast<hsize_t>(std::max<std::size_t>(columns, 1))};
  DataspaceHandle space(H5Screate_simple(rank, dims.data(), max_dims.data()));
  PropertyListHandle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!space.valid() || !dcpl.valid() || H5Pset_chunk(dcpl.get(), rank, chunk.data()) < 0) return DatasetHandle();
  // Numbers: no fill of new chunks (every row is written before the extent
  // covers it, so a fill would be a memset of every chunk for nothing).
  if (H5Tis_variable_str(type) <= 0 && H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER) < 0) return DatasetHandle();
  // A small chunk cache (TrajectoryWriter::kChunkCacheBytes): HDF5's
  // default 1 MiB a dataset keeps a zeroed copy of every written chunk, about
  // 100 MB of fresh heap for the 123 datasets of a 100 Hz mission, paid in
  // the kernel (mprotect, page faults). 64 KiB still holds a partial chunk
  // between flushes. Crash robustness does not depend on the cache size
  // (io/hdf5_writer.h, Crash robustness; docs/performance.md has the figures).
  PropertyListHandle dapl(H5Pcreate(H5P_DATASET_ACCESS));
  if (!dapl.valid() || H5Pset_chunk_cache(dapl.get(), TrajectoryWriter::kChunkCacheSlots,
                                          TrajectoryWriter::kChunkCacheBytes, 1.0) < 0) {
    return DatasetHandle();
  }
  return DatasetHandle(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()));
}

// Grows a dataset's first dimension to new_rows and writes `data` (row-major,
// rows first_row .. new_rows-1, all columns). Returns false on any failure.
bool extend_and_write(hid_t dataset, hid_t mem_type, std::size_t first_row, std::size_t new_rows, const void* data,
                      hid_t transfer = H5P_DEFAULT) {
  DataspaceHandle old_space(H5Dget_space(dataset));
  if (!old_space.valid()) return false;
  std::array<hsize_t, 2> dims{};
  const int rank = H5Sget_simple_extent_dims(old_space.get(), dims.data(), nullptr);
  if (rank < 1 || rank > 2) return false;
  dims[0] = new_rows;
  if (H5Dset_extent(dataset, dims.data()) < 0) return false;
  DataspaceHandle file_space(H5Dget_space(dataset));
  if (!file_space.valid()) return false;
  std::array<hsize_t, 2> start{first_row, 0};
  std::array<hsize_t, 2> count{new_rows - first_row, dims[1]};
  if (rank == 1) count[1] = 1;
  const hsize_t n_values = count[0] * count[1];
  if (n_values == 0) return true;
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0) {
    return false;
  }
  // The memory space has the shape of the file selection (rows, columns), so
  // that HDF5 copies the block as one contiguous piece instead of iterating
  // over its elements (which it does for a 1-D memory space against a 2-D
  // selection).
  DataspaceHandle mem_space(H5Screate_simple(rank, count.data(), nullptr));
  if (!mem_space.valid()) return false;
  return H5Dwrite(dataset, mem_type, mem_space.get(), file_space.get(), transfer, data) >= 0;
}

void validate_signals(const std::string& path, const std::vector<SignalSpec>& signals, std::size_t block_rows) {
  const std::string where = "TrajectoryWriter for file '" + path + "': ";
  if (signals.empty()) throw std::invalid_argument(where + "no signals given");
  if (block_rows == 0) throw std::invalid_argument(where + "block_rows must be at least 1");
  std::set<std::string> seen;
  for (const SignalSpec& signal : signals) {
    if (signal.name.empty()) throw std::invalid_argument(where + "a signal has an empty name");
    if (signal.name.find_first_of("/,") != std::string::npos) {
      throw std::invalid_argument(where + "signal name '" + signal.name + "' contains '/' or ','");
    }
    if (signal.name == ".") throw std::invalid_argument(where + "signal name '.' is not allowed");
    if (signal.columns == 0) throw std::invalid_argument(where + "signal '" + signal.name + "' has 0 columns");
    if (!seen.insert(signal.name).second) {
      throw std::invalid_argument(where + "signal '" + signal.name + "' is declared twice");
    }
  }
}

// Why the file cannot be created, in words, checked before asking HDF5.
void check_parent_folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code error;
  const auto status = std::filesystem::status(parent, error);
  if (!std::filesystem::exists(status)) {
    throw std::runtime_error("cannot create HDF5 file '" + path + "': folder '" + parent.string() +
                             "' does not exist");
  }
  if (!std::filesystem::is_directory(status)) {
    throw std::runtime_error("cannot create HDF5 file '" + path + "': '" + parent.string() + "' is not a folder");
  }
}

/// The file access properties of a new run file. Earliest format bounds on
/// purpose (crash robustness) and HDF5's default file locking (see the
/// header). Metadata cache evictions off: metadata reaches the disk only at a
/// flush, so a killed process leaves the file as of its last flush (with
/// evictions on, HDF5 may write a dataset's new extent before its rows, and a
/// file killed mid-block then reads zeros).
PropertyListHandle file_access_properties(const std::string& path) {
  PropertyListHandle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5AC_cache_config_t cache{};
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (!fapl.valid() || H5Pget_mdc_config(fapl.get(), &cache) < 0) {
    throw std::runtime_error("cannot create HDF5 file '" + path + "': file access properties: " + hdf5_error_reason());
  }
  cache.evictions_enabled = false;
  cache.incr_mode = H5C_incr__off;
  cache.flash_incr_mode = H5C_flash_incr__off;
  cache.decr_mode = H5C_decr__off;
  if (H5Pset_mdc_config(fapl.get(), &cache) < 0) {
    throw std::runtime_error("cannot create HDF5 file '" + path + "': metadata cache settings: " + hdf5_error_reason());
  }
  return fapl;
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::string& path, std::vector<SignalSpec> signals, std::size_t block_rows)
    : path_(path),
      signals_(std::move(signals)),
      block_rows_(block_rows),
      chunk_rows_(block_rows % kDefaultChunkRows == 0 ? kDefaultChunkRows : block_rows) {
  validate_signals(path_, signals_, block_rows_);
  for (const SignalSpec& signal : signals_) {
    column_offsets_.push_back(row_width_);
    row_width_ += signal.columns;
  }
  for (std::size_t s = 0; s < signals_.size(); ++s) {
    for (std::size_t c = 0; c < signals_[s].columns; ++c) {
      value_block_start_.push_back(block_rows_ * column_offsets_[s] + c);
      value_row_stride_.push_back(signals_[s].columns);
    }
  }
  // Not zeroed: only rows appended are ever read, and zeroing an 8 MB block
  // touches every page of it at start-up for nothing.
  buffer_.reset(new double[block_rows_ * row_width_]);
  silence_hdf5_error_printing();
  check_parent_folder(path_);

  PropertyListHandle fapl = file_access_properties(path_);
  file_ = FileHandle(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
  if (!file_.valid()) {
    const std::string reason = hdf5_error_reason();
    throw std::runtime_error("cannot create HDF5 file '" + path_ + "'" + (reason.empty() ? "" : ": " + reason) +
                             hdf5_lock_hint(reason));
  }
  write_string_attribute(file_.get(), "/", kFormatAttribute, kFormatValue);
  // Writing a string converts it through HDF5's type-conversion and background
  // buffers, 1 MiB each by default and allocated zeroed for every write: two
  // fresh megabytes (memset and page faults) per event. One event name needs
  // 16 bytes.
  event_transfer_ = PropertyListHandle(H5Pcreate(H5P_DATASET_XFER));
  if (!event_transfer_.valid() || H5Pset_buffer(event_transfer_.get(), kEventTransferBufferBytes, nullptr, nullptr) < 0) {
    fail("create the transfer properties of", "/events/name");
  }

  // Track link creation order so that readers list signals in declaration order.
  PropertyListHandle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  if (!gcpl.valid() ||
      H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) < 0) {
    fail("create group properties for", "/trajectory");
  }
  trajectory_group_ = GroupHandle(H5Gcreate2(file_.get(), "trajectory", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!trajectory_group_.valid()) fail("create group", "/trajectory");
  for (const SignalSpec& signal : signals_) {
    const std::string object = "/trajectory/" + signal.name;
    DatasetHandle dataset = create_extendible_dataset(trajectory_group_.get(), signal.name, H5T_IEEE_F64LE,
                                                      signal.columns, signal.columns > 1, chunk_rows_);
    if (!dataset.valid()) fail("create dataset", object);
    write_string_attribute(dataset.get(), object, "units", signal.units);
    if (!signal.description.empty()) write_string_attribute(dataset.get(), object, "description", signal.description);
    signal_datasets_.push_back(std::move(dataset));
  }

  events_group_ = GroupHandle(H5Gcreate2(file_.get(), "events", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!events_group_.valid()) fail("create group", "/events");
  DatatypeHandle string_type = make_vlen_string_type();
  if (!string_type.valid()) fail("create string type for", "/events/name");
  event_name_dataset_ =
      create_extendible_dataset(events_group_.get(), "name", string_type.get(), 1, false, kEventChunkRows);
  if (!event_name_dataset_.valid()) fail("create dataset", "/events/name");
  event_time_dataset_ = create_extendible_dataset(events_group_.get(), "time", H5T_IEEE_F64LE, 1, false, kEventChunkRows);
  if (!event_time_dataset_.valid()) fail("create dataset", "/events/time");
  write_string_attribute(event_time_dataset_.get(), "/events/time", "units", "s");
  create_event_state_dataset();

  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) fail("flush", "/");
}

TrajectoryWriter::~TrajectoryWriter() {
  try {
    close();
  } catch (const std::exception& error) {
    std::cerr << "rlvsim: " << error.what() << '\n';
  }
}

void TrajectoryWriter::append_row(std::span<const double> row) {
  require_open("append a row to");
  if (row.size() != row_width_) {
    throw std::invalid_argument("TrajectoryWriter: row of " + std::to_string(row.size()) + " values given for file '" +
                                path_ + "', expected " + std::to_string(row_width_) + " (sum of signal columns)");
  }
  // Each value goes straight to its signal's block (rows x columns, as the
  // dataset stores them), through a flat map from row position to block
  // place: write_block hands the blocks to HDF5 as they are. A row-major
  // buffer transposed per signal at write time, or a loop over signals here,
  // would touch every value twice.
  double* const buffer = buffer_.get();
  for (std::size_t v = 0; v < row_width_; ++v) {
    buffer[value_block_start_[v] + buffered_rows_ * value_row_stride_[v]] = row[v];
  }
  ++buffered_rows_;
  // Blocks end on block boundaries (whole chunks), also after a flush() wrote a partial block.
  // A full block is flushed at once, so that the file on disk never holds a
  // block whose metadata was not written.
  if (rows_written() % block_rows_ == 0) flush();
}

void TrajectoryWriter::require_room_for_block() {
  const double needed = static_cast<double>(block_rows_ * row_width_) * 8.0 + kRoomMarginBytes;
  std::string shortage;
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::absolute(path_, error).parent_path();
  const std::filesystem::space_info space = std::filesystem::space(folder, error);
  if (!error && static_cast<double>(space.available) < needed) {
    shortage = "folder '" + folder.string() + "' has " + std::to_string(space.available / 1024) + " KiB free";
  }
  rlimit limit{};
  hsize_t size = 0;
  if (shortage.empty() && getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      H5Fget_filesize(file_.get(), &size) >= 0 && static_cast<double>(size) + needed > static_cast<double>(limit.rlim_cur)) {
    shortage = "the file size limit (ulimit -f) is " + std::to_string(limit.rlim_cur / 1024) + " KiB and the file has " +
               std::to_string(size / 1024) + " KiB";
  }
  if (shortage.empty()) return;
  const std::size_t kept = rows_on_disk_;
  buffered_rows_ = 0;  // cannot be written; dropped so that close() leaves a consistent file
  throw std::runtime_error("HDF5 file '" + path_ + "': no room for rows " + std::to_string(kept) + ".." +
                           std::to_string(kept + block_rows_ - 1) + " (" + std::to_string(static_cast<long>(needed / 1024)) +
                           " KiB): " + shortage + "; the file keeps its first " + std::to_string(kept) + " rows");
}

void TrajectoryWriter::write_block() {
  if (buffered_rows_ == 0) return;
  // A block that starts a new chunk grows the file: check first, so that a full
  // disk stops the writer while the file on disk is still consistent.
  if (rows_on_disk_ % block_rows_ == 0) require_room_for_block();
  silence_hdf5_error_printing();
  const std::size_t new_rows = rows_on_disk_ + buffered_rows_;
  for (std::size_t s = 0; s < signals_.size(); ++s) {
    const double* block = buffer_.get() + block_rows_ * column_offsets_[s];
    if (!extend_and_write(signal_datasets_[s].get(), H5T_NATIVE_DOUBLE, rows_on_disk_, new_rows, block)) {
      fail("write rows " + std::to_string(rows_on_disk_) + ".." + std::to_string(new_rows - 1) + " of dataset",
           "/trajectory/" + signals_[s].name);
    }
  }
  rows_on_disk_ = new_rows;
  buffered_rows_ = 0;
}

void TrajectoryWriter::create_event_state_dataset() {
  event_state_dataset_ = create_extendible_dataset(events_group_.get(), "state", H5T_IEEE_F64LE,
                                                   event_state_names_.size(), true, kEventChunkRows);
  if (!event_state_dataset_.valid()) fail("create dataset", "/events/state");
  write_string_array_attribute(event_state_dataset_.get(), "/events/state", "state_names", event_state_names_);
  if (!event_state_units_.empty()) {
    write_string_array_attribute(event_state_dataset_.get(), "/events/state", "state_units", event_state_units_);
  }
}

void TrajectoryWriter::set_event_state_layout(std::vector<std::string> state_component_names,
                                              std::vector<std::string> state_component_units) {
  require_open("set the event state layout of");
  if (events_written_ > 0) {
    throw std::runtime_error("TrajectoryWriter: the event state layout of file '" + path_ +
                             "' must be set before the first event");
  }
  if (!state_component_units.empty() && state_component_units.size() != state_component_names.size()) {
    throw std::invalid_argument("TrajectoryWriter: " + std::to_string(state_component_units.size()) +
                                " state units given for " + std::to_string(state_component_names.size()) +
                                " state names (file '" + path_ + "')");
  }
  silence_hdf5_error_printing();
  event_state_names_ = std::move(state_component_names);
  event_state_units_ = std::move(state_component_units);
  // The (still empty) dataset's width is fixed at creation: replace it.
  event_state_dataset_.close();
  if (H5Ldelete(events_group_.get(), "state", H5P_DEFAULT) < 0) fail("replace dataset", "/events/state");
  create_event_state_dataset();
}

void TrajectoryWriter::append_event(const std::string& name, double t, std::span<const double> state) {
  require_open("append an event to");
  if (state.size() != event_state_names_.size()) {
    throw std::invalid_argument("TrajectoryWriter: event '" + name + "' at t = " + std::to_string(t) + " s has " +
                                std::to_string(state.size()) + " state values, the layout set with "
                                "set_event_state_layout has " + std::to_string(event_state_names_.size()) +
                                " (file '" + path_ + "')");
  }
  silence_hdf5_error_printing();
  const std::size_t n = events_written_;
  DatatypeHandle string_type = make_vlen_string_type();
  const char* name_data = name.c_str();
  if (!string_type.valid() ||
      !extend_and_write(event_name_dataset_.get(), string_type.get(), n, n + 1, &name_data, event_transfer_.get())) {
    fail("append event '" + name + "' to dataset", "/events/name");
  }
  if (!extend_and_write(event_time_dataset_.get(), H5T_NATIVE_DOUBLE, n, n + 1, &t)) {
    fail("append event '" + name + "' to dataset", "/events/time");
  }
  if (!extend_and_write(event_state_dataset_.get(), H5T_NATIVE_DOUBLE, n, n + 1, state.data())) {
    fail("append event '" + name + "' to dataset", "/events/state");
  }
  ++events_written_;
}

void TrajectoryWriter::set_root_attribute(const std::string& key, const std::string& value) {
  require_open("set a root attribute of");
  if (key == kFormatAttribute) {
    throw std::invalid_argument("TrajectoryWriter: root attribute '" + key + "' of file '" + path_ + "' is reserved");
  }
  write_string_attribute(file_.get(), "/", key, value);
}

namespace {
// Writes a scalar numeric attribute, replacing any attribute of that name.
bool write_scalar_attribute(hid_t object, const std::string& key, hid_t file_type, hid_t mem_type, const void* value) {
  const htri_t exists = H5Aexists(object, key.c_str());
  if (exists < 0 || (exists > 0 && H5Adelete(object, key.c_str()) < 0)) return false;
  DataspaceHandle space(H5Screate(H5S_SCALAR));
  if (!space.valid()) return false;
  AttributeHandle attribute(H5Acreate2(object, key.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  return attribute.valid() && H5Awrite(attribute.get(), mem_type, value) >= 0;
}
}  // namespace

void TrajectoryWriter::set_root_attribute(const std::string& key, double value) {
  require_open("set a root attribute of");
  if (key == kFormatAttribute) {
    throw std::invalid_argument("TrajectoryWriter: root attribute '" + key + "' of file '" + path_ + "' is reserved");
  }
  silence_hdf5_error_printing();
  if (!write_scalar_attribute(file_.get(), key, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value)) {
    fail("write attribute '" + key + "' of", "/");
  }
}

void TrajectoryWriter::set_root_attribute(const std::string& key, long value) {
  require_open("set a root attribute of");
  if (key == kFormatAttribute) {
    throw std::invalid_argument("TrajectoryWriter: root attribute '" + key + "' of file '" + path_ + "' is reserved");
  }
  silence_hdf5_error_printing();
  if (!write_scalar_attribute(file_.get(), key, H5T_STD_I64LE, H5T_NATIVE_LONG, &value)) {
    fail("write attribute '" + key + "' of", "/");
  }
}

void TrajectoryWriter::write_string_attribute(hid_t object, const std::string& object_name, const std::string& key,
                                              const std::string& value) {
  silence_hdf5_error_printing();
  DatatypeHandle type = make_vlen_string_type();
  const char* data = value.c_str();
  if (!type.valid() || !write_scalar_attribute(object, key, type.get(), type.get(), &data)) {
    fail("write attribute '" + key + "' of", object_name);
  }
}

void TrajectoryWriter::write_string_array_attribute(hid_t object, const std::string& object_name,
                                                    const std::string& key, const std::vector<std::string>& values) {
  silence_hdf5_error_printing();
  DatatypeHandle type = make_vlen_string_type();
  const hsize_t n = values.size();
  // An empty list is an attribute with a null dataspace (no elements).
  DataspaceHandle space(n > 0 ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL));
  std::vector<const char*> data;
  for (const std::string& value : values) data.push_back(value.c_str());
  const htri_t exists = H5Aexists(object, key.c_str());
  bool ok = type.valid() && space.valid() && exists >= 0 && !(exists > 0 && H5Adelete(object, key.c_str()) < 0);
  if (ok) {
    AttributeHandle attribute(H5Acreate2(object, key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ok = attribute.valid() && (n == 0 || H5Awrite(attribute.get(), type.get(), data.data()) >= 0);
  }
  if (!ok) fail("write attribute '" + key + "' of", object_name);
}

void TrajectoryWriter::flush() {
  require_open("flush");
  write_block();
  silence_hdf5_error_printing();
  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) fail("flush", "/");
}

void TrajectoryWriter::close() {
  if (closed_) return;
  // Closed from here on even if the final writes fail: the destructor must not
  // retry them, and the handles still close through RAII.
  closed_ = true;
  write_block();
  silence_hdf5_error_printing();
  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) fail("flush", "/");
  // Objects first, the file last: H5Fclose reports the final write of metadata.
  signal_datasets_.clear();
  event_name_dataset_.close();
  event_time_dataset_.close();
  event_state_dataset_.close();
  trajectory_group_.close();
  events_group_.close();
  if (file_.close() < 0) {
    const std::string reason = hdf5_error_reason();
    throw std::runtime_error("cannot close HDF5 file '" + path_ + "'" + (reason.empty() ? "" : ": " + reason));
  }
}

void TrajectoryWriter::require_open(const char* operation) const {
  if (closed_) {
    throw std::runtime_error(std::string("TrajectoryWriter: cannot ") + operation + " file '" + path_ +
                             "': it is already closed");
  }
}

void TrajectoryWriter::fail(const std::string& operation, const std::string& object) const {
  const std::string reason = hdf5_error_reason();
  throw std::runtime_error("HDF5 file '" + path_ + "': cannot " + operation + " '" + object + "'" +
                           (reason.empty() ? "" : ": " + reason));
}

}  // namespace rlvsim
