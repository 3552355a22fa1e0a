#pragma once
// HDF5 helpers of the campaign file's reader and writer (io/campaign_reader.h,
// io/campaign_file_writer.h), on an open file or group identifier. Internal to
// io/: the headers that sim/ and app/ include keep HDF5 out.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/campaign_reader.h"
#include "io/hdf5_handles.h"

namespace rlvsim {

/// The open file of a CampaignReader.
struct CampaignReader::File {
  FileHandle handle;
  hid_t get() const { return handle.get(); }
};

}  // namespace rlvsim

namespace rlvsim::campaign_h5 {

// Each throws std::runtime_error naming `file` and the object on failure.
std::optional<std::string> read_string_attribute(hid_t object, const std::string& key, const std::string& file);
std::optional<double> read_number_attribute(hid_t object, const std::string& key, const std::string& file);
/// An unsigned 64-bit root attribute (base_seed), or nullopt if absent or unreadable.
std::optional<std::uint64_t> read_uint64_attribute(hid_t object, const std::string& key);
std::vector<double> read_doubles(hid_t location, const std::string& name, const std::string& file);
std::vector<std::uint64_t> read_uint64(hid_t location, const std::string& name, const std::string& file);
std::vector<std::string> read_strings(hid_t location, const std::string& name, const std::string& file);
std::vector<std::string> read_string_array_attribute(hid_t object, const std::string& key, const std::string& file);
/// Link names of a group in creation order (name order if untracked).
std::vector<std::string> child_names(hid_t group);

}  // namespace rlvsim::campaign_h5
