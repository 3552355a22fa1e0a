#include "io/campaign_file_writer.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "io/campaign_h5.h"
#include "io/campaign_reader.h"
#include "io/hdf5_writer.h"
#include "rlvsim/version.h"

namespace rlvsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DatatypeHandle vl_string_type() {
  DatatypeHandle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

[[noreturn]] void fail(const std::string& path, const std::string& operation, const std::string& object) {
  const std::string reason = hdf5_error_reason();
  throw std::runtime_error(fmt::format("campaign file '{}': cannot {} ({}){}{}", path, operation, object,
                                       reason.empty() ? "" : ": " + reason, hdf5_lock_hint(reason)));
}

/// A string attribute (scalar, or a 1-D array of values), replacing one of that key.
void string_attribute(const std::string& path, hid_t object, const std::string& object_name, const std::string& key,
                      const std::vector<std::string>& values, bool scalar) {
  if (H5Aexists(object, key.c_str()) > 0) H5Adelete(object, key.c_str());
  DatatypeHandle type = vl_string_type();
  const hsize_t n = values.size();
  DataspaceHandle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
  AttributeHandle a(H5Acreate2(object, key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (!a.valid() || H5Awrite(a.get(), type.get(), p.data()) < 0) fail(path, "write attribute " + key, object_name);
}

template <typename T>
void number_attribute(hid_t object, const std::string& key, T value, hid_t type) {
  if (H5Aexists(object, key.c_str()) > 0) H5Adelete(object, key.c_str());
  DataspaceHandle space(H5Screate(H5S_SCALAR));
  AttributeHandle a(H5Acreate2(object, key.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a.get(), type, &value) < 0) {
    throw std::runtime_error("cannot write attribute " + key + ": " + hdf5_error_reason());
  }
}

}  // namespace

struct CampaignFileWriter::File {
  FileHandle handle;
  hid_t get() const { return handle.get(); }
};

CampaignFileWriter::CampaignFileWriter(std::string path, std::vector<CampaignFileColumn> outputs,
                                       std::size_t parameters, std::size_t runs)
    : path_(std::move(path)),
      outputs_(std::move(outputs)),
      parameters_(parameters),
      runs_(runs),
      file_(std::make_unique<File>()) {}

CampaignFileWriter::CampaignFileWriter(CampaignFileWriter&&) noexcept = default;
CampaignFileWriter& CampaignFileWriter::operator=(CampaignFileWriter&&) noexcept = default;

CampaignFileWriter::~CampaignFileWriter() {
  if (file_ && file_->handle.valid()) {
    H5Fflush(file_->get(), H5F_SCOPE_GLOBAL);
    file_->handle.close();
  }
}

CampaignFileWriter CampaignFileWriter::create(const std::string& path, const CampaignFileLayout& layout) {
  silence_hdf5_error_printing();
  CampaignFileWriter f(path, layout.outputs, layout.parameter_paths.size(), layout.runs);
  f.file_->handle = FileHandle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!f.file_->handle.valid()) fail(path, "create the file", path);
  f.write_root_attributes(layout);
  f.write_run_datasets(layout);
  f.flush();
  return f;
}

void CampaignFileWriter::write_root_attributes(const CampaignFileLayout& layout) {
  const hid_t root = file_->get();
  const auto text = [&](const std::string& key, const std::string& value) {
    string_attribute(path_, root, "/", key, {value}, true);
  };
  text(TrajectoryWriter::kFormatAttribute, kCampaignFormatValue);
  text("campaign", layout.campaign_json);
  text("config", layout.config_json);
  text("rlvsim_version", kGitDescribe);
  text("integrator", layout.integrator);
  text("dynamics", layout.dynamics);
  text("solver", layout.solver_json);
  text("limits", layout.limits_json);
  text("campaign_status", "running");
  try {
    number_attribute(root, "base_seed", layout.base_seed, H5T_NATIVE_UINT64);
    number_attribute(root, "runs", static_cast<long>(layout.runs), H5T_NATIVE_LONG);
    number_attribute(root, "threads", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "ranks", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "sessions", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "wall_time_s", 0.0, H5T_NATIVE_DOUBLE);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("campaign file '" + path_ + "': " + e.what());
  }
}

void CampaignFileWriter::write_run_datasets(const CampaignFileLayout& layout) {
  // Datasets listed in creation order (CampaignReader::run_datasets): the outputs in layout order.
  PropertyListHandle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  GroupHandle runs(H5Gcreate2(file_->get(), "runs", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!runs.valid()) fail(path_, "create group", "/runs");
  const hsize_t n = layout.runs;
  const auto dataset = [&](const std::string& name, hid_t type, const void* data, hsize_t columns) {
    const hsize_t dims[2] = {n, columns};
    DataspaceHandle space(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr));
    // Contiguous and allocated at once: rows are overwritten in place, the file never grows.
    PropertyListHandle dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY);
    DatasetHandle d(H5Dcreate2(runs.get(), name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
    if (!d.valid()) fail(path_, "create dataset", "/runs/" + name);
    if (n > 0 && H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      fail(path_, "write dataset", "/runs/" + name);
    }
    return d;
  };
  const auto strings = [&](const DatasetHandle& d, const std::string& object, const std::string& key,
                           const std::vector<std::string>& values, bool scalar) {
    string_attribute(path_, d.get(), object, key, values, scalar);
  };
  std::vector<long> index(layout.runs);
  for (std::size_t k = 0; k < layout.runs; ++k) index[k] = static_cast<long>(k);
  dataset("index", H5T_NATIVE_LONG, index.data(), 0);
  dataset("seed", H5T_NATIVE_UINT64, layout.seeds.data(), 0);
  {
    const DatasetHandle d = dataset("inputs", H5T_NATIVE_DOUBLE, layout.inputs.data(), parameters_);
    strings(d, "/runs/inputs", "paths", layout.parameter_paths, false);
    strings(d, "/runs/inputs", "modes", layout.parameter_modes, false);
    strings(d, "/runs/inputs", "distributions", layout.parameter_distributions, false);
  }
  {
    DatatypeHandle type = vl_string_type();
    std::vector<const char*> not_run(layout.runs, "not run"), empty(layout.runs, "");
    dataset("status", type.get(), not_run.data(), 0);
    dataset("error", type.get(), empty.data(), 0);
  }
  const std::vector<double> nan(layout.runs, kNaN);
  for (const CampaignFileColumn& o : layout.outputs) {
    const DatasetHandle d = dataset(o.name, H5T_NATIVE_DOUBLE, nan.data(), 0);
    strings(d, "/runs/" + o.name, "units", {o.units}, true);
    strings(d, "/runs/" + o.name, "description", {o.description}, true);
  }
  const std::vector<double> zero(layout.runs, 0.0);
  const DatasetHandle wall = dataset("wall_time_s", H5T_NATIVE_DOUBLE, zero.data(), 0);
  strings(wall, "/runs/wall_time_s", "units", {"s"}, true);
}

CampaignFileWriter CampaignFileWriter::resume(const std::string& path, std::vector<CampaignFileColumn> outputs,
                                              std::size_t parameters, std::size_t runs,
                                              const std::optional<std::string>& limits_json) {
  silence_hdf5_error_printing();
  CampaignFileWriter f(path, std::move(outputs), parameters, runs);
  f.file_->handle = FileHandle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (!f.file_->handle.valid()) fail(path, "open for writing", path);
  const hid_t root = f.file_->get();
  if (const auto v = campaign_h5::read_string_attribute(root, "rlvsim_version", path); v && *v != kGitDescribe) {
    string_attribute(path, root, "/", "rlvsim_version_resumed", {kGitDescribe}, true);
  }
  if (limits_json) string_attribute(path, root, "/", "limits", {*limits_json}, true);
  string_attribute(path, root, "/", "campaign_status", {"running"}, true);
  f.flush();
  return f;
}

std::vector<CampaignFileRow> CampaignFileWriter::read_rows() const {
  const hid_t root = file_->get();
  const std::vector<std::uint64_t> index = campaign_h5::read_uint64(root, "/runs/index", path_);
  const std::vector<std::uint64_t> seed = campaign_h5::read_uint64(root, "/runs/seed", path_);
  const std::vector<double> inputs = campaign_h5::read_doubles(root, "/runs/inputs", path_);
  const std::vector<std::string> status = campaign_h5::read_strings(root, "/runs/status", path_);
  const std::vector<std::string> error = campaign_h5::read_strings(root, "/runs/error", path_);
  const std::vector<double> wall = campaign_h5::read_doubles(root, "/runs/wall_time_s", path_);
  std::vector<std::vector<double>> outputs;
  for (const CampaignFileColumn& o : outputs_) outputs.push_back(campaign_h5::read_doubles(root, "/runs/" + o.name, path_));
  const std::size_t n = index.size(), p = parameters_;
  std::vector<CampaignFileRow> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    CampaignFileRow& r = rows[k];
    r.index = static_cast<std::size_t>(index[k]);
    r.seed = seed[k];
    r.inputs.assign(inputs.begin() + static_cast<std::ptrdiff_t>(k * p),
                    inputs.begin() + static_cast<std::ptrdiff_t>((k + 1) * p));
    r.status = status[k];
    r.error = error[k];
    r.wall_time_s = wall[k];
    for (const auto& column : outputs) r.outputs.push_back(column[k]);
  }
  return rows;
}

namespace {
/// Overwrites row `index` (`columns` values) of a dataset of the file.
void write_element(const std::string& path, hid_t file, const std::string& dataset, hid_t type, std::size_t index,
                   const void* value, std::size_t columns = 1) {
  DatasetHandle d(H5Dopen2(file, dataset.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(path, "open dataset", dataset);
  DataspaceHandle file_space(H5Dget_space(d.get()));
  const hsize_t start[2] = {index, 0}, count[2] = {1, columns};
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
    fail(path, "select row", dataset);
  }
  DataspaceHandle memory(H5Screate_simple(rank, count, nullptr));
  if (H5Dwrite(d.get(), type, memory.get(), file_space.get(), H5P_DEFAULT, value) < 0) fail(path, "write row", dataset);
}
}  // namespace

void CampaignFileWriter::write_row(const CampaignFileRow& row) {
  if (row.index >= runs_) {
    throw std::invalid_argument(fmt::format("campaign file '{}': row {} of a campaign of {} runs", path_, row.index, runs_));
  }
  const std::size_t k = row.index;
  const hid_t file = file_->get();
  if (parameters_ > 0) {
    std::vector<double> inputs(parameters_, kNaN);
    for (std::size_t i = 0; i < parameters_ && i < row.inputs.size(); ++i) inputs[i] = row.inputs[i];
    write_element(path_, file, "/runs/inputs", H5T_NATIVE_DOUBLE, k, inputs.data(), parameters_);
  }
  DatatypeHandle type = vl_string_type();
  const char* status = row.status.c_str();
  const char* error = row.error.c_str();
  write_element(path_, file, "/runs/status", type.get(), k, &status);
  write_element(path_, file, "/runs/error", type.get(), k, &error);
  for (std::size_t j = 0; j < outputs_.size(); ++j) {
    const double v = j < row.outputs.size() ? row.outputs[j] : kNaN;
    write_element(path_, file, "/runs/" + outputs_[j].name, H5T_NATIVE_DOUBLE, k, &v);
  }
  write_element(path_, file, "/runs/wall_time_s", H5T_NATIVE_DOUBLE, k, &row.wall_time_s);
  flush();
}

bool CampaignFileWriter::has_trajectory(const std::string& name) const {
  if (H5Lexists(file_->get(), "/trajectories", H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_->get(), ("/trajectories/" + name).c_str(), H5P_DEFAULT) > 0;
}

void CampaignFileWriter::write_trajectory(const std::string& name, const RecordedTrajectory& t,
                                          const KeptRunAttributes& attributes) {
  const std::string tmp = path_ + ".keep-" + name + ".tmp.h5";
  {
    TrajectoryWriter w(tmp, t.signals);
    w.set_root_attribute("config", t.config.dump(2));
    w.set_root_attribute("rlvsim_version", std::string(kGitDescribe));
    w.set_root_attribute("integrator", t.integrator);
    w.set_root_attribute("dynamics", t.dynamics);
    w.set_root_attribute("status", attributes.status);
    w.set_root_attribute("campaign_index", attributes.campaign_index);
    w.set_root_attribute("seed", std::to_string(attributes.seed));
    w.set_event_state_layout(t.state_names, t.state_units);
    std::size_t width = 0;
    for (const auto& s : t.signals) width += s.columns;
    for (std::size_t r = 0; r < t.row_count; ++r) {
      w.append_row(std::span<const double>(t.rows.data() + r * width, width));
    }
    for (const auto& e : t.events) w.append_event(e.name, e.time, e.state);
    w.close();
  }
  silence_hdf5_error_printing();
  {
    FileHandle source(H5Fopen(tmp.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!source.valid()) fail(path_, "open the kept run's file", tmp);
    PropertyListHandle lcpl(H5Pcreate(H5P_LINK_CREATE));
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    if (has_trajectory(name)) H5Ldelete(file_->get(), ("/trajectories/" + name).c_str(), H5P_DEFAULT);
    if (H5Ocopy(source.get(), "/", file_->get(), ("trajectories/" + name).c_str(), H5P_DEFAULT, lcpl.get()) < 0) {
      fail(path_, "copy the kept run in", "/trajectories/" + name);
    }
  }
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
  flush();
}

void CampaignFileWriter::end_session(const CampaignSessionEnd& end) {
  const hid_t root = file_->get();
  const double before = campaign_h5::read_number_attribute(root, "wall_time_s", path_).value_or(0.0);
  const double sessions = campaign_h5::read_number_attribute(root, "sessions", path_).value_or(0.0);
  string_attribute(path_, root, "/", "campaign_status", {end.status}, true);
  try {
    number_attribute(root, "threads", static_cast<long>(end.threads), H5T_NATIVE_LONG);
    number_attribute(root, "ranks", static_cast<long>(end.ranks), H5T_NATIVE_LONG);
    number_attribute(root, "sessions", static_cast<long>(sessions) + 1, H5T_NATIVE_LONG);
    number_attribute(root, "wall_time_s", before + end.wall_time_s, H5T_NATIVE_DOUBLE);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("campaign file '" + path_ + "': " + e.what());
  }
  flush();
}

void CampaignFileWriter::flush() {
  if (H5Fflush(file_->get(), H5F_SCOPE_GLOBAL) < 0) fail(path_, "flush", path_);
}

void CampaignFileWriter::close() {
  if (!file_ || !file_->handle.valid()) return;
  if (H5Fflush(file_->get(), H5F_SCOPE_GLOBAL) < 0 || file_->handle.close() < 0) fail(path_, "close", path_);
}

namespace {
/// Copies every attribute of `source` onto `out` (a file's root), byte for byte.
void copy_attributes(hid_t source, hid_t out, const std::string& out_path) {
  const int count = H5Aget_num_attrs(source);
  for (int i = 0; i < count; ++i) {
    AttributeHandle a(H5Aopen_by_idx(source, ".", H5_INDEX_NAME, H5_ITER_INC, static_cast<hsize_t>(i), H5P_DEFAULT,
                                     H5P_DEFAULT));
    DatatypeHandle type(H5Aget_type(a.get()));
    DataspaceHandle space(H5Aget_space(a.get()));
    const ssize_t length = H5Aget_name(a.get(), 0, nullptr);
    std::string key(static_cast<std::size_t>(length), '\0');
    H5Aget_name(a.get(), static_cast<std::size_t>(length) + 1, key.data());
    const std::size_t bytes = H5Tget_size(type.get()) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<char> buffer(bytes);
    AttributeHandle copy(H5Acreate2(out, key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (H5Aread(a.get(), type.get(), buffer.data()) < 0 || H5Awrite(copy.get(), type.get(), buffer.data()) < 0) {
      throw std::runtime_error("cannot copy attribute " + key + " into '" + out_path + "': " + hdf5_error_reason());
    }
    if (H5Tis_variable_str(type.get()) > 0) H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buffer.data());
  }
}
}  // namespace

void extract_kept_trajectory(const std::string& campaign_path, const std::string& name, const std::string& out_path) {
  silence_hdf5_error_printing();
  const CampaignReader r(campaign_path);
  const std::vector<std::string> kept = r.trajectories();
  if (std::find(kept.begin(), kept.end(), name) == kept.end()) {
    std::string list;
    for (const auto& k : kept) list += (list.empty() ? "" : ", ") + k;
    throw std::runtime_error("campaign file '" + campaign_path + "' keeps no trajectory '" + name + "' (it keeps: " +
                             (list.empty() ? "none; run with --keep N" : list) + ")");
  }
  FileHandle out(H5Fcreate(out_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!out.valid()) throw std::runtime_error("cannot create '" + out_path + "': " + hdf5_error_reason());
  GroupHandle source(H5Gopen2(r.file_->get(), ("/trajectories/" + name).c_str(), H5P_DEFAULT));
  for (const std::string& child : campaign_h5::child_names(source.get())) {
    if (H5Ocopy(source.get(), child.c_str(), out.get(), child.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) {
      throw std::runtime_error("cannot copy /trajectories/" + name + "/" + child + " into '" + out_path +
                               "': " + hdf5_error_reason());
    }
  }
  copy_attributes(source.get(), out.get(), out_path);
  if (out.close() < 0) throw std::runtime_error("cannot close '" + out_path + "': " + hdf5_error_reason());
}

}  // namespace rlvsim
