#include "io/campaign_reader.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "io/campaign_h5.h"

namespace rlvsim {

namespace campaign_h5 {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  const std::string reason = hdf5_error_reason();
  throw std::runtime_error(
      fmt::format("campaign file '{}': cannot {}{}", file, what, reason.empty() ? "" : ": " + reason));
}

DatatypeHandle vl_string_type() {
  DatatypeHandle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

/// Reads n variable-length strings with `read(memory_type, buffer)`.
template <typename Read>
std::vector<std::string> read_vl(hid_t space, std::size_t n, Read read, const std::string& file,
                                 const std::string& what) {
  DatatypeHandle type = vl_string_type();
  std::vector<char*> p(n, nullptr);
  if (n > 0 && read(type.get(), p.data()) < 0) fail(file, "read " + what);
  std::vector<std::string> out;
  out.reserve(n);
  for (char* c : p) out.emplace_back(c != nullptr ? c : "");
  if (n > 0) H5Dvlen_reclaim(type.get(), space, H5P_DEFAULT, p.data());
  return out;
}

}  // namespace

std::optional<std::string> read_string_attribute(hid_t object, const std::string& key, const std::string& file) {
  const auto v = [&]() -> std::optional<std::vector<std::string>> {
    const htri_t exists = H5Aexists(object, key.c_str());
    if (exists < 0) fail(file, "look up attribute " + key);
    if (exists == 0) return std::nullopt;
    return read_string_array_attribute(object, key, file);
  }();
  if (!v) return std::nullopt;
  if (v->size() != 1) throw std::runtime_error("campaign file '" + file + "': attribute " + key + " is not one string");
  return v->front();
}

std::optional<double> read_number_attribute(hid_t object, const std::string& key, const std::string& file) {
  const htri_t exists = H5Aexists(object, key.c_str());
  if (exists < 0) fail(file, "look up attribute " + key);
  if (exists == 0) return std::nullopt;
  AttributeHandle a(H5Aopen(object, key.c_str(), H5P_DEFAULT));
  DatatypeHandle type(H5Aget_type(a.get()));
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_INTEGER && c != H5T_FLOAT) {
    throw std::runtime_error("campaign file '" + file + "': attribute " + key + " is not a number");
  }
  double value = 0.0;
  if (c == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_NONE) {
    std::uint64_t u = 0;
    if (H5Aread(a.get(), H5T_NATIVE_UINT64, &u) < 0) fail(file, "read attribute " + key);
    value = static_cast<double>(u);
  } else if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    fail(file, "read attribute " + key);
  }
  return value;
}

std::optional<std::uint64_t> read_uint64_attribute(hid_t object, const std::string& key) {
  AttributeHandle a(H5Aopen(object, key.c_str(), H5P_DEFAULT));
  std::uint64_t value = 0;
  if (!a.valid() || H5Aread(a.get(), H5T_NATIVE_UINT64, &value) < 0) return std::nullopt;
  return value;
}

std::vector<std::string> read_string_array_attribute(hid_t object, const std::string& key, const std::string& file) {
  AttributeHandle a(H5Aopen(object, key.c_str(), H5P_DEFAULT));
  if (!a.valid()) fail(file, "open attribute " + key);
  DataspaceHandle space(H5Aget_space(a.get()));
  DatatypeHandle type(H5Aget_type(a.get()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0) {
    throw std::runtime_error("campaign file '" + file + "': attribute " + key + " is not a variable-length string");
  }
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  return read_vl(
      space.get(), n, [&](hid_t t, void* b) { return H5Aread(a.get(), t, b); }, file, "attribute " + key);
}

namespace {
DatasetHandle open_dataset(hid_t location, const std::string& name, const std::string& file) {
  DatasetHandle d(H5Dopen2(location, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(file, "open dataset " + name);
  return d;
}
std::size_t points(const DatasetHandle& d) {
  DataspaceHandle s(H5Dget_space(d.get()));
  return static_cast<std::size_t>(H5Sget_simple_extent_npoints(s.get()));
}
}  // namespace

std::vector<double> read_doubles(hid_t location, const std::string& name, const std::string& file) {
  const DatasetHandle d = open_dataset(location, name, file);
  std::vector<double> v(points(d));
  if (!v.empty() && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    fail(file, "read dataset " + name);
  }
  return v;
}

std::vector<std::uint64_t> read_uint64(hid_t location, const std::string& name, const std::string& file) {
  const DatasetHandle d = open_dataset(location, name, file);
  std::vector<std::uint64_t> v(points(d));
  if (!v.empty() && H5Dread(d.get(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    fail(file, "read dataset " + name);
  }
  return v;
}

std::vector<std::string> read_strings(hid_t location, const std::string& name, const std::string& file) {
  const DatasetHandle d = open_dataset(location, name, file);
  DataspaceHandle space(H5Dget_space(d.get()));
  return read_vl(
      space.get(), points(d), [&](hid_t t, void* b) { return H5Dread(d.get(), t, H5S_ALL, H5S_ALL, H5P_DEFAULT, b); },
      file, "dataset " + name);
}

std::vector<std::string> child_names(hid_t group) {
  std::vector<std::string> names;
  H5G_info_t info{};
  if (H5Gget_info(group, &info) < 0) return names;
  unsigned flags = 0;
  GroupHandle self(H5Gopen2(group, ".", H5P_DEFAULT));
  PropertyListHandle cpl(H5Gget_create_plist(self.get()));
  H5Pget_link_creation_order(cpl.get(), &flags);
  const H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) continue;
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, name.data(), static_cast<std::size_t>(n) + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

}  // namespace campaign_h5

bool is_campaign_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  silence_hdf5_error_printing();
  if (H5Fis_hdf5(path.c_str()) <= 0) return false;
  FileHandle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) return false;
  try {
    const auto format = campaign_h5::read_string_attribute(f.get(), "rlvsim_file_format", path);
    return format && *format == kCampaignFormatValue;
  } catch (const std::exception&) {
    return false;
  }
}

CampaignReader::CampaignReader(CampaignReader&&) noexcept = default;
CampaignReader& CampaignReader::operator=(CampaignReader&&) noexcept = default;
CampaignReader::~CampaignReader() = default;

CampaignReader::CampaignReader(const std::string& path) : path_(path), file_(std::make_unique<File>()) {
  silence_hdf5_error_printing();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("campaign file '" + path + "': no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error("campaign file '" + path + "': not an HDF5 file");
  file_->handle = FileHandle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_->handle.valid()) {
    const std::string reason = hdf5_error_reason();
    throw std::runtime_error("campaign file '" + path + "': cannot open" + (reason.empty() ? "" : ": " + reason) +
                             hdf5_lock_hint(reason));
  }
  const auto format = campaign_h5::read_string_attribute(file_->get(), "rlvsim_file_format", path);
  if (!format || *format != kCampaignFormatValue) {
    throw std::runtime_error("'" + path + "' is not an rlvsim campaign file (rlvsim_file_format is " +
                             (format ? "'" + *format + "'" : std::string("absent")) + ", not '" +
                             kCampaignFormatValue + "')");
  }
  runs_ = campaign_h5::read_uint64(file_->get(), "/runs/index", path).size();
}

std::optional<std::string> CampaignReader::attribute_string(const std::string& key) const {
  return campaign_h5::read_string_attribute(file_->get(), key, path_);
}

std::optional<double> CampaignReader::attribute_double(const std::string& key) const {
  return campaign_h5::read_number_attribute(file_->get(), key, path_);
}

std::optional<std::uint64_t> CampaignReader::attribute_uint64(const std::string& key) const {
  return campaign_h5::read_uint64_attribute(file_->get(), key);
}

std::vector<std::string> CampaignReader::run_datasets() const {
  GroupHandle g(H5Gopen2(file_->get(), "/runs", H5P_DEFAULT));
  return campaign_h5::child_names(g.get());
}

std::vector<double> CampaignReader::doubles(const std::string& name) const {
  return campaign_h5::read_doubles(file_->get(), "/runs/" + name, path_);
}

std::vector<std::string> CampaignReader::strings(const std::string& name) const {
  return campaign_h5::read_strings(file_->get(), "/runs/" + name, path_);
}

std::string CampaignReader::dataset_attribute(const std::string& name, const std::string& key) const {
  DatasetHandle d(H5Dopen2(file_->get(), ("/runs/" + name).c_str(), H5P_DEFAULT));
  if (!d.valid()) throw std::runtime_error("campaign file '" + path_ + "': no dataset /runs/" + name);
  return campaign_h5::read_string_attribute(d.get(), key, path_).value_or("");
}

std::vector<std::string> CampaignReader::dataset_attribute_strings(const std::string& name,
                                                                   const std::string& key) const {
  DatasetHandle d(H5Dopen2(file_->get(), ("/runs/" + name).c_str(), H5P_DEFAULT));
  if (!d.valid()) throw std::runtime_error("campaign file '" + path_ + "': no dataset /runs/" + name);
  if (H5Aexists(d.get(), key.c_str()) <= 0) return {};
  return campaign_h5::read_string_array_attribute(d.get(), key, path_);
}

std::vector<std::string> CampaignReader::trajectories() const {
  if (H5Lexists(file_->get(), "/trajectories", H5P_DEFAULT) <= 0) return {};
  GroupHandle g(H5Gopen2(file_->get(), "/trajectories", H5P_DEFAULT));
  return campaign_h5::child_names(g.get());
}

}  // namespace rlvsim
