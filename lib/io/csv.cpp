#include "lib/io/csv.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "lib/core/errors.hpp"

namespace caliber {

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void CsvWriter::separate() {
  if (row_open_) out_ += ',';
  row_open_ = true;
}

CsvWriter& CsvWriter::text(std::string_view value) {
  separate();
  out_ += csv_field(value);
  return *this;
}

CsvWriter& CsvWriter::quoted(std::string_view value) {
  separate();
  out_ += '"';
  for (char c : value) {
    if (c == '"') out_ += '"';
    out_ += c;
  }
  out_ += '"';
  return *this;
}

CsvWriter& CsvWriter::number(double value) {
  separate();
  out_ += format_number(value);
  return *this;
}

CsvWriter& CsvWriter::integer(long long value) {
  separate();
  out_ += std::to_string(value);
  return *this;
}

CsvWriter& CsvWriter::empty() {
  separate();
  return *this;
}

CsvWriter& CsvWriter::numbers(std::initializer_list<double> values) {
  for (double v : values) number(v);
  return *this;
}

CsvWriter& CsvWriter::numbers(const std::vector<double>& values) {
  for (double v : values) number(v);
  return *this;
}

CsvWriter& CsvWriter::header(std::initializer_list<std::string_view> names) {
  for (std::string_view n : names) text(n);
  return end_row();
}

CsvWriter& CsvWriter::header(const std::vector<std::string>& names) {
  for (const std::string& n : names) text(n);
  return end_row();
}

CsvWriter& CsvWriter::end_row() {
  out_ += '\n';
  row_open_ = false;
  return *this;
}

CsvWriter& CsvWriter::blank_line() {
  if (row_open_) end_row();
  out_ += '\n';
  return *this;
}

std::string CsvWriter::take() {
  std::string s;
  s.swap(out_);
  return s;
}

std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& file,
                                 const CsvReadOptions& options) {
  std::vector<CsvRecord> records;
  const std::size_t n = text.size();
  std::size_t i = 0;
  int line = options.first_line, column = 1;
  // A UTF-8 byte-order mark is not data.
  if (line == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  auto here = [&] { return TextLocation{file, line, column}; };
  auto line_break_at = [&](std::size_t k) {
    return k < n && (text[k] == '\n' || (text[k] == '\r' && k + 1 < n && text[k + 1] == '\n'));
  };
  auto skip_line_break = [&] {
    i += text[i] == '\r' ? 2 : 1;
    ++line;
    column = 1;
  };
  while (i < n) {
    if (line_break_at(i)) {
      if (!options.skip_blank_lines) {
        records.push_back({{{"", here(), false}}, line, true});
      }
      skip_line_break();
      continue;
    }
    CsvRecord record;
    record.line = line;
    while (true) {
      CsvField field;
      field.where = here();
      if (i < n && text[i] == '"') {
        field.quoted = true;
        ++i;
        ++column;
        bool closed = false;
        while (i < n) {
          const char c = text[i];
          if (c == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              field.text += '"';
              i += 2;
              column += 2;
              continue;
            }
            ++i;
            ++column;
            closed = true;
            break;
          }
          field.text += c;
          ++i;
          if (c == '\n') {
            ++line;
            column = 1;
          } else {
            ++column;
          }
        }
        if (!closed) {
          if (options.allow_cut_last_record) {
            record.fields.push_back(std::move(field));
            record.terminated = false;
            records.push_back(std::move(record));
            return records;
          }
          throw InputError(field.where.describe() +
                           ": the double-quoted field is not closed before the end of the file");
        }
        if (i < n && text[i] != ',' && !line_break_at(i)) {
          throw InputError(here().describe() +
                           ": expected a comma or the end of the line after the closing double "
                           "quote, got '" +
                           std::string(1, text[i]) + "'");
        }
      } else {
        while (i < n && text[i] != ',' && !line_break_at(i)) {
          if (text[i] == '"') {
            throw InputError(here().describe() +
                             ": a double quote inside a field that does not start with one "
                             "(RFC 4180: such a field is enclosed in double quotes, its quotes "
                             "doubled)");
          }
          field.text += text[i];
          ++i;
          ++column;
        }
      }
      record.fields.push_back(std::move(field));
      if (i >= n) {
        record.terminated = false;
        break;
      }
      if (text[i] == ',') {
        ++i;
        ++column;
        continue;
      }
      skip_line_break();
      break;
    }
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<CsvRecord> read_csv_file(const std::filesystem::path& path,
                                     const CsvReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read the file");
  return parse_csv(text.str(), path.string(), options);
}

CsvFileReader::CsvFileReader(const std::filesystem::path& path, const CsvReadOptions& options)
    : in_(path, std::ios::binary), file_(path.string()), options_(options) {
  if (!in_) throw InputError(file_ + ": cannot open the file");
}

bool CsvFileReader::next(CsvRecord& record) {
  // A record is whole lines with an even count of double quotes (a quoted field may hold
  // line breaks; a doubled quote counts two); it is then parsed as its own text.
  while (true) {
    const int first = line_;
    text_.clear();
    std::size_t quotes = 0;
    bool ended = false;  // by a line break
    while (std::getline(in_, more_)) {
      ++line_;
      quotes += static_cast<std::size_t>(std::count(more_.begin(), more_.end(), '"'));
      text_ += more_;
      ended = !in_.eof();
      if (ended) text_ += '\n';
      if (quotes % 2 == 0 || !ended) break;
    }
    if (in_.bad()) throw InputError(file_ + ": cannot read the file");
    if (text_.empty()) return false;
    CsvReadOptions piece = options_;
    piece.first_line = first;
    std::vector<CsvRecord> records = parse_csv(text_, file_, piece);
    if (records.empty()) continue;  // a blank line, skipped
    record = std::move(records.front());
    return true;
  }
}

double csv_number(const CsvField& field, std::string_view what) {
  return parse_number(field.text, field.where, what);
}

double csv_number_or_nan(const CsvField& field, std::string_view what) {
  if (trim_blanks(field.text) == "nan") return std::numeric_limits<double>::quiet_NaN();
  return parse_number(field.text, field.where, what);
}

void require_field_count(const CsvRecord& record, std::size_t n, std::string_view what) {
  if (record.fields.size() == n) return;
  const TextLocation at{record.fields.empty() ? std::string() : record.fields.front().where.file,
                        record.line, 0};
  throw InputError(at.describe() + ": expected " + std::to_string(n) + " fields (" +
                   std::string(what) + "), got " + std::to_string(record.fields.size()));
}

}  // namespace caliber
