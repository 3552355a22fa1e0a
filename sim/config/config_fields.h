#pragma once
// Each config object's keys are listed once, in a Fields table of {key, read}:
// the allowed keys (ConfigNode::expect_only) and the reads both follow from
// it, so a key can be neither accepted without being read nor read without
// being accepted. Every table registers itself by its section name (a JSON
// path pattern such as "/wind (model profile)"), and docs/config.md documents
// every registered table, checked by tests/sim/config/config_doc_test.cpp.
//
// Use, at namespace scope of a parser's .cpp (so the table registers when the
// program starts):
//     const Fields<EarthConstants> kEarthFields{"/earth", {
//         {"mu_m3_s2", [](auto& n, auto& k, auto& e) { e.mu_m3_s2 = n.positive(k, e.mu_m3_s2); }},
//         ...}};
//     EarthConstants e;  kEarthFields.read(node, e);
// read() rejects an unknown key first (the message lists the keys in table
// order), then runs the reads in table order: a read may use the fields read
// before it (a range bounded by an earlier value).

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "io/config_reader.h"

namespace rlvsim {

/// The section name and keys of one registered Fields table.
struct ConfigKeyTable {
  std::string section;            ///< JSON path pattern, the heading in docs/config.md
  std::vector<std::string> keys;  ///< in table order
};

/// Every Fields table of the program, in registration order.
const std::vector<ConfigKeyTable>& config_key_tables();

namespace detail {
/// Adds a table to config_key_tables() (called by the Fields constructor).
void register_config_keys(ConfigKeyTable table);
}  // namespace detail

/// One key of a config object and how it is read into T.
template <class T>
struct Field {
  std::string key;
  /// Reads member `key` of the object (present or absent: the read decides
  /// what a missing key means) into the target.
  std::function<void(const ConfigNode& node, const std::string& key, T& target)> read;
};

template <class T>
class Fields {
 public:
  Fields(std::string section, std::initializer_list<Field<T>> fields)
      : Fields(std::move(section), std::vector<Field<T>>(fields)) {}
  Fields(std::string section, std::vector<Field<T>> fields) : section_(std::move(section)), fields_(std::move(fields)) {
    for (const Field<T>& f : fields_) keys_.push_back(f.key);
    detail::register_config_keys({section_, keys_});
  }

  const std::string& section() const { return section_; }
  const std::vector<std::string>& keys() const { return keys_; }

  /// Rejects a key not in the table, then reads every field in table order.
  void read(const ConfigNode& node, T& target) const {
    node.expect_only(keys_);
    for (const Field<T>& f : fields_) f.read(node, f.key, target);
  }

 private:
  std::string section_;
  std::vector<Field<T>> fields_;
  std::vector<std::string> keys_;
};

/// A field kept for people ("description", "provenance"): type-checked as a
/// string when present, otherwise ignored.
template <class T>
Field<T> text_field(std::string key) {
  return {std::move(key), [](const ConfigNode& n, const std::string& k, T&) { n.string(k, ""); }};
}

/// A field kept for people whose value is not checked (any JSON value).
template <class T>
Field<T> note_field(std::string key) {
  return {std::move(key), [](const ConfigNode&, const std::string&, T&) {}};
}

/// The one rule for a data file a config names: a relative name is relative
/// to base_directory (the folder of the JSON file that names it; "" leaves it
/// relative to the working directory), and the result is lexically normalised
/// ("a/./b/../c" -> "a/c"), so one file has one name in messages and caches.
std::string resolve_data_file(const std::string& base_directory, const std::string& file);

}  // namespace rlvsim
