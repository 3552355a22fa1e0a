#include "io/csv_table.h"

#include "io/verified_cache.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace rlvsim {
namespace {

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string at_line(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line) + ": ";
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i > 0 ? ", " : "") + words[i];
  return out;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

bool is_blank_or_comment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

/// Splits one line into trimmed fields; double quotes protect commas.
std::vector<std::string> split_fields(const std::string& line, const std::string& source,
                                      std::size_t line_number) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw std::runtime_error(at_line(source, line_number) + "unterminated quote");
  fields.push_back(trim(field));
  return fields;
}

double parse_number(const std::string& field, const std::string& column, const std::string& source,
                    std::size_t line_number) {
  const std::string where = at_line(source, line_number) + "column \"" + column + "\": ";
  if (field.empty()) throw std::runtime_error(where + "empty field (expected a number)");
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  if (*begin == '+') ++begin;  // from_chars takes no leading '+'
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range) {
    throw std::runtime_error(where + "\"" + field + "\" is out of the range of a double");
  }
  if (result.ec != std::errc() || result.ptr != end) {
    throw std::runtime_error(where + "\"" + field + "\" is not a number");
  }
  if (!std::isfinite(value)) {
    throw std::runtime_error(where + "\"" + field + "\" is not a finite number");
  }
  return value;
}

/// The tables parsed so far, by file and columns, each with the bytes it was
/// parsed from (io/verified_cache.h). A Monte Carlo campaign builds every
/// run's models from the same data files: reading a file's bytes again is
/// cheap, parsing them again was 8 % of a run (callgrind). A table is reused
/// only when the file's bytes are exactly the ones it was parsed from. At
/// most 64 MB of file content are kept.
using ParsedCache = VerifiedCache<std::string, CsvTable>;

ParsedCache& parsed_cache() {
  static ParsedCache cache(std::size_t{64} << 20);
  return cache;
}

CsvTable read(const std::string& path, const std::vector<std::string>* wanted) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::runtime_error(path + ": cannot open CSV file: no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(path + ": cannot open CSV file: it is a directory");
  }
  // A device (/dev/zero), pipe or socket could block or never end.
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path + ": cannot open CSV file: not a regular file (a device, pipe or socket)");
  }
  constexpr std::uintmax_t kMaxBytes = 1u << 30;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (size > kMaxBytes) {
    throw std::runtime_error(path + ": cannot open CSV file: larger than 1 GiB");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open CSV file for reading");
  // One block read of the size the file system gives (a character-by-character
  // istreambuf_iterator copy cost more than parsing a cached table, callgrind);
  // a file that grew meanwhile is read to its end all the same.
  std::string bytes(ec ? 0 : static_cast<std::size_t>(size), '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(file.gcount()));
  if (file.bad()) throw std::runtime_error(path + ": error while reading the file");
  if (file) {
    std::string rest((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    bytes += rest;
  }
  if (file.bad()) throw std::runtime_error(path + ": error while reading the file");
  const std::string key = path + '\n' + (wanted != nullptr ? join(*wanted) : std::string("*"));
  if (std::optional<CsvTable> cached = parsed_cache().find(key, [&](const std::string& b) { return b == bytes; })) {
    return std::move(*cached);
  }
  std::istringstream in(bytes);

  CsvTable table;
  table.source = path;
  std::vector<std::string> header;
  std::vector<std::size_t> field_of_column;  // header field index of each stored column
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // BOM
    if (is_blank_or_comment(line)) continue;
    const std::vector<std::string> fields = split_fields(line, path, line_number);

    if (header.empty()) {
      header = fields;
      table.header_line = line_number;
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i].empty()) {
          throw std::runtime_error(at_line(path, line_number) + "field " + std::to_string(i + 1) +
                                   " of the header is empty (every column needs a name)");
        }
        for (std::size_t j = 0; j < i; ++j) {
          if (header[j] == header[i]) {
            throw std::runtime_error(at_line(path, line_number) + "column name \"" + header[i] +
                                     "\" appears twice (fields " + std::to_string(j + 1) +
                                     " and " + std::to_string(i + 1) + ")");
          }
        }
      }
      const std::vector<std::string>& names = wanted != nullptr ? *wanted : header;
      for (const std::string& name : names) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) {
          throw std::runtime_error(at_line(path, line_number) + "no column \"" + name +
                                   "\" in the header (columns: " + join(header) + ")");
        }
        field_of_column.push_back(static_cast<std::size_t>(it - header.begin()));
      }
      table.columns = names;
      table.data.resize(names.size());
      continue;
    }

    if (fields.size() < header.size()) {
      const std::vector<std::string> missing(header.begin() + static_cast<long>(fields.size()),
                                             header.end());
      throw std::runtime_error(at_line(path, line_number) + std::to_string(fields.size()) +
                               " fields, but the header (line " +
                               std::to_string(table.header_line) + ") has " +
                               std::to_string(header.size()) + ": missing column(s) " +
                               join(missing));
    }
    if (fields.size() > header.size()) {
      throw std::runtime_error(at_line(path, line_number) + std::to_string(fields.size()) +
                               " fields, but the header (line " +
                               std::to_string(table.header_line) + ") has " +
                               std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < field_of_column.size(); ++c) {
      table.data[c].push_back(
          parse_number(fields[field_of_column[c]], table.columns[c], path, line_number));
    }
    table.line_numbers.push_back(line_number);
  }
  if (in.bad()) throw std::runtime_error(path + ": error while reading the file");
  if (header.empty()) {
    throw std::runtime_error(path +
                             ": no header row (the file is empty or holds only comments and "
                             "blank lines)");
  }
  if (table.rows() == 0) {
    throw std::runtime_error(at_line(path, table.header_line) +
                             "header but no data rows in the file");
  }
  const std::size_t held = bytes.size();
  parsed_cache().store(key, std::move(bytes), held, table);
  return table;
}

}  // namespace

std::size_t CsvTable::index_of(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    throw std::runtime_error(at_line(source, header_line) + "no column \"" + name +
                             "\" (columns: " + join(columns) + ")");
  }
  return static_cast<std::size_t>(it - columns.begin());
}

bool CsvTable::has(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  return data[index_of(name)];
}

void CsvTable::scale_column(const std::string& name, double factor, const std::string& new_name) {
  const std::size_t c = index_of(name);
  if (!std::isfinite(factor)) {
    throw std::invalid_argument(source + ": scale factor of column \"" + name +
                                "\" must be finite, got " + format_number(factor));
  }
  for (double& value : data[c]) value *= factor;
  if (!new_name.empty()) {
    if (new_name != name && has(new_name)) {
      throw std::invalid_argument(source + ": cannot rename column \"" + name + "\" to \"" +
                                  new_name + "\": that column exists");
    }
    columns[c] = new_name;
  }
}

CsvTable read_csv_table(const std::string& path) { return read(path, nullptr); }

CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& wanted_columns) {
  return read(path, &wanted_columns);
}

TableInterpolation table_interpolation(const ConfigNode& section, const std::string& key) {
  return parse_table_interpolation(section.one_of(key, {"linear", "cubic"}, "linear"));
}

Table table_from_csv(const CsvTable& csv, const std::string& x_column, const std::string& y_column,
                     EdgePolicy edge, TableInterpolation interpolation) {
  const std::vector<double>& x = csv.column(x_column);
  const std::vector<double>& y = csv.column(y_column);
  for (std::size_t r = 1; r < x.size(); ++r) {
    if (!(x[r] > x[r - 1])) {
      throw std::invalid_argument(
          at_line(csv.source, csv.line_numbers[r]) + "column \"" + x_column +
          "\" is not strictly increasing (" + format_number(x[r]) + " after " +
          format_number(x[r - 1]) + " on line " + std::to_string(csv.line_numbers[r - 1]) +
          "); the breakpoints of a table must be");
    }
  }
  const std::string file_name = std::filesystem::path(csv.source).filename().string();
  return Table(y_column + "(" + x_column + ") from " + file_name,
               {TableAxis{x_column, x, edge, interpolation}}, y);
}

}  // namespace rlvsim
