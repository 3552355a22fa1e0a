#include "io/csv_table.h"

#include "io/verified_cache.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string_view>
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

bool is_blank(char c) { return c == ' ' || c == '\t'; }

/// The text without leading and trailing spaces and tabs; a view, no copy.
std::string_view trim(std::string_view text) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin != end && is_blank(*begin)) ++begin;
  while (end != begin && is_blank(end[-1])) --end;
  return std::string_view(begin, static_cast<std::size_t>(end - begin));
}

bool is_blank_or_comment(std::string_view line) {
  for (const char c : line) {
    if (!is_blank(c)) return c == '#';
  }
  return true;
}

/// Splits one line into trimmed fields; double quotes protect commas, "" in
/// quotes is one quote, and quotes may open anywhere in a field. A field
/// without a quote is a view into the line; a field with one is unescaped
/// into a string of `unquoted` (a deque: its strings stay where they are, so
/// the views into them stay valid while later fields are added).
void split_fields(std::string_view line, const std::string& source, std::size_t line_number,
                  std::vector<std::string_view>& fields, std::deque<std::string>& unquoted) {
  fields.clear();
  if (!unquoted.empty()) unquoted.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  // Most lines hold no quote: one memchr finds that out and the fields are
  // then cut at the commas memchr finds (cheaper than a byte loop testing
  // for both ',' and '"').
  if (std::memchr(p, '"', line.size()) == nullptr) {
    for (;;) {
      const void* const comma = std::memchr(p, ',', static_cast<std::size_t>(end - p));
      const char* const field_end = comma != nullptr ? static_cast<const char*>(comma) : end;
      fields.push_back(trim(std::string_view(p, static_cast<std::size_t>(field_end - p))));
      if (comma == nullptr) return;
      p = field_end + 1;
    }
  }
  for (;;) {
    const char* const start = p;
    while (p != end && *p != ',' && *p != '"') ++p;
    if (p != end && *p == '"') {
      std::string& field = unquoted.emplace_back(start, p);
      bool quoted = false;
      for (; p != end; ++p) {
        const char c = *p;
        if (quoted) {
          if (c == '"' && p + 1 != end && p[1] == '"') {
            field += '"';
            ++p;
          } else if (c == '"') {
            quoted = false;
          } else {
            field += c;
          }
        } else if (c == '"') {
          quoted = true;
        } else if (c == ',') {
          break;
        } else {
          field += c;
        }
      }
      if (quoted) throw std::runtime_error(at_line(source, line_number) + "unterminated quote");
      fields.push_back(trim(field));
    } else {
      fields.push_back(trim(std::string_view(start, static_cast<std::size_t>(p - start))));
    }
    if (p == end) return;
    ++p;  // past the comma
  }
}

/// Throws "<file>:<line>: column "<name>": <what>". Out of line and called
/// only on an error: building that location for every number would cost more
/// than parsing the number.
[[noreturn, gnu::cold, gnu::noinline]] void throw_at_column(const std::string& source,
                                                             std::size_t line_number,
                                                             const std::string& column,
                                                             std::string_view what) {
  std::string message = at_line(source, line_number) + "column \"" + column + "\": ";
  message += what;
  throw std::runtime_error(message);
}

/// Throws naming the field: "... column "<name>": "<field>" <problem>".
[[noreturn, gnu::cold, gnu::noinline]] void throw_bad_number(const std::string& source,
                                                              std::size_t line_number,
                                                              const std::string& column,
                                                              std::string_view field,
                                                              std::string_view problem) {
  std::string what = "\"";
  what += field;
  what += "\" ";
  what += problem;
  throw_at_column(source, line_number, column, what);
}

double parse_number(std::string_view field, const std::string& column, const std::string& source,
                    std::size_t line_number) {
  if (field.empty()) throw_at_column(source, line_number, column, "empty field (expected a number)");
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  if (*begin == '+') ++begin;  // from_chars takes no leading '+'
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc() && result.ptr == end && std::isfinite(value)) return value;
  if (result.ec == std::errc::result_out_of_range) {
    throw_bad_number(source, line_number, column, field, "is out of the range of a double");
  }
  if (result.ec != std::errc() || result.ptr != end) {
    throw_bad_number(source, line_number, column, field, "is not a number");
  }
  throw_bad_number(source, line_number, column, field, "is not a finite number");
}

/// The tables parsed so far, by file and columns, each with the bytes it was
/// parsed from (io/verified_cache.h). A Monte Carlo campaign builds every
/// run's models from the same data files: reading a file's bytes again is
/// cheap, parsing them again is not. A table is reused
/// only when the file's bytes are exactly the ones it was parsed from. At
/// most 64 MB of file content are kept.
using ParsedCache = VerifiedCache<std::string, CsvTable>;

ParsedCache& parsed_cache() {
  static ParsedCache cache(std::size_t{64} << 20);
  return cache;
}

/// The whole file, checked to be a readable regular file of at most 1 GiB
/// (a device, pipe or socket could block or never end).
std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::runtime_error(path + ": cannot open CSV file: no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(path + ": cannot open CSV file: it is a directory");
  }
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
  // istreambuf_iterator copy costs more than parsing a cached table);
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
  return bytes;
}

/// Takes the header line's fields: every name non-empty and unique, every
/// wanted column present. Sets the table's columns and header line and
/// returns, for each stored column, its field index in the header.
std::vector<std::size_t> take_header(const std::vector<std::string>& header, const std::string& path,
                                     std::size_t line_number, const std::vector<std::string>* wanted,
                                     CsvTable& table) {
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
  std::vector<std::size_t> field_of_column;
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
  return field_of_column;
}

/// A data line must have exactly as many fields as the header.
void check_row_width(std::size_t fields, const std::vector<std::string>& header, const std::string& path,
                     std::size_t line_number, std::size_t header_line) {
  if (fields < header.size()) {
    const std::vector<std::string> missing(header.begin() + static_cast<long>(fields), header.end());
    throw std::runtime_error(at_line(path, line_number) + std::to_string(fields) +
                             " fields, but the header (line " + std::to_string(header_line) + ") has " +
                             std::to_string(header.size()) + ": missing column(s) " + join(missing));
  }
  if (fields > header.size()) {
    throw std::runtime_error(at_line(path, line_number) + std::to_string(fields) +
                             " fields, but the header (line " + std::to_string(header_line) + ") has " +
                             std::to_string(header.size()));
  }
}

CsvTable read(const std::string& path, const std::vector<std::string>* wanted) {
  std::string bytes = read_file_bytes(path);
  const std::string key = path + '\n' + (wanted != nullptr ? join(*wanted) : std::string("*"));
  if (std::optional<CsvTable> cached = parsed_cache().find(key, [&](const std::string& b) { return b == bytes; })) {
    return std::move(*cached);
  }
  CsvTable table;
  table.source = path;
  std::vector<std::string> header;
  std::vector<std::size_t> field_of_column;  // header field index of each stored column
  std::vector<std::string_view> fields;       // of the current line, reused
  std::deque<std::string> unquoted;           // its fields that held quotes, unescaped
  std::size_t line_number = 0;
  // One pass over the bytes: lines are views between '\n's (as std::getline
  // cut them: no empty line after a final '\n'), fields are views into the
  // lines, numbers are read from the views, with no string per line or field.
  const char* next = bytes.data();
  const char* const bytes_end = bytes.data() + bytes.size();
  while (next != bytes_end) {
    const void* const newline = std::memchr(next, '\n', static_cast<std::size_t>(bytes_end - next));
    const char* const line_end = newline != nullptr ? static_cast<const char*>(newline) : bytes_end;
    std::string_view line(next, static_cast<std::size_t>(line_end - next));
    next = newline != nullptr ? line_end + 1 : bytes_end;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_number == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);  // BOM
    if (is_blank_or_comment(line)) continue;
    split_fields(line, path, line_number, fields, unquoted);
    if (header.empty()) {
      header.assign(fields.begin(), fields.end());
      field_of_column = take_header(header, path, line_number, wanted, table);
      continue;
    }
    check_row_width(fields.size(), header, path, line_number, table.header_line);
    for (std::size_t c = 0; c < field_of_column.size(); ++c) {
      table.data[c].push_back(parse_number(fields[field_of_column[c]], table.columns[c], path, line_number));
    }
    table.line_numbers.push_back(line_number);
  }
  if (header.empty()) {
    throw std::runtime_error(path +
                             ": no header row (the file is empty or holds only comments and "
                             "blank lines)");
  }
  if (table.rows() == 0) {
    throw std::runtime_error(at_line(path, table.header_line) + "header but no data rows in the file");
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
