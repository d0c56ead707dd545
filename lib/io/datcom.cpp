#include "lib/io/datcom.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "lib/aero/geometry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/text_lines.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace {

// A printed cell: a number ("-0.123", ".20", "-.0446", "1.2E+03"), or an overflow marker
// (stars, "*NT*" = not trimmed), which DATCOM prints where it computed nothing.
struct Printed {
  bool ok = false;        // a number or a marker
  bool overflow = false;  // a marker: no value
  double value = NAN;
};

Printed printed(std::string_view t) {
  if (!t.empty() && t.find_first_not_of('*') == std::string_view::npos) return {true, true, NAN};
  if (t == "*NT*") return {true, true, NAN};
  if (const auto v = try_parse_number(t)) return {true, false, *v};
  return {};
}

// DATCOM's fixed-width fields can touch when a large negative fills its field
// ("280.938-1932.169"): split a field before a sign that follows a digit or a point.
std::vector<TextField> row_fields(std::string_view line) {
  std::vector<TextField> out;
  for (const TextField& f : split_blank_fields(line)) {
    std::size_t start = 0;
    for (std::size_t k = 1; k < f.text.size(); ++k) {
      const char c = f.text[k], before = f.text[k - 1];
      if ((c == '-' || c == '+') &&
          (std::isdigit(static_cast<unsigned char>(before)) || before == '.')) {
        out.push_back({f.text.substr(start, k - start), f.column + static_cast<int>(start)});
        start = k;
      }
    }
    out.push_back({f.text.substr(start), f.column + static_cast<int>(start)});
  }
  return out;
}

bool is_banner(std::string_view s) {
  return !s.empty() && s[0] == '1' && s.find("MISSILE DATCOM") != std::string_view::npos;
}

// "KEY = value" on a page line: absent, a number, a marker or unreadable.
struct KeyValue {
  bool found = false;
  Printed value;
  int column = 0;
};

KeyValue value_after(std::string_view line, std::string_view key) {
  const auto pos = line.find(key);
  if (pos == std::string_view::npos) return {};
  const auto f = split_blank_fields(line.substr(pos + key.size()));
  if (f.size() < 2 || f[0].text != "=") return {};
  return {true, printed(f[1].text), static_cast<int>(pos + key.size()) + f[1].column};
}

enum class PageKind { other, static_coefficients, dynamic_pitch, dynamic_lateral };

const char* kind_name(PageKind k) {
  switch (k) {
    case PageKind::static_coefficients:
      return "static-coefficient";
    case PageKind::dynamic_pitch:
      return "pitch-damping";
    case PageKind::dynamic_lateral:
      return "yaw/roll-damping";
    case PageKind::other:
      break;
  }
  return "other";
}

struct Table {
  std::vector<std::string> columns;  // after ALPHA
  std::vector<double> alpha;         // [deg]
  std::vector<std::vector<double>> rows;
  std::vector<int> row_line;
  int header_line = 0;
  bool per_degree = false;
};

struct Page {
  int case_number = 0;
  int config_rank = -1;  // number of fin sets; 0 = body alone
  PageKind kind = PageKind::other;
  double mach = NAN, beta = 0.0, altitude = NAN;
  // Where a flight condition was unreadable (0: fine), checked when the page is used.
  int mach_line = 0, bad_mach_line = 0, bad_beta_line = 0, bad_altitude_line = 0;
  Table table;
  int line = 0;
};

int config_rank(std::string_view title) {
  if (title.find("BODY ALONE") != std::string_view::npos) return 0;
  if (title.find("SET 1 AND 2 AND 3 AND 4") != std::string_view::npos) return 4;
  if (title.find("SET 1 AND 2 AND 3") != std::string_view::npos) return 3;
  if (title.find("SET 1 AND 2") != std::string_view::npos) return 2;
  const auto plus = title.find("BODY + ");
  if (plus != std::string_view::npos && plus + 7 < title.size() &&
      std::isdigit(static_cast<unsigned char>(title[plus + 7]))) {
    return title[plus + 7] - '0';  // "BODY + n FIN SET(S)"
  }
  if (title.find("BODY-FIN SET") != std::string_view::npos) return 1;
  return -1;
}

// Reads the rows under a header "ALPHA c1 c2 ..." at line index i, up to the blank line (or
// page break) that ends the table. Every line before it must be a whole row: a row that cannot
// be read is an error, never the end of the table (a silently shortened table would shift or
// zero-fill the values of every later alpha).
Table read_table(const std::vector<TextLine>& lines, std::size_t& i, const std::string& source,
                 bool per_degree) {
  Table t;
  t.per_degree = per_degree;
  t.header_line = lines[i].number;
  const auto header = split_blank_fields(lines[i].text);
  for (std::size_t k = 1; k < header.size(); ++k) t.columns.emplace_back(header[k].text);
  std::string header_text = "ALPHA";
  for (const auto& c : t.columns) header_text += " " + c;
  ++i;
  while (i < lines.size() && trim_blanks(lines[i].text).empty()) ++i;  // blank after the header
  for (; i < lines.size(); ++i) {
    const std::string_view s = lines[i].text;
    if (trim_blanks(s).empty() || is_banner(s)) break;
    const auto f = row_fields(s);
    const int n = lines[i].number;
    if (f.size() != header.size()) {
      throw InputError(TextLocation{source, n, 0}.describe() + ": expected " +
                       std::to_string(header.size()) + " numbers in a row under '" + header_text +
                       "' (line " + std::to_string(t.header_line) + "), found " +
                       std::to_string(f.size()) + ": " + quoted(trim_blanks(s)));
    }
    const Printed a = printed(f[0].text);
    if (!a.ok || a.overflow || std::abs(a.value) > 180.0) {
      throw InputError(TextLocation{source, n, f[0].column}.describe() +
                       ": expected an angle of attack in deg (-180 to 180) at the start of a row "
                       "under '" +
                       header_text + "', got " + quoted(f[0].text));
    }
    std::vector<double> row;
    for (std::size_t k = 1; k < f.size(); ++k) {
      const Printed v = printed(f[k].text);
      if (!v.ok) {
        throw InputError(TextLocation{source, n, f[k].column}.describe() + ": expected a number (" +
                         t.columns[k - 1] + ") under '" + header_text + "', got " +
                         quoted(f[k].text));
      }
      row.push_back(v.value);
    }
    t.alpha.push_back(a.value);
    t.rows.push_back(std::move(row));
    t.row_line.push_back(n);
  }
  return t;
}

// The alphas of a page must be the grid's, row by row.
void check_alphas(const Page& p, const std::vector<double>& alpha_deg, const Page& first,
                  const std::string& source) {
  const Table& t = p.table;
  const std::string what = std::string("the ") + kind_name(p.kind) + " page of CASE " +
                           std::to_string(p.case_number) + " at Mach " + format_number(p.mach) +
                           " (line " + std::to_string(p.line) + ")";
  for (std::size_t k = 0; k < std::min(t.alpha.size(), alpha_deg.size()); ++k) {
    if (t.alpha[k] != alpha_deg[k]) {
      throw InputError(TextLocation{source, t.row_line[k], 0}.describe() + ": " + what +
                       " has alpha " + format_number(t.alpha[k]) + " deg in row " +
                       std::to_string(k + 1) + " where the grid (the static page at line " +
                       std::to_string(first.line) + ") has " + format_number(alpha_deg[k]) +
                       " deg; a row is missing, extra or garbled");
    }
  }
  if (t.alpha.size() != alpha_deg.size()) {
    const int at = t.row_line.empty() ? t.header_line : t.row_line.back();
    throw InputError(TextLocation{source, at, 0}.describe() + ": " + what + " has " +
                     std::to_string(t.alpha.size()) + " rows for the grid's " +
                     std::to_string(alpha_deg.size()) + " alphas (the static page at line " +
                     std::to_string(first.line) + "); a row is missing or extra");
  }
}

struct Reference {
  std::optional<double> sref, lref, latref, xcg;
  double length_unit = 0.3048;  // DIM, FT by default
};

// Reference quantities "KEY = number" from the echoed input deck (full precision, unlike the
// page headers). A number must end at a ',', '$' or blank: "SREF=0.01x7" is an error, not 0.01.
void read_reference(const std::vector<TextLine>& lines, const std::string& source, Reference& ref) {
  for (const TextLine& l : lines) {
    const std::string_view up = l.text;
    if (up.find("CASE INPUTS") != std::string_view::npos) break;
    for (const char* key : {"SREF", "LREF", "LATREF", "XCG"}) {
      const std::size_t key_size = std::strlen(key);
      for (std::size_t pos = up.find(key); pos != std::string_view::npos;
           pos = up.find(key, pos + 1)) {
        // Whole word: LREF inside LATREF does not count.
        if (pos > 0 && std::isalnum(static_cast<unsigned char>(up[pos - 1]))) continue;
        std::size_t q = pos + key_size;
        if (q < up.size() && std::isalnum(static_cast<unsigned char>(up[q]))) continue;
        while (q < up.size() && up[q] == ' ') ++q;
        if (q >= up.size() || up[q] != '=') continue;
        ++q;
        while (q < up.size() && up[q] == ' ') ++q;
        std::size_t e = q;
        while (e < up.size() && up[e] != ',' && up[e] != '$' && up[e] != ' ') ++e;
        // FORTRAN D exponents read as E.
        std::string number(up.substr(q, e - q));
        for (char& c : number) {
          if (c == 'D' || c == 'd') c = 'E';
        }
        const double v =
            parse_number(number, {source, l.number, static_cast<int>(q) + 1},
                         std::string("a number for ") + key + " in the echoed input deck");
        const std::string k(key);
        if (k == "SREF" && !ref.sref) ref.sref = v;
        if (k == "LREF" && !ref.lref) ref.lref = v;
        if (k == "LATREF" && !ref.latref) ref.latref = v;
        if (k == "XCG" && !ref.xcg) ref.xcg = v;
      }
    }
    const auto tk = split_blank_fields(up);
    for (std::size_t k = 0; k + 1 < tk.size(); ++k) {
      if (tk[k].text == "DIM") {
        if (tk[k + 1].text == "M") ref.length_unit = 1.0;
        if (tk[k + 1].text == "FT") ref.length_unit = 0.3048;
        if (tk[k + 1].text == "IN") ref.length_unit = 0.0254;
        if (tk[k + 1].text == "CM") ref.length_unit = 0.01;
      }
    }
  }
}

}  // namespace

DatcomImport parse_datcom_for006(std::string_view text, const std::string& source,
                                 double altitude) {
  const std::vector<TextLine> lines = split_lines(text);
  const std::string_view head = text.substr(0, std::min<std::size_t>(text.size(), 4000));
  if (head.find("DIGITAL DATCOM") != std::string_view::npos &&
      head.find("MISSILE DATCOM") == std::string_view::npos) {
    throw InputError(source +
                     ": this is Digital (aircraft) DATCOM output, not Missile DATCOM; "
                     "caliber reads Missile DATCOM for006.dat files");
  }
  if (head.find("MISSILE DATCOM") == std::string_view::npos) {
    throw InputError(source +
                     ":1: not a Missile DATCOM for006.dat (no '***** THE USAF AUTOMATED "
                     "MISSILE DATCOM' banner)");
  }
  struct {
    std::vector<std::string> notes;
    std::string revision;
    int cases = 0;
  } out;
  if (const auto r = head.find("REV "); r != std::string_view::npos) {
    std::size_t e = r + 4;
    while (e < head.size() && (std::isdigit(static_cast<unsigned char>(head[e])) || head[e] == '/'))
      ++e;
    out.revision = std::string(head.substr(r, e - r));
  }

  Reference ref;
  read_reference(lines, source, ref);

  // Pages start at the form feed '1' followed by the banner.
  std::vector<Page> pages;
  Page page;
  bool in_page = false;
  std::string_view title;
  auto keep_page = [&] {
    if (!in_page || page.kind == PageKind::other) return;
    // A page that is used must say where it is in the flight envelope.
    auto bad = [&](int line, const char* what) {
      throw InputError(TextLocation{source, line, 0}.describe() + ": the " + what +
                       " of the page at line " + std::to_string(page.line) +
                       " cannot be read; expected a number");
    };
    if (page.bad_mach_line) bad(page.bad_mach_line, "MACH NO");
    if (page.bad_beta_line) bad(page.bad_beta_line, "SIDESLIP");
    if (page.bad_altitude_line) bad(page.bad_altitude_line, "ALTITUDE");
    if (page.mach_line == 0) {
      throw InputError(TextLocation{source, page.line, 0}.describe() + ": the " +
                       kind_name(page.kind) + " page has no 'MACH NO = ...' line");
    }
    if (!(page.mach >= 0.0 && page.mach <= 100.0) || std::abs(page.beta) > 180.0 ||
        std::abs(page.altitude) > 1e7) {
      throw InputError(TextLocation{source, page.line, 0}.describe() + ": the " +
                       kind_name(page.kind) + " page's flight condition (MACH NO " +
                       format_number(page.mach) + ", SIDESLIP " + format_number(page.beta) +
                       ", ALTITUDE " + format_number(page.altitude) +
                       ") is out of range; expected Mach 0 to 100, |sideslip| <= 180 deg");
    }
    pages.push_back(page);
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view s = lines[i].text;
    if (is_banner(s)) {
      keep_page();
      page = Page{};
      page.line = lines[i].number;
      in_page = true;
      title = {};
      if (const auto c = s.find("CASE"); c != std::string_view::npos) {
        std::size_t q = c + 4;
        while (q < s.size() && s[q] == ' ') ++q;
        std::size_t e = q;
        while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
        if (e > q) {
          page.case_number = static_cast<int>(
              parse_integer(s.substr(q, e - q), {source, lines[i].number, static_cast<int>(q) + 1},
                            0, 2147483647, "a DATCOM case number"));
        }
      }
      continue;
    }
    if (!in_page) continue;
    if (s.find("STATIC AERODYNAMICS FOR") != std::string_view::npos ||
        (s.find("DYNAMIC DERIVATIVES") != std::string_view::npos &&
         s.find("(PER") == std::string_view::npos)) {
      title = s;
      page.config_rank = config_rank(s);
    }
    auto condition = [&](std::string_view key, double& target, int& bad_line, int* seen_line) {
      const KeyValue kv = value_after(s, key);
      if (!kv.found) return;
      if (!kv.value.ok || kv.value.overflow) {
        bad_line = lines[i].number;
        return;
      }
      target = kv.value.value;
      if (seen_line) *seen_line = lines[i].number;
    };
    condition("MACH NO", page.mach, page.bad_mach_line, &page.mach_line);
    condition("ALTITUDE", page.altitude, page.bad_altitude_line, nullptr);
    condition("SIDESLIP", page.beta, page.bad_beta_line, nullptr);
    const auto tk = split_blank_fields(s);
    if (!tk.empty() && tk[0].text == "ALPHA" && page.config_rank >= 0 &&
        page.table.columns.empty()) {
      const bool per_degree = [&] {
        for (std::size_t k = i; k-- > 0 && k + 4 > i;) {
          if (lines[k].text.find("PER DEGREE") != std::string_view::npos) return true;
          if (lines[k].text.find("PER RADIAN") != std::string_view::npos) return false;
        }
        return false;
      }();
      if (tk.size() > 1 && tk[1].text == "CN" && title.find("STATIC") != std::string_view::npos) {
        page.kind = PageKind::static_coefficients;
      } else if (tk.size() > 1 && tk[1].text == "CNQ") {
        page.kind = PageKind::dynamic_pitch;
      } else if (tk.size() > 1 && tk[1].text == "CYR") {
        page.kind = PageKind::dynamic_lateral;
      } else {
        continue;
      }
      std::size_t j = i;
      page.table = read_table(lines, j, source, per_degree);
      i = j - 1;
    }
  }
  keep_page();
  if (pages.empty()) throw InputError(source + ": no static-coefficient pages found");
  if (text.find("END OF JOB") == std::string_view::npos) {
    out.notes.push_back("the file has no '*** END OF JOB ***': DATCOM may have stopped early");
  }

  // Keep the configuration with the most fin sets on each (case, Mach).
  std::map<std::pair<int, double>, int> best_rank;
  for (const Page& p : pages) {
    auto& r = best_rank[{p.case_number, p.mach}];
    r = std::max(r, p.config_rank);
  }
  bool dropped_body_alone = false;
  std::vector<Page> kept;
  for (const Page& p : pages) {
    if (p.config_rank == best_rank[{p.case_number, p.mach}]) {
      kept.push_back(p);
    } else {
      dropped_body_alone = true;
    }
  }
  if (dropped_body_alone)
    out.notes.push_back("body-alone pages skipped: the full configuration is used");

  // Altitudes: choose the one closest to the requested.
  std::set<double> altitudes;
  for (const Page& p : kept) {
    if (!std::isnan(p.altitude)) altitudes.insert(p.altitude);
  }
  std::optional<double> chosen_alt;
  if (altitudes.size() > 1) {
    double best = *altitudes.begin();
    for (double a : altitudes) {
      if (std::abs(a * ref.length_unit - altitude) < std::abs(best * ref.length_unit - altitude))
        best = a;
    }
    chosen_alt = best;
    std::ostringstream n;
    n << altitudes.size() << " altitudes in the file: the cases at " << best * ref.length_unit
      << " m (nearest the site's " << altitude << " m) are used";
    out.notes.push_back(n.str());
  }
  std::vector<Page> use;
  for (const Page& p : kept) {
    if (!chosen_alt || p.altitude == *chosen_alt) use.push_back(p);
  }

  // Axes: betas of the cases, Mach numbers, DATCOM's alphas.
  std::set<double> betas, machs;
  std::map<double, int> case_of_beta;
  std::set<int> cases;
  for (const Page& p : use) {
    betas.insert(p.beta);
    machs.insert(p.mach);
    cases.insert(p.case_number);
    auto it = case_of_beta.find(p.beta);
    if (it == case_of_beta.end()) {
      case_of_beta[p.beta] = p.case_number;
    } else if (it->second != p.case_number && p.kind == PageKind::static_coefficients) {
      it->second = std::min(it->second, p.case_number);
    }
  }
  out.cases = static_cast<int>(cases.size());
  std::set<std::pair<int, double>> duplicates;
  for (const Page& p : use) {
    if (case_of_beta[p.beta] != p.case_number) duplicates.insert({p.case_number, p.beta});
  }
  if (!duplicates.empty()) {
    out.notes.push_back(
        "several cases share a sideslip (they differ in deflection or roll): the "
        "first case of each sideslip is used");
  }
  const Page* first_static = nullptr;
  for (const Page& p : use) {
    if (p.kind == PageKind::static_coefficients) {
      first_static = &p;
      break;
    }
  }
  if (!first_static) throw InputError(source + ": no static-coefficient page of the configuration");
  const std::vector<double> alpha_deg = first_static->table.alpha;
  if (alpha_deg.empty()) {
    throw InputError(TextLocation{source, first_static->table.header_line, 0}.describe() +
                     ": the static-coefficient table has no rows");
  }
  std::vector<double> alpha, beta, mach(machs.begin(), machs.end());
  for (double a : alpha_deg) alpha.push_back(deg_to_rad(a));
  for (double b : betas) beta.push_back(deg_to_rad(b));
  const double rate_beta =
      betas.count(0.0) ? 0.0
                       : *std::min_element(betas.begin(), betas.end(), [](double a, double b) {
                           return std::abs(a) < std::abs(b);
                         });
  if (betas.size() > 1) {
    std::ostringstream n;
    n << "rate derivatives taken from the beta = " << rate_beta
      << " deg case for every beta (DATCOM's are unreliable at beta != 0 near alpha = 0)";
    out.notes.push_back(n.str());
  }

  // The first page of each (case, Mach, kind).
  std::map<std::tuple<int, double, PageKind>, const Page*> page_of;
  for (const Page& p : use) page_of.emplace(std::tuple{p.case_number, p.mach, p.kind}, &p);
  auto find_page = [&](int case_number, double m, PageKind kind) -> const Page* {
    const auto it = page_of.find({case_number, m, kind});
    return it == page_of.end() ? nullptr : it->second;
  };
  auto column = [&](const Page& p, const std::string& name) -> std::size_t {
    for (std::size_t k = 0; k < p.table.columns.size(); ++k) {
      if (p.table.columns[k] == name) return k;
    }
    throw InputError(TextLocation{source, p.table.header_line, 0}.describe() + ": the " +
                     kind_name(p.kind) + " page lacks the " + name + " column");
  };
  auto value = [&](const Page& p, std::size_t k, const std::string& name) {
    const double x = p.table.rows[k][column(p, name)];
    if (std::isnan(x)) {
      throw InputError(TextLocation{source, p.table.row_line[k], 0}.describe() + ": " + name +
                       " at alpha " + format_number(p.table.alpha[k]) +
                       " deg is an overflow mark ('****'): DATCOM could not compute it");
    }
    // Far beyond any printed coefficient (the largest damping derivatives are O(1e3)); the
    // bound keeps the tables' interpolation finite whatever the file holds.
    if (std::abs(x) > 1e6) {
      throw InputError(TextLocation{source, p.table.row_line[k], 0}.describe() + ": " + name +
                       " = " + format_number(x) + " at alpha " + format_number(p.table.alpha[k]) +
                       " deg; expected a coefficient within +-1e6");
    }
    return x;
  };

  const std::size_t na = alpha.size(), nb = beta.size(), nm = mach.size();
  std::array<std::vector<double>, kCoefficientCount> v;
  for (auto& t : v) t.assign(na * nb * nm, 0.0);
  bool missing_dynamic = false;
  std::vector<std::string> holes;
  for (std::size_t i = 0; i < nm; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const double b_deg = *std::next(betas.begin(), static_cast<long>(j));
      const int c = case_of_beta[b_deg];
      const Page* st = find_page(c, mach[i], PageKind::static_coefficients);
      if (!st) {
        holes.push_back("Mach " + format_number(mach[i]) + " beta " + format_number(b_deg));
        continue;
      }
      check_alphas(*st, alpha_deg, *first_static, source);
      const Page* d1 = find_page(case_of_beta[rate_beta], mach[i], PageKind::dynamic_pitch);
      const Page* d2 = find_page(case_of_beta[rate_beta], mach[i], PageKind::dynamic_lateral);
      if (!d1 || !d2) missing_dynamic = true;
      if (d1) check_alphas(*d1, alpha_deg, *first_static, source);
      if (d2) check_alphas(*d2, alpha_deg, *first_static, source);
      for (std::size_t k = 0; k < na; ++k) {
        const std::size_t at = (i * nb + j) * na + k;
        v[kCN][at] = value(*st, k, "CN");
        v[kCLM][at] = value(*st, k, "CM");
        v[kCA][at] = value(*st, k, "CA");
        v[kCY][at] = value(*st, k, "CY");
        v[kCLN][at] = value(*st, k, "CLN");
        v[kCLL][at] = value(*st, k, "CLL");
        auto rate = [&](const Page* p, const std::string& name) {
          if (!p) return 0.0;  // no dynamic pages (DAMP off): said in a note
          const double x = value(*p, k, name);
          return p->table.per_degree ? x * 180.0 / kPi : x;  // stored per radian
        };
        v[kCNq][at] = rate(d1, "CNQ");
        v[kCLMq][at] = rate(d1, "CMQ");
        v[kCAq][at] = rate(d1, "CAQ");
        v[kCNad][at] = rate(d1, "CNAD");
        v[kCLMad][at] = rate(d1, "CMAD");
        v[kCYr][at] = rate(d2, "CYR");
        v[kCLNr][at] = rate(d2, "CLNR");
        v[kCLLr][at] = rate(d2, "CLLR");
        v[kCYp][at] = rate(d2, "CYP");
        v[kCLNp][at] = rate(d2, "CLNP");
        v[kCLLp][at] = rate(d2, "CLLP");
      }
    }
  }
  if (!holes.empty()) {
    std::string list;
    for (const auto& h : holes) list += (list.empty() ? "" : "; ") + h;
    throw InputError(source + ": the grid has holes (no static page for " + list + ")");
  }
  if (missing_dynamic) {
    out.notes.push_back(
        "no dynamic-derivative pages for some Mach numbers (DAMP was off): their "
        "damping tables are zero");
  }
  if (!ref.sref || !ref.lref || !ref.xcg) {
    throw InputError(source +
                     ": the echoed input deck lacks SREF, LREF or XCG; caliber needs the "
                     "reference quantities at full precision");
  }
  AeroReference r;
  const double u = ref.length_unit;
  r.area = *ref.sref * u * u;
  r.length = *ref.lref * u;
  r.lateral_length = ref.latref.value_or(*ref.lref) * u;
  r.moment_reference = *ref.xcg * u;
  try {
    return DatcomImport{AeroTables(alpha, beta, mach, std::move(v), r), out.notes, out.revision,
                        out.cases};
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

DatcomImport read_datcom_for006(const std::string& path, double altitude) {
  return parse_datcom_for006(read_text_file(path, "DATCOM output file"), path, altitude);
}

namespace {

// Card-image output: numbers always with a decimal point, lines wrapped before column 79.
class Deck {
 public:
  void card(const std::string& s) { out_ << s << "\n"; }
  void list(const std::string& name, const std::vector<double>& values, bool last = false) {
    std::string line = "   " + name + "=";
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string item = real(values[i]) + ",";
      if (line.size() + item.size() > 78) {
        out_ << line << "\n";
        line = "   " + name + "(" + std::to_string(i + 1) + ")=";
      }
      line += item;
    }
    if (last) line += "$";
    out_ << line << "\n";
  }
  void value(const std::string& name, double v, bool last = false) {
    out_ << "   " << name << "=" << real(v) << (last ? ",$" : ",") << "\n";
  }
  static std::string real(double v) {
    std::ostringstream s;
    s.precision(6);
    s << std::showpoint << v;
    std::string t = s.str();
    // Trim trailing zeros but keep the point (DATCOM reads every number as REAL).
    if (t.find('e') == std::string::npos) {
      while (t.size() > 2 && t.back() == '0' && t[t.size() - 2] != '.') t.pop_back();
    }
    return t;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

}  // namespace

std::string write_datcom_for005(const Config& c, const AeroGrid& grid, double x_ref) {
  const RocketConfig& r = c.rocket;
  const BodyGeometry b = make_body_geometry(r.airframe());
  std::vector<double> alphas;
  const std::size_t na = std::min<std::size_t>(20, grid.alpha.size());
  for (std::size_t i = 0; i < na; ++i) {
    alphas.push_back(
        rad_to_deg(grid.alpha[i * (grid.alpha.size() - 1) / std::max<std::size_t>(na - 1, 1)]));
  }
  Deck d;
  // DATCOM takes at most 20 Mach numbers a case: longer axes are split into blocks of 20,
  // each block one case per beta.
  for (std::size_t m0 = 0; m0 < grid.mach.size(); m0 += 20) {
    const std::vector<double> machs(
        grid.mach.begin() + static_cast<long>(m0),
        grid.mach.begin() + static_cast<long>(std::min(m0 + 20, grid.mach.size())));
    for (std::size_t j = 0; j < grid.beta.size(); ++j) {
      const double beta = rad_to_deg(grid.beta[j]);
      d.card("CASEID CALIBER " + c.name + " BETA " + Deck::real(beta));
      d.card(" $FLTCON");
      if (j == 0) {
        if (m0 == 0) {
          d.value("NALPHA", static_cast<double>(alphas.size()));
          d.list("ALPHA", alphas);
        }
        d.value("NMACH", static_cast<double>(machs.size()));
        d.list("MACH", machs);
        d.card("   ALT=" + std::to_string(machs.size()) + "*" + Deck::real(c.site.altitude) + ",");
        if (m0 == 0) d.value("PHI", 0.0);
      }
      d.value("BETA", beta, true);
      if (j == 0 && m0 == 0) {
        d.card(" $REFQ");
        d.value("XCG", x_ref);
        d.value("SREF", r.reference_area());
        d.value("LREF", r.diameter);
        d.value("LATREF", r.diameter);
        d.card("   BLAYER=TURB,$");
        d.card(" $AXIBOD");
        // Parametric noses DATCOM knows; others as a contour (NX stations of x, r).
        const NoseShape s = r.nose.shape;
        if (s == NoseShape::conical || s == NoseShape::ogive || s == NoseShape::von_karman ||
            s == NoseShape::power) {
          d.card(std::string("   TNOSE=") +
                 (s == NoseShape::conical ? "CONICAL"
                  : s == NoseShape::ogive ? "OGIVE"
                  : s == NoseShape::power ? "POWER"
                                          : "KARMAN") +
                 ",");
          if (s == NoseShape::power) d.value("POWER", r.nose.parameter);
          d.value("LNOSE", r.nose.length);
          d.value("DNOSE", r.diameter);
          d.value("LCENTR", r.length - r.nose.length - r.boattail_length);
          d.value("DCENTR", r.diameter);
          if (r.boattail_length > 0.0) {
            d.card("   TAFT=CONE,");
            d.value("LAFT", r.boattail_length);
            d.value("DAFT", r.boattail_aft_diameter);
          }
        } else {
          std::vector<double> x, rad;
          constexpr int stations = 15;
          for (int i = 0; i < stations; ++i) {
            const double xi =
                r.nose.length * std::pow(static_cast<double>(i) / (stations - 1), 1.5);
            x.push_back(xi);
            rad.push_back(b.radius_at(xi));
          }
          x.push_back(r.length - r.boattail_length);
          rad.push_back(b.radius);
          if (r.boattail_length > 0.0) {
            x.push_back(r.length);
            rad.push_back(b.aft_radius);
          }
          d.value("NX", static_cast<double>(x.size()));
          d.list("X", x);
          d.list("R", rad);
        }
        d.card("   DEXIT=0.,BASE=.FALSE.,$");
        // Every fin set, numbered from the nose aft as DATCOM requires (at most four).
        std::vector<FinSet> sets = r.airframe().fin_sets;
        std::stable_sort(sets.begin(), sets.end(),
                         [](const FinSet& x, const FinSet& y) { return x.position < y.position; });
        if (sets.size() > 4) {
          throw InputError("Missile DATCOM takes at most 4 fin sets; the rocket has " +
                           std::to_string(sets.size()));
        }
        for (std::size_t n = 0; n < sets.size(); ++n) {
          const FinGeometry f = make_fin_geometry(sets[n], MacIntegration::exact);
          const double r_root = b.radius_at(f.root_leading_edge + 0.5 * f.root_chord);
          d.card(" $FINSET" + std::to_string(n + 1));
          d.value("NPANEL", static_cast<double>(f.count));
          std::vector<double> phi;
          for (int i = 0; i < f.count; ++i)
            phi.push_back(rad_to_deg(f.roll_angle) + 360.0 * i / f.count);
          d.list("PHIF", phi);
          // Elliptical panels as five chord stations along the span.
          std::vector<double> y_st{0.0, 1.0};
          if (f.shape == FinShape::elliptical) y_st = {0.0, 0.25, 0.5, 0.75, 0.98};
          std::vector<double> xle, sspan, chord, zu, lm, lf;
          for (double eta : y_st) {
            const double y = eta * f.span;
            const double ch = std::max(f.chord(y), 1e-4);
            xle.push_back(f.root_leading_edge + f.leading_edge(y));
            sspan.push_back(r_root + y);
            chord.push_back(ch);
            // Flat plate: half-thickness over chord, a bevel as long as the thickness, flat
            // between.
            const double z = 0.5 * f.thickness / ch;
            zu.push_back(std::min(z, 0.1));
            lm.push_back(std::min(2 * z, 0.3));
            lf.push_back(std::max(1 - 4 * z, 0.4));
          }
          d.list("XLE", xle);
          d.list("SSPAN", sspan);
          d.list("CHORD", chord);
          d.card("   SECTYP=HEX,");
          d.list("ZUPPER", zu);
          d.list("LMAXU", lm);
          d.list("LFLATU", lf, true);
        }
        // Fin cant as panel deflections: the same DELTA on every panel of a set is a roll
        // (aileron) deflection in DATCOM's convention (the Javelin deck's aileron cases); the
        // sign follows DATCOM's panel convention, not caliber's cant sign: read CLL's sign from
        // DATCOM's output.
        for (std::size_t n = 0; n < sets.size(); ++n) {
          if (sets[n].cant == 0.0) continue;
          std::vector<double> delta(static_cast<std::size_t>(sets[n].count),
                                    rad_to_deg(sets[n].cant));
          d.card(" $DEFLCT");
          d.list("DELTA" + std::to_string(n + 1), delta, true);
        }
      }
      d.card("DIM M");
      d.card("DERIV RAD");
      d.card("DAMP");
      d.card("SAVE");
      d.card("NEXT CASE");
    }
  }
  return d.str();
}

}  // namespace caliber
