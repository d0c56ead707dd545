#include "lib/io/thrust_csv.hpp"

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/text_lines.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace {

using Limits = MotorFileLimits;

// The unit written in "(unit)" or "[unit]" inside a header cell, or empty.
std::string_view unit_in(std::string_view cell) {
  for (const auto& [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
    const auto a = cell.find(open);
    if (a == std::string_view::npos) continue;
    const auto b = cell.find(close, a + 1);
    if (b == std::string_view::npos) continue;
    return trim_blanks(cell.substr(a + 1, b - a - 1));
  }
  return {};
}

double header_unit(const TextField& cell, Quantity q, const TextLocation& where) {
  const std::string_view unit = unit_in(cell.text);
  if (unit.empty()) return 1.0;
  try {
    return unit_factor(unit, q);
  } catch (const InputError& e) {
    throw InputError(where.describe() + ": column " + quoted(cell.text) + ": " + e.what());
  }
}

}  // namespace

MotorFile parse_thrust_csv(std::string_view text, const std::string& source) {
  MotorFile m;
  m.format = MotorFormat::thrust_csv;
  m.source = source;
  bool first = true;
  double time_factor = 1.0, thrust_factor = 1.0;
  int last_line = 0;
  for (const TextLine& l : split_lines(text)) {
    const std::string_view line = trim_blanks(l.text);
    if (line.empty() || line.front() == '#') continue;
    if (line.find(';') != std::string_view::npos) {
      throw InputError(TextLocation{source, l.number, 0}.describe() +
                       ": a ';' in a thrust CSV: expected two columns 'time,thrust' separated "
                       "by ',' with '.' as the decimal point, found " +
                       quoted(line));
    }
    bool balanced = true;
    const auto cells = split_csv_fields(l.text, balanced);
    if (!balanced) {
      throw InputError(TextLocation{source, l.number, 0}.describe() +
                       ": a quote is not closed in " + quoted(line));
    }
    if (cells.size() != 2) {
      throw InputError(TextLocation{source, l.number, 0}.describe() +
                       ": expected two columns 'time,thrust', found " +
                       std::to_string(cells.size()) + ": " + quoted(line));
    }
    const TextLocation t_at{source, l.number, cells[0].column};
    const TextLocation f_at{source, l.number, cells[1].column};
    if (first) {
      first = false;
      const bool t_text = !try_parse_number(cells[0].text);
      const bool f_text = !try_parse_number(cells[1].text);
      if (t_text && f_text) {
        // A header line: it may carry the units.
        time_factor = header_unit(cells[0], Quantity::time, t_at);
        thrust_factor = header_unit(cells[1], Quantity::force, f_at);
        m.line = l.number;
        continue;
      }
    }
    if (m.line == 0) m.line = l.number;
    const double t = time_factor * parse_number(cells[0].text, t_at, "a time");
    const double f = thrust_factor * parse_number(cells[1].text, f_at, "a thrust");
    // Ranges in SI, after the header's units.
    if (!(t >= 0.0 && t <= Limits::kMaxTime)) {
      throw InputError(t_at.describe() + ": expected a time from 0 to " +
                       format_number(Limits::kMaxTime) + " s, got " + quoted(cells[0].text));
    }
    if (!(f >= 0.0 && f <= Limits::kMaxThrust)) {
      throw InputError(f_at.describe() + ": expected a thrust from 0 to " +
                       format_number(Limits::kMaxThrust) + " N, got " + quoted(cells[1].text));
    }
    if (!m.points.empty() && !(t - m.points.back().time >= Limits::kMinTimeStep * (1.0 - 1e-9))) {
      throw InputError(t_at.describe() + ": time " + format_number(t) +
                       " s does not come after the previous row's " +
                       format_number(m.points.back().time) + " s (line " +
                       std::to_string(last_line) +
                       "); expected times increasing by at least 1e-06 s");
    }
    m.points.push_back({t, f});
    last_line = l.number;
  }
  if (m.points.size() < 2) {
    throw InputError(source + ":" + std::to_string(last_line > 0 ? last_line : 1) + ": " +
                     std::to_string(m.points.size()) +
                     " data row(s); expected a thrust curve of at least two 'time,thrust' rows");
  }
  if (!(m.total_impulse() > 0.0)) {
    throw InputError(source + ": the thrust curve delivers no impulse (every thrust is zero)");
  }
  m.notes.push_back(
      "a thrust CSV gives no designation, dimensions or masses: the propellant mass must come "
      "from the design file");
  return m;
}

}  // namespace caliber
