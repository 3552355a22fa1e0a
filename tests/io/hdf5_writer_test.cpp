// Validates TrajectoryWriter and TrajectoryReader (io/hdf5_writer.h,
// io/hdf5_reader.h): the file layout (shapes, units attributes, chunking, no
// filters, declaration order), exact round trips of trajectory rows across
// several write blocks, of events and of root attributes, human error messages,
// and that a file flushed by a process that dies without closing it is readable.
//
// Truth: the values written. They are synthetic (sample() below, chosen to use
// all 53 bits of the mantissa and a wide range of exponents), and are checked
// by an independent path too: the raw HDF5 C API and, when available, h5py.
// Tolerances: none. HDF5 stores IEEE-754 binary64 as such (H5T_IEEE_F64LE), so
// every value must come back bit for bit; any difference is a bug.

#include <doctest/doctest.h>

#include "tests/test_temp_dir.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "io/hdf5_handles.h"
#include "io/hdf5_reader.h"
#include "io/hdf5_writer.h"

namespace {

using rlvsim::SignalSpec;
using rlvsim::TrajectoryReader;
using rlvsim::TrajectoryWriter;

// A fresh folder for one test case, removed at the end.
struct ScratchFolder {
  std::filesystem::path path;
  explicit ScratchFolder(const std::string& name)
      : path(rlvsim::test::temp_dir() /
             ("rlvsim_hdf5_writer_test_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all, ignored);
    std::filesystem::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

// Signals of a typical run, declared out of alphabetical order on purpose so
// that the reader's declaration order can be told from name order.
std::vector<SignalSpec> test_signals() {
  return {{"time", "s", 1, "time since lift-off"},
          {"position_eci", "m", 3, ""},
          {"q_eci_to_body", "1", 4, "attitude quaternion, scalar first"},
          {"mass", "kg", 1, ""}};
}
constexpr std::size_t kRowWidth = 1 + 3 + 4 + 1;  // sum of the columns of test_signals()

// Synthetic value of column `column` (of the whole row) at row `row`: full
// 53-bit mantissas (thirds, pi, sines) over exponents from 1e-300 to 1e+300.
double sample(std::size_t row, std::size_t column) {
  const double r = static_cast<double>(row);
  switch (column) {
    case 0: return 0.01 * r;  // time [s], 0.01 is not exact in binary
    case 1: return 6378137.0 + r / 3.0;
    case 2: return -r * std::numbers::pi;
    case 3: return 1.0 / (r + 1.0);
    case 4: return std::cos(0.001 * r);
    case 5: return std::sin(0.001 * r) * 1e-300;
    case 6: return -std::sin(0.002 * r) * 1e+300;
    case 7: return std::nextafter(r, 0.0);
    default: return 500000.0 - r * std::numbers::e;
  }
}

std::vector<double> sample_row(std::size_t row) {
  std::vector<double> values(kRowWidth);
  for (std::size_t c = 0; c < kRowWidth; ++c) values[c] = sample(row, c);
  return values;
}

void write_rows(TrajectoryWriter& writer, std::size_t first, std::size_t count) {
  for (std::size_t r = first; r < first + count; ++r) writer.append_row(sample_row(r));
}

// Checks that the reader holds exactly rows 0 .. n-1 of sample().
void check_sample_rows(const TrajectoryReader& reader, std::size_t n) {
  REQUIRE(reader.rows() == n);
  std::size_t first_column = 0;
  for (const SignalSpec& signal : test_signals()) {
    const std::vector<double> values = reader.read(signal.name);
    REQUIRE(values.size() == n * signal.columns);
    std::size_t mismatches = 0;
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < signal.columns; ++c) {
        if (values[r * signal.columns + c] != sample(r, first_column + c)) ++mismatches;
      }
    }
    INFO("signal ", signal.name);
    CHECK(mismatches == 0);
    first_column += signal.columns;
  }
}

// A dataset opened through the raw C API (independent of TrajectoryReader).
rlvsim::DatasetHandle raw_dataset(hid_t file, const std::string& dataset_path) {
  rlvsim::DatasetHandle dataset(H5Dopen2(file, dataset_path.c_str(), H5P_DEFAULT));
  REQUIRE(dataset.valid());
  return dataset;
}

// Shape of a dataset through the raw C API.
std::vector<hsize_t> raw_dims(hid_t file, const std::string& dataset_path) {
  const rlvsim::DatasetHandle dataset = raw_dataset(file, dataset_path);
  rlvsim::DataspaceHandle space(H5Dget_space(dataset.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  REQUIRE(rank >= 0);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

rlvsim::FileHandle raw_open(const std::string& path) {
  rlvsim::silence_hdf5_error_printing();
  rlvsim::FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  REQUIRE(file.valid());
  return file;
}

constexpr std::size_t kBlockRows = 1024;  // [rows] a block small enough that 2500 rows span 3 (the default is 8192)
constexpr std::size_t kRows = 2500;       // [rows] > 2 blocks, last one partial

}  // namespace

TEST_CASE("a trajectory of 2500 rows written in blocks of 1024 reads back exactly, in declaration order, with units") {
  const ScratchFolder folder("roundtrip");
  const std::string path = folder.file("run.h5");
  {
    TrajectoryWriter writer(path, test_signals(), kBlockRows);
    write_rows(writer, 0, kRows);
    CHECK(writer.rows_written() == kRows);
  }  // destructor flushes the partial last block and closes

  const TrajectoryReader reader(path);
  CHECK(reader.signal_names() == std::vector<std::string>{"time", "position_eci", "q_eci_to_body", "mass"});
  for (const SignalSpec& signal : test_signals()) {
    INFO("signal ", signal.name);
    CHECK(reader.columns(signal.name) == signal.columns);
    CHECK(reader.units(signal.name) == signal.units);
    CHECK(reader.description(signal.name) == signal.description);
  }
  check_sample_rows(reader, kRows);
  // A range of rows across a block boundary, through read_rows.
  const std::vector<double> position = reader.read_rows("position_eci", 1020, 10);
  REQUIRE(position.size() == 30);
  CHECK(position[3 * 4 + 1] == sample(1024, 2));

  // Shapes through the raw C API: N for 1 column, N x columns otherwise.
  const rlvsim::FileHandle file = raw_open(path);
  CHECK(raw_dims(file.get(), "/trajectory/time") == std::vector<hsize_t>{kRows});
  CHECK(raw_dims(file.get(), "/trajectory/position_eci") == std::vector<hsize_t>{kRows, 3});
  CHECK(raw_dims(file.get(), "/trajectory/q_eci_to_body") == std::vector<hsize_t>{kRows, 4});
  CHECK(raw_dims(file.get(), "/trajectory/mass") == std::vector<hsize_t>{kRows});
}

TEST_CASE("every trajectory dataset is chunked by the 1024-row block it is written in, extendible without limit and unfiltered") {
  const ScratchFolder folder("chunks");
  const std::string path = folder.file("run.h5");
  {
    TrajectoryWriter writer(path, test_signals(), kBlockRows);
    write_rows(writer, 0, kRows);
  }
  const rlvsim::FileHandle file = raw_open(path);
  for (const SignalSpec& signal : test_signals()) {
    INFO("signal ", signal.name);
    const rlvsim::DatasetHandle dataset = raw_dataset(file.get(), "/trajectory/" + signal.name);
    rlvsim::PropertyListHandle dcpl(H5Dget_create_plist(dataset.get()));
    REQUIRE(H5Pget_layout(dcpl.get()) == H5D_CHUNKED);
    std::array<hsize_t, 2> chunk{};
    const int chunk_rank = H5Pget_chunk(dcpl.get(), 2, chunk.data());
    CHECK(chunk_rank == (signal.columns == 1 ? 1 : 2));
    CHECK(chunk[0] == kBlockRows);
    if (signal.columns > 1) CHECK(chunk[1] == signal.columns);
    CHECK(H5Pget_nfilters(dcpl.get()) == 0);
    rlvsim::DataspaceHandle space(H5Dget_space(dataset.get()));
    std::array<hsize_t, 2> dims{}, max_dims{};
    H5Sget_simple_extent_dims(space.get(), dims.data(), max_dims.data());
    CHECK(max_dims[0] == H5S_UNLIMITED);
    // The units attribute exists on the dataset itself, as the layout says.
    CHECK(H5Aexists(dataset.get(), "units") > 0);
  }
}

TEST_CASE("chunks are kDefaultChunkRows long when that divides the block, and a short file holds one chunk") {
  // The chunk length bounds what each flush between blocks rewrites (the
  // partial last chunk, whole) and what a short run allocates per dataset.
  const ScratchFolder folder("short_chunks");
  const std::string path = folder.file("run.h5");
  constexpr std::size_t kRowsShort = 10;
  {
    TrajectoryWriter writer(path, test_signals());  // default block: 8192 rows
    CHECK(writer.chunk_rows() == TrajectoryWriter::kDefaultChunkRows);
    write_rows(writer, 0, kRowsShort);
    writer.flush();
    write_rows(writer, kRowsShort, kRowsShort);
  }
  const rlvsim::FileHandle file = raw_open(path);
  for (const SignalSpec& signal : test_signals()) {
    INFO("signal ", signal.name);
    const rlvsim::DatasetHandle dataset = raw_dataset(file.get(), "/trajectory/" + signal.name);
    rlvsim::PropertyListHandle dcpl(H5Dget_create_plist(dataset.get()));
    std::array<hsize_t, 2> chunk{};
    REQUIRE(H5Pget_chunk(dcpl.get(), 2, chunk.data()) >= 1);
    CHECK(chunk[0] == TrajectoryWriter::kDefaultChunkRows);
    // 20 rows in one allocated chunk of 1024 rows x columns x 8 bytes.
    CHECK(H5Dget_storage_size(dataset.get()) == TrajectoryWriter::kDefaultChunkRows * signal.columns * 8);
  }
  const TrajectoryReader reader(path);
  check_sample_rows(reader, 2 * kRowsShort);
  // A block that 1024 does not divide is its own chunk.
  TrajectoryWriter odd(folder.file("odd.h5"), test_signals(), 1000);
  CHECK(odd.chunk_rows() == 1000);
}

TEST_CASE("rows flushed in the middle of a block are kept, and later rows continue after them") {
  const ScratchFolder folder("partial");
  const std::string path = folder.file("run.h5");
  constexpr std::size_t kSmallBlock = 4;  // [rows] small, so 11 rows cross block edges
  {
    TrajectoryWriter writer(path, test_signals(), kSmallBlock);
    write_rows(writer, 0, 6);
    writer.flush();  // writes rows 4..5, a partial block
    write_rows(writer, 6, 5);
    writer.close();
    CHECK(writer.rows_written() == 11);
    CHECK_THROWS_AS(writer.append_row(sample_row(11)), std::runtime_error);
  }
  check_sample_rows(TrajectoryReader(path), 11);
}

TEST_CASE("events round trip with their names, times, state vectors and state names") {
  const ScratchFolder folder("events");
  const std::string path = folder.file("run.h5");
  const std::vector<std::string> state_names{"r_eci_x", "r_eci_y", "r_eci_z", "mass"};
  const std::vector<std::string> state_units{"m", "m", "m", "kg"};
  // Arbitrary events; the names include a UTF-8 en dash and a long name.
  const std::vector<TrajectoryReader::Event> written{
      {"liftoff", 0.0, {6378137.0, 0.0, 0.0, 1.0 / 3.0}},
      {"burnout \xe2\x80\x93 stage 1", 161.23456789012345, {6.4e6, -1.5e5, 2.0e-7, 12345.678}},
      {std::string(300, 'a'), 1e300, {-0.0, std::numbers::pi, -1e-308, 5e-324}}};
  {
    TrajectoryWriter writer(path, test_signals());
    writer.set_event_state_layout(state_names, state_units);
    write_rows(writer, 0, 3);
    for (const auto& event : written) writer.append_event(event.name, event.time, event.state);
    CHECK_THROWS_AS(writer.set_event_state_layout({"x"}), std::runtime_error);  // after the first event
  }
  const TrajectoryReader reader(path);
  CHECK(reader.event_state_names() == state_names);
  CHECK(reader.event_state_units() == state_units);
  const std::vector<TrajectoryReader::Event> events = reader.events();
  REQUIRE(events.size() == written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    INFO("event ", i);
    CHECK(events[i].name == written[i].name);
    CHECK(events[i].time == written[i].time);
    CHECK(events[i].state == written[i].state);
  }
  CHECK(std::signbit(events[2].state[0]));  // -0.0 kept, bit for bit
  const rlvsim::FileHandle file = raw_open(path);
  CHECK(raw_dims(file.get(), "/events/name") == std::vector<hsize_t>{3});
  CHECK(raw_dims(file.get(), "/events/time") == std::vector<hsize_t>{3});
  CHECK(raw_dims(file.get(), "/events/state") == std::vector<hsize_t>{3, 4});
}

TEST_CASE("a run without events leaves a valid, empty events table") {
  const ScratchFolder folder("no_events");
  const std::string with_layout = folder.file("with_layout.h5");
  const std::string without_layout = folder.file("without_layout.h5");
  {
    TrajectoryWriter writer(with_layout, test_signals());
    writer.set_event_state_layout({"r_eci_x", "r_eci_y", "r_eci_z"});
    write_rows(writer, 0, 2);
  }
  {
    TrajectoryWriter writer(without_layout, test_signals());
    write_rows(writer, 0, 2);
  }
  const TrajectoryReader reader(with_layout);
  CHECK(reader.events().empty());
  CHECK(reader.event_state_names() == std::vector<std::string>{"r_eci_x", "r_eci_y", "r_eci_z"});
  const rlvsim::FileHandle file = raw_open(with_layout);
  CHECK(raw_dims(file.get(), "/events/name") == std::vector<hsize_t>{0});
  CHECK(raw_dims(file.get(), "/events/time") == std::vector<hsize_t>{0});
  CHECK(raw_dims(file.get(), "/events/state") == std::vector<hsize_t>{0, 3});

  const TrajectoryReader bare(without_layout);
  CHECK(bare.events().empty());
  CHECK(bare.event_state_names().empty());
}

TEST_CASE("root attributes round trip as strings, doubles and integers, and setting a key again replaces it") {
  const ScratchFolder folder("attributes");
  const std::string path = folder.file("run.h5");
  // 100 kB of JSON: more than the 64 KiB an HDF5 object header can hold in a
  // fixed-length attribute, so this checks the variable-length choice.
  std::string config_json = "{\"padding\": \"" + std::string(100000, 'x') + "\"}";
  {
    TrajectoryWriter writer(path, test_signals());
    writer.set_root_attribute("config_json", config_json);
    writer.set_root_attribute("version", "0.1.0-3-gabcdef");
    writer.set_root_attribute("status", "running");
    writer.set_root_attribute("status", "completed");
    writer.set_root_attribute("final_time", 1234.5678901234567);
    writer.set_root_attribute("steps", 42L);
    writer.set_root_attribute("rows", std::size_t{2500});
    writer.set_root_attribute("seed", 7.0);
    writer.set_root_attribute("seed", -7L);  // replaces a double by an integer
    CHECK_THROWS_AS(writer.set_root_attribute(TrajectoryWriter::kFormatAttribute, "x"), std::invalid_argument);
  }
  const TrajectoryReader reader(path);
  CHECK(reader.root_attribute_string("config_json") == config_json);
  CHECK(reader.root_attribute_string("version") == "0.1.0-3-gabcdef");
  CHECK(reader.root_attribute_string("status") == "completed");
  CHECK(reader.root_attribute_double("final_time") == 1234.5678901234567);
  CHECK(reader.root_attribute_long("steps") == 42L);
  CHECK(reader.root_attribute_double("steps") == 42.0);
  CHECK(reader.root_attribute_long("rows") == 2500L);
  CHECK(reader.root_attribute_long("seed") == -7L);
  CHECK(reader.root_attribute_string(TrajectoryWriter::kFormatAttribute) == TrajectoryWriter::kFormatValue);
  CHECK_FALSE(reader.root_attribute_string("missing").has_value());
  CHECK_FALSE(reader.root_attribute_double("missing").has_value());
  CHECK_THROWS_AS(reader.root_attribute_string("final_time"), std::invalid_argument);
  CHECK_THROWS_AS(reader.root_attribute_long("final_time"), std::invalid_argument);
}

TEST_CASE("a writer to a folder that does not exist throws, naming the path and the missing folder") {
  const ScratchFolder folder("missing_folder");
  const std::string path = folder.file("no_such_folder/run.h5");
  try {
    TrajectoryWriter writer(path, test_signals());
    FAIL("no exception for ", path);
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find("does not exist") != std::string::npos);
  }
}

TEST_CASE("a writer whose path is an existing folder throws, naming the path and HDF5's reason") {
  const ScratchFolder folder("path_is_folder");
  const std::string path = folder.file("a_folder");
  std::filesystem::create_directory(path);
  try {
    TrajectoryWriter writer(path, test_signals());
    FAIL("no exception for ", path);
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find("cannot create HDF5 file '" + path + "'") != std::string::npos);
    CHECK(message.find("Is a directory") != std::string::npos);  // strerror(EISDIR), via HDF5
  }
}

TEST_CASE("a writer in a read-only folder throws, naming the path and the permission") {
  if (::geteuid() == 0) {
    MESSAGE("skipped: running as root, for whom no folder is read-only");
    return;
  }
  const ScratchFolder folder("read_only");
  std::filesystem::permissions(folder.path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const std::string path = folder.file("run.h5");
  try {
    TrajectoryWriter writer(path, test_signals());
    FAIL("no exception for ", path);
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find("Permission denied") != std::string::npos);  // strerror(EACCES), via HDF5
  }
}

TEST_CASE("a file flushed by a process that dies without closing it is readable with every flushed row") {
  const ScratchFolder folder("killed");
  const std::string path = folder.file("run.h5");
  constexpr std::size_t kFlushedRows = 1500;    // [rows] one full block and a partial one
  constexpr std::size_t kUnflushedRows = 100;  // [rows] still in memory when the process dies
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // Child: no doctest macros here; report through the exit code only.
    try {
      TrajectoryWriter writer(path, test_signals(), kBlockRows);
      writer.set_event_state_layout({"r_eci_x"});
      write_rows(writer, 0, kFlushedRows);
      writer.append_event("apogee", 12.5, std::vector<double>{7.0e6});
      writer.set_root_attribute("status", "running");
      writer.flush();
      write_rows(writer, kFlushedRows, kUnflushedRows);
      ::_exit(0);  // dies: no destructor, no close
    } catch (...) {
      ::_exit(1);
    }
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  const TrajectoryReader reader(path);
  check_sample_rows(reader, kFlushedRows);
  REQUIRE(reader.events().size() == 1);
  CHECK(reader.events()[0].name == "apogee");
  CHECK(reader.root_attribute_string("status") == "running");
}

TEST_CASE("opening a missing file, a non-HDF5 file or another program's HDF5 file throws a clear message") {
  const ScratchFolder folder("not_rlvsim");
  const auto message_of = [](const std::string& path) -> std::string {
    try {
      const TrajectoryReader reader(path);
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "(no exception)";
  };
  const std::string missing = folder.file("missing.h5");
  CHECK(message_of(missing) == "cannot open trajectory file '" + missing + "': no such file");

  const std::string text = folder.file("notes.h5");
  std::ofstream(text) << "not HDF5\n";
  CHECK(message_of(text).find("'" + text + "': not an HDF5 file") != std::string::npos);

  const std::string other = folder.file("other.h5");
  {
    rlvsim::FileHandle file(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    REQUIRE(file.valid());
  }
  const std::string message = message_of(other);
  INFO(message);
  CHECK(message.find("'" + other + "'") != std::string::npos);
  CHECK(message.find("not an rlvsim trajectory file") != std::string::npos);
}

TEST_CASE("rows, event states and signal lists of the wrong shape are refused with the expected size") {
  const ScratchFolder folder("shapes");
  const std::string path = folder.file("run.h5");
  TrajectoryWriter writer(path, test_signals());
  try {
    writer.append_row(std::vector<double>(kRowWidth - 2, 0.0));
    FAIL("no exception for a short row");
  } catch (const std::invalid_argument& error) {
    CHECK(std::string(error.what()).find("expected 9") != std::string::npos);
  }
  writer.set_event_state_layout({"a", "b"});
  CHECK_THROWS_AS(writer.append_event("x", 1.0, std::vector<double>{1.0}), std::invalid_argument);
  CHECK(writer.rows_written() == 0);

  const std::string other = folder.file("bad.h5");
  CHECK_THROWS_AS(TrajectoryWriter(other, {{"time", "s", 1, ""}, {"time", "s", 1, ""}}), std::invalid_argument);
  CHECK_THROWS_AS(TrajectoryWriter(other, {{"time", "s", 0, ""}}), std::invalid_argument);
  CHECK_THROWS_AS(TrajectoryWriter(other, {{"a/b", "s", 1, ""}}), std::invalid_argument);
  CHECK_THROWS_AS(TrajectoryWriter(other, {}), std::invalid_argument);
}

TEST_CASE("h5py, an independent reader, sees the same shapes, units and values") {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0) {
    MESSAGE("skipped: /usr/bin/python3 with h5py is not available");
    return;
  }
  const ScratchFolder folder("h5py");
  const std::string path = folder.file("run.h5");
  {
    TrajectoryWriter writer(path, test_signals(), kBlockRows);
    writer.set_event_state_layout({"r_eci_x"});
    write_rows(writer, 0, kRows);
    writer.append_event("burnout", 100.25, std::vector<double>{1.0 / 3.0});
    writer.set_root_attribute("status", "completed");
  }
  // Expected values are passed as %.17g text, which Python's float() reads back exactly.
  char last_position_z[32];
  std::snprintf(last_position_z, sizeof last_position_z, "%.17g", sample(kRows - 1, 3));
  const std::string script = folder.file("check.py");
  std::ofstream(script) << "import sys, h5py\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "p = f['trajectory/position_eci']\n"
                           "assert p.shape == (2500, 3), p.shape\n"
                           "assert f['trajectory/time'].shape == (2500,)\n"
                           "assert p.attrs['units'] == 'm', p.attrs['units']\n"
                           "assert p[-1, 2] == float(sys.argv[2]), (p[-1, 2], sys.argv[2])\n"
                           "assert f.attrs['status'] == 'completed'\n"
                           "assert f['events/name'][0] == b'burnout'\n"
                           "assert f['events/state'].shape == (1, 1)\n"
                           "assert list(f['events/state'].attrs['state_names']) == ['r_eci_x']\n";
  const std::string command = "/usr/bin/python3 '" + script + "' '" + path + "' " + last_position_z;
  CHECK(std::system(command.c_str()) == 0);
}
