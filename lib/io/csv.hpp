#pragma once
// The one CSV writer and reader of caliber. Quoting as RFC 4180 has it: fields are separated
// by commas; a field holding a comma, a double quote or a line break is enclosed in double
// quotes, its double quotes doubled. caliber writes LF line ends (gnuplot and spreadsheets
// take them) and reads LF and CRLF. Numbers are written in the shortest text that reads back
// exactly (format_number) and read by parse_number, so that a malformed number is reported
// with its file, line and column.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "lib/core/numbers.hpp"

namespace caliber {

/// A field as RFC 4180 writes it: as it is, or in double quotes (quotes doubled) when it holds
/// a comma, a double quote, CR or LF.
std::string csv_field(std::string_view text);

/// Builds CSV text row by row. Numbers through format_number ("nan" and "inf" as words).
class CsvWriter {
 public:
  CsvWriter& text(std::string_view value);    ///< quoted when it needs to be
  CsvWriter& quoted(std::string_view value);  ///< always in double quotes
  CsvWriter& number(double value);
  CsvWriter& integer(long long value);
  CsvWriter& empty();  ///< an empty field
  /// Several number fields.
  CsvWriter& numbers(std::initializer_list<double> values);
  CsvWriter& numbers(const std::vector<double>& values);
  /// A whole header row (the row is ended).
  CsvWriter& header(std::initializer_list<std::string_view> names);
  CsvWriter& header(const std::vector<std::string>& names);
  /// Ends the row (LF).
  CsvWriter& end_row();
  /// An empty line between data blocks (gnuplot's scan separator); not an RFC 4180 record.
  CsvWriter& blank_line();

  const std::string& str() const { return out_; }
  /// The text so far, leaving the writer empty (for files written as rows come).
  std::string take();

 private:
  void separate();
  std::string out_;
  bool row_open_ = false;
};

/// One field read: its text (quotes removed) and where it starts.
struct CsvField {
  std::string text;
  TextLocation where;
  bool quoted = false;
};

/// One record (row) read.
struct CsvRecord {
  std::vector<CsvField> fields;
  int line = 0;            ///< line of its first field
  bool terminated = true;  ///< ended by a line break (false: the text ended inside it)
};

struct CsvReadOptions {
  /// Empty lines (gnuplot's block separators) are skipped; otherwise each is a record with one
  /// empty field.
  bool skip_blank_lines = true;
  /// A last record cut off inside a quoted field (a file interrupted while being written) comes
  /// back with terminated = false instead of being an error.
  bool allow_cut_last_record = false;
  /// Line number of the text's first line (a piece of a longer file).
  int first_line = 1;
};

/// Parses CSV text; `file` names it in messages. Throws InputError with file:line:column for
/// text that is not RFC 4180 CSV (a double quote inside an unquoted field, text after a
/// closing quote, a quoted field that is never closed).
std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& file,
                                 const CsvReadOptions& options = {});

/// Reads and parses a file; throws InputError when it cannot be read.
std::vector<CsvRecord> read_csv_file(const std::filesystem::path& path,
                                     const CsvReadOptions& options = {});

/// Reads a CSV file one record at a time, in memory that does not grow with the file (a
/// Monte Carlo's samples.csv may hold millions of rows). Records, locations and errors are
/// those of read_csv_file.
class CsvFileReader {
 public:
  /// Throws InputError when the file cannot be opened.
  CsvFileReader(const std::filesystem::path& path, const CsvReadOptions& options = {});
  /// The next record; false at the end of the file. Throws InputError as parse_csv does, and
  /// when the file cannot be read.
  bool next(CsvRecord& record);

 private:
  std::ifstream in_;
  std::string file_;
  CsvReadOptions options_;
  int line_ = 1;  ///< of the next line to read
  std::string text_, more_;
};

/// The field as a finite number; InputError "file:line:column: expected <what>, got '...'".
double csv_number(const CsvField& field, std::string_view what = "a number");

/// The same, with "nan" read as NaN (what caliber writes for a value that does not exist).
double csv_number_or_nan(const CsvField& field, std::string_view what = "a number or nan");

/// Throws InputError "file:line: expected <n> fields (<what>), got <m>" unless the record
/// has exactly n fields.
void require_field_count(const CsvRecord& record, std::size_t n, std::string_view what);

}  // namespace caliber
