// Outputs: the CSV writer and reader against RFC 4180's rules, JSON through nlohmann-json with
// quotes and non-ASCII text, programs run without a shell (gnuplot among them) in a folder whose
// name would break a shell command, and writes that fail (a read-only folder, a full device).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/io/csv.hpp"
#include "lib/io/output_file.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"
#include "tests/scratch.hpp"

using namespace caliber;
namespace fs = std::filesystem;

namespace {

using caliber::testing::read_text;
using caliber::testing::scratch_dir;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The folder name of issues 10 and 13: closing a shell's single quotes, a command, reopening.
const std::string kHostileName = "q';touch INJECTED;'";

}  // namespace

TEST_CASE("CSV fields are quoted as RFC 4180 says", "[outputs][csv]") {
  // RFC 4180, section 2, rules 5 to 7.
  CHECK(csv_field("plain text") == "plain text");
  CHECK(csv_field("a,b") == "\"a,b\"");
  CHECK(csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(csv_field("cr\r") == "\"cr\r\"");
  CHECK(csv_field("") == "");
  CsvWriter w;
  w.text("name").number(0.1).integer(-3).empty().quoted("").end_row().blank_line();
  CHECK(w.str() == "name,0.1,-3,,\"\"\n\n");
}

TEST_CASE("CSV written and read back gives the same texts and the same numbers bit for bit",
          "[outputs][csv]") {
  const std::vector<std::string> texts{
      "comma, inside",   "quote \" inside", "\"quoted\"", "line\r\nbreak", "",
      "  blanks kept  ", "Überflug ☂"};
  const std::vector<double> numbers{0.1,
                                    1.0 / 3.0,
                                    -0.0,
                                    3000.0,
                                    1e-300,
                                    6.02e23,
                                    std::numeric_limits<double>::max(),
                                    std::numeric_limits<double>::denorm_min()};
  CsvWriter w;
  w.header({"text", "number"});
  for (std::size_t i = 0; i < texts.size(); ++i) {
    w.text(texts[i]).number(numbers[i % numbers.size()]).end_row();
  }
  const std::vector<CsvRecord> rows = parse_csv(w.str(), "round.csv");
  REQUIRE(rows.size() == texts.size() + 1);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const CsvRecord& r = rows[i + 1];
    REQUIRE(r.fields.size() == 2);
    CHECK(r.fields[0].text == texts[i]);
    const double x = csv_number(r.fields[1]), y = numbers[i % numbers.size()];
    CHECK(std::memcmp(&x, &y, sizeof x) == 0);
    CHECK(r.terminated);
  }
}

TEST_CASE("The CSV reader takes CRLF, a byte-order mark and blank lines, and knows places",
          "[outputs][csv]") {
  const std::string text =
      "\xEF\xBB\xBF"
      "a,b\r\n1,\"x\r\ny\"\r\n\r\n2,3";
  const std::vector<CsvRecord> rows = parse_csv(text, "f.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].fields[0].text == "a");  // the mark is not part of the first name
  CHECK(rows[1].fields[1].text == "x\r\ny");
  CHECK(rows[1].fields[1].where.describe() == "f.csv:2:3");
  CHECK(rows[2].line == 5);  // after the two-line field and the blank line
  CHECK(rows[2].fields[1].where.describe() == "f.csv:5:3");
  CHECK_FALSE(rows[2].terminated);  // no line end after the last record
  CsvReadOptions keep;
  keep.skip_blank_lines = false;
  CHECK(parse_csv(text, "f.csv", keep).size() == 4);
}

TEST_CASE("Malformed CSV and numbers are reported with file, line and column", "[outputs][csv]") {
  CHECK_THROWS_WITH(parse_csv("a,b\nx,y\"z\n", "f.csv"),
                    Catch::StartsWith("f.csv:2:4: a double quote inside a field"));
  CHECK_THROWS_WITH(parse_csv("a,b\n\"x\"y,z\n", "f.csv"),
                    Catch::StartsWith("f.csv:2:4: expected a comma or the end of the line") &&
                        Catch::Contains("got 'y'"));
  CHECK_THROWS_WITH(parse_csv("a,b\n1,\"open\n", "f.csv"),
                    Catch::StartsWith("f.csv:2:3: the double-quoted field is not closed"));
  // A file cut while being written: the open last record comes back unterminated.
  CsvReadOptions cut;
  cut.allow_cut_last_record = true;
  const std::vector<CsvRecord> rows = parse_csv("a,b\n1,\"open", "f.csv", cut);
  REQUIRE(rows.size() == 2);
  CHECK_FALSE(rows[1].terminated);
  const std::vector<CsvRecord> numbers = parse_csv("x,y\n1.5,1.5x\n2,nan\n", "n.csv");
  CHECK(csv_number(numbers[1].fields[0]) == 1.5);
  CHECK_THROWS_WITH(csv_number(numbers[1].fields[1], "a number (y)"),
                    "n.csv:2:5: expected a number (y), got '1.5x'");
  CHECK_THROWS_WITH(csv_number(numbers[2].fields[1]), "n.csv:3:3: expected a number, got 'nan'");
  CHECK(std::isnan(csv_number_or_nan(numbers[2].fields[1])));
  CHECK_THROWS_WITH(require_field_count(numbers[1], 3, "x, y and z"),
                    "n.csv:2: expected 3 fields (x, y and z), got 2");
}

TEST_CASE("JSON keeps quotes, backslashes, control characters and non-ASCII text",
          "[outputs][json]") {
  const std::string name = "the \"best\" rocket \\ 'quoted'\n\tÜberflug ☂ 火箭";
  const std::string text = format_json(
      {{"apogee_m", "apogee", 3001.25, "m"}, {"missing", "none", NAN, ""}}, {{"name", name}});
  const nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["name"] == name);
  CHECK(j["apogee_m"] == 3001.25);
  CHECK(j["missing"].is_null());  // JSON has no NaN
  // Bytes that are not UTF-8 are replaced (U+FFFD), the document stays valid.
  const nlohmann::json k = nlohmann::json::parse(format_json({}, {{"name", "bad \xFF byte"}}));
  CHECK(k["name"] == "bad \xEF\xBF\xBD byte");
}

TEST_CASE("Programs run without a shell, in their folder, their exit status checked",
          "[outputs][plot]") {
  const fs::path root = scratch_dir("program");
  const fs::path dir = root / kHostileName;
  fs::create_directories(dir);
  const fs::path cwd = fs::current_path();
  fs::remove(cwd / "INJECTED");
  // An argument reaches the program as it is: a file of exactly that name appears, in the
  // working folder given to the child.
  const ProgramRun made = run_program({"touch", "a;b 'c' $(d)"}, dir);
  CHECK(made.ok);
  CHECK(made.problem.empty());
  CHECK(fs::exists(dir / "a;b 'c' $(d)"));
  for (const fs::path& p : {cwd / "INJECTED", root / "INJECTED", dir / "INJECTED"}) {
    CHECK_FALSE(fs::exists(p));
  }
  const ProgramRun failed = run_program({"false"}, dir);
  CHECK_FALSE(failed.ok);
  CHECK(failed.problem == "false exited with status 1");
  const ProgramRun missing = run_program({"caliber-no-such-program"}, dir);
  CHECK_FALSE(missing.ok);
  CHECK_THAT(missing.problem, Catch::StartsWith("cannot run caliber-no-such-program in ") &&
                                  Catch::Contains("No such file or directory"));
  // The child's output goes to the log in its folder.
  CHECK(run_program({"echo", "hello"}, dir, "out.log").ok);
  CHECK(read_text(dir / "out.log") == "hello\n");
  CHECK(gnuplot_string("it's") == "'it''s'");
  CHECK(gnuplot_string("two\nlines") == "'two lines'");
}

TEST_CASE("gnuplot plots in a folder whose name would break a shell command", "[outputs][plot]") {
  if (!gnuplot_available()) {
    WARN("gnuplot is not installed: the plot half of this test is skipped");
    return;
  }
  const fs::path root = scratch_dir("gnuplot");
  const fs::path dir = root / kHostileName;
  fs::create_directories(dir);
  const fs::path cwd = fs::current_path();
  fs::remove(cwd / "INJECTED");
  write_text_file(dir / "data.csv", "x,y\n0,0\n1,1\n2,4\n");
  write_text_file(dir / "p.gp",
                  "set datafile separator ','\nset terminal pngcairo size 200,150\n"
                  "set output 'p.png'\nplot 'data.csv' skip 1 using 1:2 with lines\n");
  CHECK(run_gnuplot(dir / "p.gp"));
  CHECK(fs::file_size(dir / "p.png") > 100);
  CHECK_FALSE(fs::exists(dir / "gnuplot.log"));  // removed after a success
  for (const fs::path& p : {cwd / "INJECTED", root / "INJECTED", dir / "INJECTED"}) {
    CHECK_FALSE(fs::exists(p));
  }
  // A script gnuplot rejects: false, and its messages stay in the log.
  write_text_file(dir / "bad.gp", "plot 'no-such-file.csv'\n");
  CHECK_FALSE(run_gnuplot(dir / "bad.gp"));
  CHECK_THAT(read_text(dir / "gnuplot.log"), Catch::Contains("no-such-file.csv"));
}

TEST_CASE("A write that fails stops with the file named and leaves no partial file",
          "[outputs][files]") {
  const fs::path dir = scratch_dir("failed-writes");
  // A folder nobody may write into (root may write anywhere: then a sysfs folder, which refuses
  // new files to root as well).
  const fs::path locked = dir / "read-only";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const fs::path target = access(locked.c_str(), W_OK) == 0 ? fs::path("/sys/caliber-test.csv")
                                                            : locked / "summary.csv";
  const std::string e = error_of([&] { write_text_file(target, "a,b\n"); });
  CHECK_THAT(e, Catch::StartsWith(target.string() + ": cannot create the file: ") &&
                    Catch::Contains("ermission denied"));
  CHECK_FALSE(fs::exists(target));
  fs::permissions(locked, fs::perms::owner_all);
  // A full device: the data are refused when they reach it (at the flush or the close).
  CHECK_THROWS_WITH(write_text_file("/dev/full", std::string(100000, 'x')),
                    "/dev/full: cannot write: No space left on device");
  CHECK(fs::is_character_file("/dev/full"));  // the device is not taken for a partial file
  OutputFile full("/dev/full");
  CHECK_THROWS_AS(
      [&] {
        full.write("x");
        full.close();
      }(),
      OutputError);
  // An output folder where a file is in the way.
  write_text_file(dir / "plain", "x");
  CHECK_THROWS_WITH(
      make_output_dir(dir / "plain"),
      Catch::StartsWith((dir / "plain").string() + ": cannot create the output directory"));
  CHECK_THROWS_AS(write_text_file(dir / "plain" / "inside.csv", "x"), OutputError);
}

TEST_CASE("Appending to a file keeps what it held", "[outputs][files]") {
  const fs::path dir = scratch_dir("append");
  write_text_file(dir / "log.csv", "a\n");
  OutputFile more(dir / "log.csv", OutputFile::Mode::append);
  more.write("b\n");
  more.flush();
  more.write("c\n");
  more.close();
  CHECK(read_text(dir / "log.csv") == "a\nb\nc\n");
  CHECK_THROWS_WITH(more.write("d"),
                    (dir / "log.csv").string() + ": cannot write: the file is closed");
}
