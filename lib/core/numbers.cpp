#include "lib/core/numbers.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "lib/core/errors.hpp"

namespace caliber {

std::string TextLocation::describe() const {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on ":" + std::to_string(n).
  std::string s = file;
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
    if (column > 0) {
      s.push_back(':');
      s.append(std::to_string(column));
    }
  }
  return s;
}

std::string_view trim_blanks(std::string_view s) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::optional<double> try_parse_number(std::string_view text) {
  std::string_view s = trim_blanks(text);
  if (s.empty()) return std::nullopt;
  // std::from_chars takes neither a leading '+' nor words such as "inf" or "nan" in a way we
  // want: a sign is stripped here and anything but digits, '.', 'e'/'E' and signs rejected.
  bool negative = false;
  if (s.front() == '+' || s.front() == '-') {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '.')) {
    return std::nullopt;
  }
  for (char c : s) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '+' || c == '-')) {
      return std::nullopt;
    }
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return negative ? -value : value;
}

double parse_number(std::string_view text, const TextLocation& where, std::string_view what) {
  if (const auto v = try_parse_number(text)) return *v;
  throw InputError(where.describe() + ": expected " + std::string(what) + ", got '" +
                   std::string(trim_blanks(text)) + "'");
}

std::int64_t parse_integer(std::string_view text, const TextLocation& where, std::int64_t min,
                           std::int64_t max, std::string_view what) {
  std::string_view s = trim_blanks(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  const bool ok = !s.empty() && ec == std::errc() && end == s.data() + s.size();
  if (!ok || value < min || value > max) {
    throw InputError(where.describe() + ": expected " + std::string(what) + " from " +
                     std::to_string(min) + " to " + std::to_string(max) + ", got '" +
                     std::string(trim_blanks(text)) + "'");
  }
  return value;
}

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), end);
}

std::string format_fixed(const char* format, double x) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), format, x);
  std::string out(buf.data());
  // A value that rounds to zero is printed without a sign ("-0.000" reads as a violation).
  const std::size_t minus = out.find('-');
  if (minus != std::string::npos && out.find_first_of("123456789", minus) == std::string::npos &&
      std::isfinite(x)) {
    if (std::string_view(format).find('+') != std::string_view::npos) {
      out[minus] = '+';  // "%+.2f": the sign of a positive zero
    } else if (minus > 0 && out[minus - 1] == ' ') {
      out[minus] = ' ';  // a padded field ("%7.3f") keeps its width
    } else {
      out.erase(minus, 1);
    }
  }
  return out;
}

}  // namespace caliber
