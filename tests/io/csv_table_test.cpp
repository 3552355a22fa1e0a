// Validates read_csv_table, CsvTable and table_from_csv.
//
// Truth: small files written by the test (their text is the truth: decimal
// literals parse to the nearest double, as the compiler's literals do, so
// values compare exactly), and two shared data files whose content was read
// by eye: the Castor 4A thrust curve (vehicle-data/booster) and the ITRA/ISTA
// breakpoint list (vehicle-data/atmosphere, numeric columns among text ones).
// Every error class must name the file and the 1-based line an editor shows.
// The one interpolated value is a midpoint of two rows, exact to rounding:
// kRoundoff allows 4 ulps of the value.

#include "io/csv_table.h"

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"
#include "tests/shared_data.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace rlvsim {
namespace {

/// [-] relative; a midpoint blend (1-t) a + t b rounds twice, 4 ulps is ample.
constexpr double kRoundoff = 4.0 * std::numeric_limits<double>::epsilon();

const std::string kSharedDir = RLVSIM_SHARED_DIR;
const std::string kCastorFile = kSharedDir + "/vehicle-data/booster/castor4a_thrust_time.csv";
const std::string kItraFile =
    kSharedDir + "/vehicle-data/atmosphere/itra_ista_tropical_definitions.csv";

std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto path = rlvsim::test::temp_dir() / ("rlvsim_csv_test_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The message of the std::runtime_error (or subclass) thrown by f.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

/// The error message of reading a file with the given text.
std::string read_error(const std::string& name, const std::string& text) {
  const std::string path = write_temp_file(name, text);
  const std::string what = error_of([&] { read_csv_table(path); });
  std::filesystem::remove(path);
  return what;
}

std::string temp_path(const std::string& name) {
  return (rlvsim::test::temp_dir() / ("rlvsim_csv_test_" + name)).string();
}

}  // namespace

TEST_CASE("comments, blank lines, CRLF, quotes and signs are read into named columns") {
  const std::string path = write_temp_file(
      "ok.csv",
      "# a comment\r\n"
      "\r\n"
      "  # an indented comment\r\n"
      "t_s, \"thrust_N\" ,mass_kg\r\n"
      "0.0, 1.5e+003, +12\r\n"
      "\r\n"
      "0.5,\"-2.25\",1.1656e+000\r\n");
  const CsvTable csv = read_csv_table(path);
  CHECK(csv.source == path);
  CHECK(csv.header_line == 4);
  CHECK(csv.columns == std::vector<std::string>{"t_s", "thrust_N", "mass_kg"});
  CHECK(csv.rows() == 2);
  CHECK(csv.line_numbers == std::vector<std::size_t>{5, 7});
  CHECK(csv.column("t_s") == std::vector<double>{0.0, 0.5});
  CHECK(csv.column("thrust_N") == std::vector<double>{1500.0, -2.25});
  CHECK(csv.column("mass_kg") == std::vector<double>{12.0, 1.1656});
  CHECK(csv.has("mass_kg"));
  CHECK_FALSE(csv.has("mass"));
  std::filesystem::remove(path);
}

TEST_CASE("a byte-order mark, tabs, quoted commas and doubled quotes are read as RFC 4180 has them") {
  const std::string path = write_temp_file(
      "quotes.csv",
      "\xEF\xBB\xBF"
      "t_s,\"label, with a comma\",\"say \"\"hi\"\"\"\n"
      "\t1\t, \" 2.5 \" ,+3\n"
      "4,5\"0\",-6");  // no line end after the last row
  const CsvTable csv = read_csv_table(path);
  // The mark is dropped from line 1, so the first name is t_s; a comma inside
  // quotes is text, "" inside quotes is one quote; spaces and tabs around a
  // field go, also those inside its quotes; a quote may open mid-field.
  CHECK(csv.header_line == 1);
  CHECK(csv.columns == std::vector<std::string>{"t_s", "label, with a comma", "say \"hi\""});
  CHECK(csv.line_numbers == std::vector<std::size_t>{2, 3});
  CHECK(csv.column("t_s") == std::vector<double>{1.0, 4.0});
  CHECK(csv.column("label, with a comma") == std::vector<double>{2.5, 50.0});
  CHECK(csv.column("say \"hi\"") == std::vector<double>{3.0, -6.0});
  std::filesystem::remove(path);
}

TEST_CASE("a byte-order mark after line 1 is part of the text") {
  const std::string path = write_temp_file("late_bom.csv", "# c\n\xEF\xBB\xBFt_s\n1\n");
  const CsvTable csv = read_csv_table(path);
  CHECK(csv.columns == std::vector<std::string>{"\xEF\xBB\xBFt_s"});
  CHECK_FALSE(csv.has("t_s"));
  std::filesystem::remove(path);
}

TEST_CASE("chosen columns skip quoted text that holds commas") {
  const std::string path =
      write_temp_file("text_cols.csv", "name,x,note\n\"a, b\",1,\"\"\n\"c\",2, \"d,e,f\" \n");
  const CsvTable csv = read_csv_table(path, {"x"});
  CHECK(csv.columns == std::vector<std::string>{"x"});
  CHECK(csv.column("x") == std::vector<double>{1.0, 2.0});
  CHECK(csv.line_numbers == std::vector<std::size_t>{2, 3});
  std::filesystem::remove(path);
}

TEST_CASE("the Castor 4A thrust file is read with its header and every row") {
  RLVSIM_SKIP_WITHOUT_SHARED(kCastorFile);
  const CsvTable csv = read_csv_table(kCastorFile);
  // Four comment lines, header on line 5, data on lines 6 to 113 (wc -l).
  CHECK(csv.header_line == 5);
  CHECK(csv.columns.size() == 6);
  CHECK(csv.columns.front() == "t_s");
  CHECK(csv.rows() == 108);
  CHECK(csv.line_numbers.front() == 6);
  CHECK(csv.line_numbers.back() == 113);
  // First row "0.00,414798.0,159.614,..." and last row "53.40,0.0,0.000,...".
  CHECK(csv.column("thrust_vac_N").front() == 414798.0);
  CHECK(csv.column("mdot_kg_s").front() == 159.614);
  CHECK(csv.column("t_s").back() == 53.40);
  CHECK(csv.column("thrust_vac_N").back() == 0.0);
}

TEST_CASE("a 1-D table from two columns interpolates between rows") {
  RLVSIM_SKIP_WITHOUT_SHARED(kCastorFile);
  const Table thrust =
      table_from_csv(read_csv_table(kCastorFile), "t_s", "thrust_vac_N", EdgePolicy::kError);
  CHECK(thrust.dimensions() == 1);
  CHECK(thrust.axis(0).name == "t_s");
  CHECK(thrust.name() == "thrust_vac_N(t_s) from castor4a_thrust_time.csv");
  // Rows 1.00 s: 414755.2 N and 1.50 s: 398799.9 N; 1.25 s is their midpoint.
  CHECK(thrust.at(1.25) ==
        doctest::Approx(0.5 * (414755.2 + 398799.9)).epsilon(kRoundoff));
  CHECK(thrust.at(1.5) == 398799.9);
  CHECK_THROWS_AS(thrust.at(60.0), std::out_of_range);
}

TEST_CASE("chosen numeric columns are read from a file that also holds text") {
  RLVSIM_SKIP_WITHOUT_SHARED(kItraFile);
  const CsvTable csv = read_csv_table(kItraFile, {"T_degC", "alt_km"});
  CHECK(csv.columns == std::vector<std::string>{"T_degC", "alt_km"});
  CHECK(csv.header_line == 8);
  CHECK(csv.rows() == 22);
  // "ITRA-1987,0,geopotential,27,p0=1010 mb" and "ISTA-7,50,unspecified,-5,".
  CHECK(csv.column("T_degC").front() == 27.0);
  CHECK(csv.column("alt_km").back() == 50.0);
  CHECK(csv.line_numbers.back() == 30);
  // Reading every column fails on the first text field, line 9 column "model".
  CHECK(error_of([&] { read_csv_table(kItraFile); }) ==
        kItraFile + ":9: column \"model\": \"ITRA-1987\" is not a number");
}

TEST_CASE("a column can be converted to SI and renamed") {
  const std::string path = write_temp_file("scale.csv", "alt_km,T_K\n0,288\n1.5,280\n");
  CsvTable csv = read_csv_table(path);
  csv.scale_column("alt_km", 1000.0, "alt_m");
  CHECK(csv.column("alt_m") == std::vector<double>{0.0, 1500.0});
  CHECK_FALSE(csv.has("alt_km"));
  CHECK(error_of([&] { csv.scale_column("alt_m", 1.0, "T_K"); }) ==
        path + ": cannot rename column \"alt_m\" to \"T_K\": that column exists");
  std::filesystem::remove(path);
}

TEST_CASE("a file that is not there is reported with its name") {
  const std::string path = "/nonexistent/rlvsim/thrust.csv";
  CHECK(error_of([&] { read_csv_table(path); }) == path + ": cannot open CSV file: no such file");
}

TEST_CASE("an empty file, or one of comments only, has no header") {
  const std::string message =
      ": no header row (the file is empty or holds only comments and blank lines)";
  CHECK(read_error("empty.csv", "") == temp_path("empty.csv") + message);
  CHECK(read_error("comments.csv", "# only\n\n# comments\n") == temp_path("comments.csv") + message);
  CHECK(read_error("header_only.csv", "# c\na,b\n") ==
        temp_path("header_only.csv") + ":2: header but no data rows in the file");
}

TEST_CASE("a row with fewer fields names its line and the missing columns") {
  CHECK(read_error("short.csv", "a,b,c,d\n1,2,3,4\n\n5,6\n") ==
        temp_path("short.csv") +
            ":4: 2 fields, but the header (line 1) has 4: missing column(s) c, d");
  CHECK(read_error("long.csv", "a,b\n1,2,3\n") ==
        temp_path("long.csv") + ":2: 3 fields, but the header (line 1) has 2");
}

TEST_CASE("a field that is not a finite number names its line and column") {
  CHECK(read_error("text.csv", "a,b\n1,2\n3,abc\n") ==
        temp_path("text.csv") + ":3: column \"b\": \"abc\" is not a number");
  CHECK(read_error("trailing.csv", "a,b\n1,2.5x\n") ==
        temp_path("trailing.csv") + ":2: column \"b\": \"2.5x\" is not a number");
  CHECK(read_error("nan.csv", "a,b\n1,2\nNaN,3\n") ==
        temp_path("nan.csv") + ":3: column \"a\": \"NaN\" is not a finite number");
  CHECK(read_error("inf.csv", "a,b\n1,-inf\n") ==
        temp_path("inf.csv") + ":2: column \"b\": \"-inf\" is not a finite number");
  CHECK(read_error("huge.csv", "a\n1e999\n") ==
        temp_path("huge.csv") + ":2: column \"a\": \"1e999\" is out of the range of a double");
  CHECK(read_error("blank.csv", "a,b\n1, \n") ==
        temp_path("blank.csv") + ":2: column \"b\": empty field (expected a number)");
}

TEST_CASE("a quote left open names its line, also in a column not asked for") {
  CHECK(read_error("open_quote.csv", "a,b\n1,2\n3,\"4\n5,6\n") ==
        temp_path("open_quote.csv") + ":3: unterminated quote");
  CHECK(read_error("open_header.csv", "# c\na,\"b\n1,2\n") ==
        temp_path("open_header.csv") + ":2: unterminated quote");
  const std::string path = write_temp_file("open_text.csv", "x,note\n1,ok\n2,\"open\n");
  CHECK(error_of([&] { read_csv_table(path, {"x"}); }) == path + ":3: unterminated quote");
  std::filesystem::remove(path);
}

TEST_CASE("one leading plus is allowed, quotes do not make a number text, an empty quoted field is empty") {
  CHECK(read_error("plus_only.csv", "a\n+\n") ==
        temp_path("plus_only.csv") + ":2: column \"a\": \"+\" is not a number");
  CHECK(read_error("plus_twice.csv", "a\n++5\n") ==
        temp_path("plus_twice.csv") + ":2: column \"a\": \"++5\" is not a number");
  CHECK(read_error("quoted_empty.csv", "a,b\n\"\",2\n") ==
        temp_path("quoted_empty.csv") + ":2: column \"a\": empty field (expected a number)");
  CHECK(read_error("quoted_comma.csv", "a\n\"1,5\"\n") ==
        temp_path("quoted_comma.csv") + ":2: column \"a\": \"1,5\" is not a number");
  CHECK(read_error("inner_blank.csv", "a\n7 8\n") ==
        temp_path("inner_blank.csv") + ":2: column \"a\": \"7 8\" is not a number");
}

TEST_CASE("a bad header names its line") {
  CHECK(read_error("dup.csv", "# c\nt,x,t\n1,2,3\n") ==
        temp_path("dup.csv") + ":2: column name \"t\" appears twice (fields 1 and 3)");
  CHECK(read_error("noname.csv", "t,,x\n1,2,3\n") ==
        temp_path("noname.csv") +
            ":1: field 2 of the header is empty (every column needs a name)");
}

TEST_CASE("a requested column that is not in the header lists the columns there are") {
  const std::string path = write_temp_file("cols.csv", "# c\nt_s,thrust_N\n0,1\n");
  CHECK(error_of([&] { read_csv_table(path, {"t_s", "mdot_kg_s"}); }) ==
        path + ":2: no column \"mdot_kg_s\" in the header (columns: t_s, thrust_N)");
  const CsvTable csv = read_csv_table(path);
  CHECK(error_of([&] { csv.column("mdot_kg_s"); }) ==
        path + ":2: no column \"mdot_kg_s\" (columns: t_s, thrust_N)");
  std::filesystem::remove(path);
}

TEST_CASE("breakpoints that do not increase are reported with the file lines") {
  const std::string path =
      write_temp_file("order.csv", "# thrust\nt_s,F_N\n0,10\n0.5,11\n# gap\n0.5,12\n1,13\n");
  const CsvTable csv = read_csv_table(path);
  CHECK(error_of([&] { table_from_csv(csv, "t_s", "F_N", EdgePolicy::kClamp); }) ==
        path + ":6: column \"t_s\" is not strictly increasing (0.5 after 0.5 on line 4); "
               "the breakpoints of a table must be");
  std::filesystem::remove(path);
}

}  // namespace rlvsim
