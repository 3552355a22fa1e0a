#include "sim/campaign/campaign_file.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "io/campaign_reader.h"
#include "io/hdf5_writer.h"
#include "rlvsim/version.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DatatypeHandle vl_string_type() {
  DatatypeHandle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

/// The first JSON pointer at which two documents differ, with both values.
std::string first_difference(const nlohmann::json& file, const nlohmann::json& now) {
  const nlohmann::json patch = nlohmann::json::diff(file, now);
  if (patch.empty()) return "";
  const nlohmann::json& op = patch.front();
  const std::string path = op.value("path", "");
  const nlohmann::json::json_pointer pointer(path);
  const auto shown = [&](const nlohmann::json& doc) {
    if (!doc.contains(pointer)) return std::string("absent");
    std::string s = doc.at(pointer).dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  };
  return fmt::format("{} (file: {}, now: {})", path.empty() ? "/" : path, shown(file), shown(now));
}

}  // namespace

CampaignFile::CampaignFile(std::string path, const Campaign& campaign, std::size_t runs)
    : path_(std::move(path)), outputs_(campaign.outputs), parameters_(campaign.spec.parameters.size()), runs_(runs) {}

CampaignFile::~CampaignFile() {
  if (file_.valid()) {
    H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
    file_.close();
  }
}

void CampaignFile::fail(const std::string& operation, const std::string& object) const {
  const std::string reason = hdf5_error_reason();
  throw std::runtime_error(fmt::format("campaign file '{}': cannot {} ({}){}{}", path_, operation, object,
                                       reason.empty() ? "" : ": " + reason, hdf5_lock_hint(reason)));
}

void CampaignFile::string_attribute(hid_t object, const std::string& object_name, const std::string& key,
                                    const std::vector<std::string>& values, bool scalar) {
  if (H5Aexists(object, key.c_str()) > 0) H5Adelete(object, key.c_str());
  DatatypeHandle type = vl_string_type();
  const hsize_t n = values.size();
  DataspaceHandle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
  AttributeHandle a(H5Acreate2(object, key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (!a.valid() || H5Awrite(a.get(), type.get(), p.data()) < 0) fail("write attribute " + key, object_name);
}

namespace {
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

CampaignFile CampaignFile::create(const std::string& path, const Campaign& c, std::size_t n,
                                  const nlohmann::json& limits) {
  silence_hdf5_error_printing();
  CampaignFile f(path, c, n);
  f.file_ = FileHandle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!f.file_.valid()) f.fail("create the file", path);
  const hid_t root = f.file_.get();
  f.string_attribute(root, "/", TrajectoryWriter::kFormatAttribute, {kCampaignFormatValue}, true);
  f.string_attribute(root, "/", "campaign", {c.spec.source.dump(2)}, true);
  f.string_attribute(root, "/", "config", {c.config.dump(2)}, true);
  f.string_attribute(root, "/", "rlvsim_version", {kGitDescribe}, true);
  std::string integrator = "unknown", dynamics = "unknown";
  try {
    const SimConfig nominal = parse_config(c.config, c.base_directory);
    integrator = to_string(nominal.solver.kind);
    dynamics = nominal.dynamics == Dynamics::kPointMass ? "point_mass" : "six_dof";
  } catch (const std::exception&) {
    // the rows say why the runs failed
  }
  f.string_attribute(root, "/", "integrator", {integrator}, true);
  f.string_attribute(root, "/", "dynamics", {dynamics}, true);
  f.string_attribute(root, "/", "solver", {c.config.contains("solver") ? c.config.at("solver").dump() : "{}"}, true);
  f.string_attribute(root, "/", "limits", {limits.is_null() ? "[]" : limits.dump()}, true);
  f.string_attribute(root, "/", "campaign_status", {"running"}, true);
  try {
    number_attribute(root, "base_seed", c.spec.base_seed, H5T_NATIVE_UINT64);
    number_attribute(root, "runs", static_cast<long>(n), H5T_NATIVE_LONG);
    number_attribute(root, "threads", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "ranks", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "sessions", 0L, H5T_NATIVE_LONG);
    number_attribute(root, "wall_time_s", 0.0, H5T_NATIVE_DOUBLE);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("campaign file '" + path + "': " + e.what());
  }

  // Datasets listed in creation order (CampaignReader::run_datasets): the outputs in Campaign::outputs order.
  PropertyListHandle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  GroupHandle runs(H5Gcreate2(root, "runs", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!runs.valid()) f.fail("create group", "/runs");
  const std::size_t p = c.spec.parameters.size();
  const auto dataset = [&](const std::string& name, hid_t type, const void* data, hsize_t columns) {
    const hsize_t dims[2] = {n, columns};
    DataspaceHandle space(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr));
    // Contiguous and allocated at once: rows are overwritten in place, the file never grows.
    PropertyListHandle dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY);
    DatasetHandle d(H5Dcreate2(runs.get(), name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
    if (!d.valid()) f.fail("create dataset", "/runs/" + name);
    if (n > 0 && H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      f.fail("write dataset", "/runs/" + name);
    }
    return d;
  };
  std::vector<long> index(n);
  std::vector<std::uint64_t> seed(n);
  std::vector<double> inputs(n * p), nan(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    index[k] = static_cast<long>(k);
    seed[k] = run_seed(c.spec.base_seed, k);
    const std::vector<double> s = sample_run(c.spec, k);
    for (std::size_t i = 0; i < p; ++i) inputs[k * p + i] = s[i];
  }
  dataset("index", H5T_NATIVE_LONG, index.data(), 0);
  dataset("seed", H5T_NATIVE_UINT64, seed.data(), 0);
  {
    DatasetHandle d = dataset("inputs", H5T_NATIVE_DOUBLE, inputs.data(), p);
    std::vector<std::string> paths, modes, distributions;
    for (const auto& q : c.spec.parameters) {
      paths.push_back(q.path);
      modes.push_back(to_string(q.mode));
      distributions.push_back(to_string(q.distribution));
    }
    f.string_attribute(d.get(), "/runs/inputs", "paths", paths, false);
    f.string_attribute(d.get(), "/runs/inputs", "modes", modes, false);
    f.string_attribute(d.get(), "/runs/inputs", "distributions", distributions, false);
  }
  {
    DatatypeHandle type = vl_string_type();
    std::vector<const char*> not_run(n, "not run"), empty(n, "");
    dataset("status", type.get(), not_run.data(), 0);
    dataset("error", type.get(), empty.data(), 0);
  }
  for (const CampaignOutputSpec& o : c.outputs) {
    DatasetHandle d = dataset(o.name, H5T_NATIVE_DOUBLE, nan.data(), 0);
    f.string_attribute(d.get(), "/runs/" + o.name, "units", {o.units}, true);
    f.string_attribute(d.get(), "/runs/" + o.name, "description", {o.description}, true);
  }
  {
    std::vector<double> zero(n, 0.0);
    DatasetHandle d = dataset("wall_time_s", H5T_NATIVE_DOUBLE, zero.data(), 0);
    f.string_attribute(d.get(), "/runs/wall_time_s", "units", {"s"}, true);
  }
  runs.close();
  f.flush();
  return f;
}

CampaignFile CampaignFile::open_for_resume(const std::string& path, const Campaign& c, std::size_t n,
                                           const nlohmann::json& limits) {
  silence_hdf5_error_printing();
  const std::string what = "cannot resume '" + path + "': ";
  if (!std::filesystem::exists(path)) throw CampaignMismatch(what + "no such file (run without --resume to start it)");
  {
    std::optional<CampaignReader> opened;
    try {
      opened.emplace(path);  // says why: not HDF5, not a campaign, locked by a running campaign
    } catch (const std::exception& e) {
      throw CampaignMismatch(what + e.what());
    }
    const CampaignReader& r = *opened;
    const auto differs = [&](const std::string& key, const nlohmann::json& now, const std::string& label) {
      const auto text = r.attribute_string(key);
      if (!text) throw CampaignMismatch(what + "the file has no " + key + " attribute");
      nlohmann::json in_file;
      try {
        in_file = nlohmann::json::parse(*text);
      } catch (const std::exception& e) {
        throw CampaignMismatch(what + "its " + key + " attribute is not JSON: " + e.what());
      }
      const std::string d = first_difference(in_file, now);
      if (!d.empty()) {
        throw CampaignMismatch(what + "its " + label + " differs from this campaign's, first at " + d +
                               "; give the same config, --dispersion and --dynamics as the run that wrote it");
      }
    };
    differs("config", c.config, "mission config");
    differs("campaign", c.spec.source, "dispersion spec");
    const auto seed = r.attribute_double("base_seed");
    std::uint64_t file_seed = 0;
    {
      AttributeHandle a(H5Aopen(r.file(), "base_seed", H5P_DEFAULT));
      if (!seed || !a.valid() || H5Aread(a.get(), H5T_NATIVE_UINT64, &file_seed) < 0) {
        throw CampaignMismatch(what + "the file has no base_seed attribute");
      }
    }
    if (file_seed != c.spec.base_seed) {
      throw CampaignMismatch(fmt::format("{}its base seed is {}, this campaign's is {}", what, file_seed,
                                         c.spec.base_seed));
    }
    if (r.runs() != n) {
      throw CampaignMismatch(fmt::format("{}it has {} runs, this campaign {} (-n must be the same)", what, r.runs(), n));
    }
    const std::vector<std::string> names = r.run_datasets();
    for (const CampaignOutputSpec& o : c.outputs) {
      if (std::find(names.begin(), names.end(), o.name) == names.end()) {
        throw CampaignMismatch(what + "it has no output " + o.name + " (written by another rlvsim version?)");
      }
    }
    if (r.doubles("inputs").size() != n * c.spec.parameters.size()) {
      throw CampaignMismatch(what + "its /runs/inputs does not have one column per dispersed parameter");
    }
  }
  CampaignFile f(path, c, n);
  f.file_ = FileHandle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (!f.file_.valid()) f.fail("open for writing", path);
  const hid_t root = f.file_.get();
  if (const auto v = campaign_h5::read_string_attribute(root, "rlvsim_version", path); v && *v != kGitDescribe) {
    f.string_attribute(root, "/", "rlvsim_version_resumed", {kGitDescribe}, true);
  }
  if (!limits.is_null()) f.string_attribute(root, "/", "limits", {limits.dump()}, true);
  f.string_attribute(root, "/", "campaign_status", {"running"}, true);
  f.flush();
  return f;
}

std::vector<CampaignRow> CampaignFile::read_rows() const {
  const hid_t root = file_.get();
  const std::vector<std::uint64_t> index = campaign_h5::read_uint64(root, "/runs/index", path_);
  const std::vector<std::uint64_t> seed = campaign_h5::read_uint64(root, "/runs/seed", path_);
  const std::vector<double> inputs = campaign_h5::read_doubles(root, "/runs/inputs", path_);
  const std::vector<std::string> status = campaign_h5::read_strings(root, "/runs/status", path_);
  const std::vector<std::string> error = campaign_h5::read_strings(root, "/runs/error", path_);
  const std::vector<double> wall = campaign_h5::read_doubles(root, "/runs/wall_time_s", path_);
  std::vector<std::vector<double>> outputs;
  for (const CampaignOutputSpec& o : outputs_) outputs.push_back(campaign_h5::read_doubles(root, "/runs/" + o.name, path_));
  const std::size_t n = index.size(), p = parameters_;
  std::vector<CampaignRow> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    CampaignRow& r = rows[k];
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

void CampaignFile::write_element(const std::string& dataset, hid_t type, std::size_t index, const void* value,
                                 std::size_t columns) {
  DatasetHandle d(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail("open dataset", dataset);
  DataspaceHandle file_space(H5Dget_space(d.get()));
  const hsize_t start[2] = {index, 0}, count[2] = {1, columns};
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
    fail("select row", dataset);
  }
  DataspaceHandle memory(H5Screate_simple(rank, count, nullptr));
  if (H5Dwrite(d.get(), type, memory.get(), file_space.get(), H5P_DEFAULT, value) < 0) fail("write row", dataset);
}

void CampaignFile::write_row(const CampaignRow& row) {
  if (row.index >= runs_) {
    throw std::invalid_argument(fmt::format("campaign file '{}': row {} of a campaign of {} runs", path_, row.index, runs_));
  }
  const std::size_t k = row.index;
  if (parameters_ > 0) {
    std::vector<double> inputs(parameters_, kNaN);
    for (std::size_t i = 0; i < parameters_ && i < row.inputs.size(); ++i) inputs[i] = row.inputs[i];
    write_element("/runs/inputs", H5T_NATIVE_DOUBLE, k, inputs.data(), parameters_);
  }
  DatatypeHandle type = vl_string_type();
  const char* status = row.status.c_str();
  const char* error = row.error.c_str();
  write_element("/runs/status", type.get(), k, &status);
  write_element("/runs/error", type.get(), k, &error);
  for (std::size_t j = 0; j < outputs_.size(); ++j) {
    const double v = j < row.outputs.size() ? row.outputs[j] : kNaN;
    write_element("/runs/" + outputs_[j].name, H5T_NATIVE_DOUBLE, k, &v);
  }
  write_element("/runs/wall_time_s", H5T_NATIVE_DOUBLE, k, &row.wall_time_s);
  flush();
}

bool CampaignFile::has_trajectory(const std::string& name) const {
  if (H5Lexists(file_.get(), "/trajectories", H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_.get(), ("/trajectories/" + name).c_str(), H5P_DEFAULT) > 0;
}

void CampaignFile::write_trajectory(const std::string& name, const RecordedTrajectory& t, const CampaignRow& row) {
  const std::string tmp = path_ + ".keep-" + name + ".tmp.h5";
  {
    TrajectoryWriter w(tmp, t.signals);
    w.set_root_attribute("config", t.config.dump(2));
    w.set_root_attribute("rlvsim_version", std::string(kGitDescribe));
    w.set_root_attribute("integrator", t.integrator);
    w.set_root_attribute("dynamics", t.dynamics);
    w.set_root_attribute("status", row.status == "failed" ? "failed: " + row.error : row.status);
    w.set_root_attribute("campaign_index", name == "nominal" ? -1L : static_cast<long>(row.index));
    w.set_root_attribute("seed", std::to_string(row.seed));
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
    if (!source.valid()) fail("open the kept run's file", tmp);
    PropertyListHandle lcpl(H5Pcreate(H5P_LINK_CREATE));
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    if (has_trajectory(name)) H5Ldelete(file_.get(), ("/trajectories/" + name).c_str(), H5P_DEFAULT);
    if (H5Ocopy(source.get(), "/", file_.get(), ("trajectories/" + name).c_str(), H5P_DEFAULT, lcpl.get()) < 0) {
      fail("copy the kept run in", "/trajectories/" + name);
    }
  }
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
  flush();
}

void CampaignFile::end_session(const CampaignSessionEnd& end) {
  const hid_t root = file_.get();
  const double before = campaign_h5::read_number_attribute(root, "wall_time_s", path_).value_or(0.0);
  const double sessions = campaign_h5::read_number_attribute(root, "sessions", path_).value_or(0.0);
  string_attribute(root, "/", "campaign_status", {end.status}, true);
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

void CampaignFile::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("flush", path_);
}

void CampaignFile::close() {
  if (!file_.valid()) return;
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0 || file_.close() < 0) fail("close", path_);
}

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
  GroupHandle source(H5Gopen2(r.file(), ("/trajectories/" + name).c_str(), H5P_DEFAULT));
  for (const std::string& child : campaign_h5::child_names(source.get())) {
    if (H5Ocopy(source.get(), child.c_str(), out.get(), child.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) {
      throw std::runtime_error("cannot copy /trajectories/" + name + "/" + child + " into '" + out_path +
                               "': " + hdf5_error_reason());
    }
  }
  const int count = H5Aget_num_attrs(source.get());
  for (int i = 0; i < count; ++i) {
    AttributeHandle a(H5Aopen_by_idx(source.get(), ".", H5_INDEX_NAME, H5_ITER_INC, static_cast<hsize_t>(i),
                                     H5P_DEFAULT, H5P_DEFAULT));
    DatatypeHandle type(H5Aget_type(a.get()));
    DataspaceHandle space(H5Aget_space(a.get()));
    const ssize_t length = H5Aget_name(a.get(), 0, nullptr);
    std::string key(static_cast<std::size_t>(length), '\0');
    H5Aget_name(a.get(), static_cast<std::size_t>(length) + 1, key.data());
    const std::size_t bytes = H5Tget_size(type.get()) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<char> buffer(bytes);
    AttributeHandle copy(H5Acreate2(out.get(), key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (H5Aread(a.get(), type.get(), buffer.data()) < 0 || H5Awrite(copy.get(), type.get(), buffer.data()) < 0) {
      throw std::runtime_error("cannot copy attribute " + key + " into '" + out_path + "': " + hdf5_error_reason());
    }
    if (H5Tis_variable_str(type.get()) > 0) H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buffer.data());
  }
  if (out.close() < 0) throw std::runtime_error("cannot close '" + out_path + "': " + hdf5_error_reason());
}

void write_campaign_file(const std::string& path, const Campaign& c, const CampaignResult& result,
                         const nlohmann::json& limits) {
  CampaignFile f = CampaignFile::create(path, c, result.rows.size(), limits);
  for (const CampaignRow& r : result.rows) f.write_row(r);
  f.end_session({result.interrupted ? "interrupted" : "complete", result.threads, 1, result.wall_time_s});
  f.close();
}

}  // namespace rlvsim
