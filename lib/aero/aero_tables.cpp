#include "lib/aero/aero_tables.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/text_lines.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace {

constexpr const char* kFormat = "caliber-aero-tables 2";
constexpr const char* kFormat1 = "caliber-aero-tables 1";  // without the per-Mach slopes

void check_axis(const std::vector<double>& axis, const char* name) {
  if (axis.empty())
    throw InputError(std::string("aerodynamic tables: the ") + name + " axis is empty");
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) {
      throw InputError(std::string("aerodynamic tables: the ") + name +
                       " axis has a non-finite value");
    }
    if (i > 0 && !(axis[i] > axis[i - 1])) {
      throw InputError(std::string("aerodynamic tables: the ") + name +
                       " axis must be strictly increasing");
    }
  }
}

// Cell and weight on one axis, clamped at the ends. A NaN x gives the first cell with a NaN
// weight, so that whatever is interpolated with it is NaN (the search would leave the axis),
// also on a one-point axis, where the weight is otherwise unused (found by fuzz_aero_tables).
struct Bracket {
  std::size_t i;
  double w;
};

Bracket bracket(const std::vector<double>& axis, double x) {
  if (std::isnan(x)) return {0, x};
  if (axis.size() == 1 || x <= axis.front()) return {0, 0.0};
  if (x >= axis.back()) return {axis.size() - 2, 1.0};
  const auto it = std::upper_bound(axis.begin(), axis.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - axis.begin()) - 1;
  return {i, (x - axis[i]) / (axis[i + 1] - axis[i])};
}

std::string shortest(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : "nan";
}

}  // namespace

const std::array<const char*, kCoefficientCount>& coefficient_names() {
  static const std::array<const char*, kCoefficientCount> names{
      "CA",    "CA_q",  "CY",  "CY_p",  "CY_r",         "CN",  "CN_q",  "CN_alphadot", "CLL",
      "CLL_p", "CLL_r", "CLM", "CLM_q", "CLM_alphadot", "CLN", "CLN_p", "CLN_r"};
  return names;
}

AeroTables::AeroTables(std::vector<double> alpha, std::vector<double> beta,
                       std::vector<double> mach,
                       std::array<std::vector<double>, kCoefficientCount> values,
                       AeroReference reference, std::vector<double> power_on_ca_reduction,
                       std::vector<MachSlopes> slopes)
    : alpha_(std::move(alpha)),
      beta_(std::move(beta)),
      mach_(std::move(mach)),
      values_(std::move(values)),
      reference_(reference),
      ca_on_(std::move(power_on_ca_reduction)),
      slopes_(std::move(slopes)) {
  check_axis(alpha_, "alpha");
  check_axis(beta_, "beta");
  check_axis(mach_, "Mach");
  if (alpha_.size() < 2)
    throw InputError("aerodynamic tables: the alpha axis needs two points or more");
  const std::size_t n = alpha_.size() * beta_.size() * mach_.size();
  for (int c = 0; c < kCoefficientCount; ++c) {
    if (values_[c].size() != n) {
      throw InputError(std::string("aerodynamic tables: table ") + coefficient_names()[c] +
                       " has " + std::to_string(values_[c].size()) + " values for a grid of " +
                       std::to_string(n));
    }
  }
  if (!ca_on_.empty() && ca_on_.size() != mach_.size()) {
    throw InputError("aerodynamic tables: the power-on CA reduction needs one value per Mach");
  }
  if (!(reference_.area > 0.0 && reference_.length > 0.0 && reference_.lateral_length > 0.0)) {
    throw InputError("aerodynamic tables: reference area and lengths must be positive");
  }
  if (!slopes_.empty() && slopes_.size() != mach_.size()) {
    throw InputError("aerodynamic tables: the static slopes need one entry per Mach");
  }
  if (slopes_.empty()) {
    // The linear coefficient a of C = a alpha + b alpha |alpha| through the odd parts
    // (C(x) - C(-x)) / 2 at the two smallest positive alphas of the grid, at the beta nearest
    // 0: exact for a normal force that grows with sin^2 beyond the linear term (a plain
    // difference over the first cell would carry the cross-flow term into the slope).
    const Bracket b = bracket(beta_, 0.0);
    const std::size_t j = beta_.size() == 1 ? 0 : (b.w < 0.5 ? b.i : b.i + 1);
    std::vector<double> positive;
    for (double a : alpha_)
      if (a > 1e-9) positive.push_back(a);
    const std::size_t na = alpha_.size();
    slopes_.resize(mach_.size());
    for (std::size_t i = 0; i < mach_.size(); ++i) {
      // Multilinear in alpha at Mach node i and beta node j.
      auto value = [&](Coefficient c, double a) {
        const Bracket ab = bracket(alpha_, a);
        const double* v = values_[c].data() + (i * beta_.size() + j) * na;
        return v[ab.i] + ab.w * (v[ab.i + 1] - v[ab.i]);
      };
      auto slope = [&](Coefficient c) {
        if (positive.empty()) return 0.0;
        auto odd = [&](double a) {
          return a <= -alpha_.front() + 1e-12 ? 0.5 * (value(c, a) - value(c, -a))
                                              : value(c, a) - value(c, 0.0);
        };
        const double a1 = positive[0];
        if (positive.size() == 1) return odd(a1) / a1;
        const double a2 = positive[1];
        return (odd(a1) * a2 * a2 - odd(a2) * a1 * a1) / (a1 * a2 * (a2 - a1));
      };
      slopes_[i].cn_alpha = slope(kCN);
      slopes_[i].clm_alpha = slope(kCLM);
    }
  }
}

MachSlopes AeroTables::slopes(double mach) const {
  const Bracket m = bracket(mach_, mach);
  if (mach_.size() == 1) return slopes_[0];
  const MachSlopes& a = slopes_[m.i];
  const MachSlopes& b = slopes_[m.i + 1];
  return {a.cn_alpha + m.w * (b.cn_alpha - a.cn_alpha),
          a.clm_alpha + m.w * (b.clm_alpha - a.clm_alpha),
          a.cll_delta + m.w * (b.cll_delta - a.cll_delta)};
}

std::vector<double> default_mach_axis(double top) {
  static const double points[] = {0.05, 0.1, 0.2,  0.3, 0.4,  0.5, 0.6,  0.7, 0.8,
                                  0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.3,
                                  1.4,  1.5, 1.75, 2.0, 2.25, 2.5, 3.0,  3.5, 4.0};
  const double t = std::max(top, 2.0);
  std::vector<double> axis;
  for (double p : points) {
    axis.push_back(p);
    if (p >= t - 1e-12) break;
  }
  return axis;
}

CoefficientSet AeroTables::evaluate(double alpha, double beta, double mach,
                                    MachSlopes& slopes) const {
  // One cell search for all 17 tables, then trilinear weights (clamped outside the grid).
  const Bracket a = bracket(alpha_, alpha);
  const Bracket b = bracket(beta_, beta);
  const Bracket m = bracket(mach_, mach);
  const std::size_t na = alpha_.size(), nb = beta_.size();
  const std::size_t b1 = nb == 1 ? 0 : 1;
  const std::size_t m1 = mach_.size() == 1 ? 0 : 1;
  const std::size_t i000 = (m.i * nb + b.i) * na + a.i;
  const std::size_t i001 = i000 + 1;
  const std::size_t i010 = i000 + b1 * na;
  const std::size_t i011 = i010 + 1;
  const std::size_t i100 = i000 + m1 * nb * na;
  const std::size_t i101 = i100 + 1;
  const std::size_t i110 = i100 + b1 * na;
  const std::size_t i111 = i110 + 1;
  const double wa = a.w, wb = b.w, wm = m.w;
  const double w000 = (1 - wm) * (1 - wb) * (1 - wa), w001 = (1 - wm) * (1 - wb) * wa;
  const double w010 = (1 - wm) * wb * (1 - wa), w011 = (1 - wm) * wb * wa;
  const double w100 = wm * (1 - wb) * (1 - wa), w101 = wm * (1 - wb) * wa;
  const double w110 = wm * wb * (1 - wa), w111 = wm * wb * wa;
  const MachSlopes& s0 = slopes_[m.i];
  const MachSlopes& s1 = slopes_[m.i + m1];
  slopes = {s0.cn_alpha + wm * (s1.cn_alpha - s0.cn_alpha),
            s0.clm_alpha + wm * (s1.clm_alpha - s0.clm_alpha),
            s0.cll_delta + wm * (s1.cll_delta - s0.cll_delta)};
  CoefficientSet out{};
  for (int c = 0; c < kCoefficientCount; ++c) {
    const double* v = values_[c].data();
    out[c] = w000 * v[i000] + w001 * v[i001] + w010 * v[i010] + w011 * v[i011] + w100 * v[i100] +
             w101 * v[i101] + w110 * v[i110] + w111 * v[i111];
  }
  return out;
}

CoefficientSet AeroTables::evaluate(double alpha, double beta, double mach) const {
  MachSlopes unused;
  return evaluate(alpha, beta, mach, unused);
}

double AeroTables::power_on_ca_reduction(double mach) const {
  if (ca_on_.empty()) return 0.0;
  const Bracket m = bracket(mach_, mach);
  if (mach_.size() == 1) return ca_on_[0];
  return ca_on_[m.i] + m.w * (ca_on_[m.i + 1] - ca_on_[m.i]);
}

void AeroTables::write(const std::string& path, const std::string& provenance) const {
  std::ostringstream out;
  out << "# " << kFormat << "\n"
      << "# " << provenance << "\n"
      << "# reference_area_m2: " << shortest(reference_.area) << "\n"
      << "# reference_length_m: " << shortest(reference_.length) << "\n"
      << "# lateral_reference_length_m: " << shortest(reference_.lateral_length) << "\n"
      << "# moment_reference_m: " << shortest(reference_.moment_reference) << "\n"
      << "# Missile DATCOM conventions; angles in degrees; rate derivatives per radian of\n"
      << "# q c/(2V), alphadot c/(2V), p l/(2V), r l/(2V); dCA_power_on is subtracted from CA\n"
      << "# while the motor burns; CN_alpha0, CLM_alpha0 (per rad, at alpha = beta = 0) move the\n"
      << "# rate derivatives to the CG; CLL_delta is the rolling moment per rad of fin cant.\n";
  out << "mach,beta_deg,alpha_deg";
  for (const char* n : coefficient_names()) out << ',' << n;
  out << ",dCA_power_on,CN_alpha0,CLM_alpha0,CLL_delta\n";
  for (std::size_t i = 0; i < mach_.size(); ++i) {
    for (std::size_t j = 0; j < beta_.size(); ++j) {
      for (std::size_t k = 0; k < alpha_.size(); ++k) {
        out << shortest(mach_[i]) << ',' << shortest(rad_to_deg(beta_[j])) << ','
            << shortest(rad_to_deg(alpha_[k]));
        for (int c = 0; c < kCoefficientCount; ++c) {
          out << ',' << shortest(at(static_cast<Coefficient>(c), i, j, k));
        }
        out << ',' << shortest(ca_on_.empty() ? 0.0 : ca_on_[i]) << ','
            << shortest(slopes_[i].cn_alpha) << ',' << shortest(slopes_[i].clm_alpha) << ','
            << shortest(slopes_[i].cll_delta) << '\n';
      }
    }
  }
  std::ofstream file(path, std::ios::binary);
  file << out.str();
  file.close();  // the data reach the file (or fail: a full disk, a file-size limit) here
  if (!file) throw OutputError(path + ": cannot write the aerodynamic tables");
}

AeroTables AeroTables::read(const std::string& path) {
  return parse(read_text_file(path, "aerodynamic tables"), path);
}

AeroTables AeroTables::parse(std::string_view text, const std::string& source) {
  const std::vector<TextLine> lines = split_lines(text);
  auto fail = [&](int line, int column, const std::string& what) -> void {
    throw InputError(TextLocation{source, line, column}.describe() + ": " + what);
  };
  // Reference lines "# key: value", each required once.
  struct RefKey {
    const char* key;
    double* target;
    int line;
  };
  AeroReference ref;
  std::array<RefKey, 4> keys{RefKey{"reference_area_m2", &ref.area, 0},
                             RefKey{"reference_length_m", &ref.length, 0},
                             RefKey{"lateral_reference_length_m", &ref.lateral_length, 0},
                             RefKey{"moment_reference_m", &ref.moment_reference, 0}};
  bool format_seen = false;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const std::string_view l = trim_blanks(lines[i].text);
    if (l.empty()) continue;
    if (l.front() != '#') break;
    const std::string_view body = trim_blanks(l.substr(1));
    if (body == kFormat || body == kFormat1) format_seen = true;
    const auto colon = body.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view key = trim_blanks(body.substr(0, colon));
    for (RefKey& k : keys) {
      if (key != k.key) continue;
      if (k.line > 0) {
        fail(lines[i].number, 0,
             std::string(k.key) + " is given twice (first at line " + std::to_string(k.line) +
                 "); expected it once");
      }
      const std::string_view value = body.substr(colon + 1);
      const int column = static_cast<int>(value.data() - lines[i].text.data()) + 1;
      const bool positive = k.target != &ref.moment_reference;
      // The moment reference is a station aft of the nose tip (any finite value); areas and
      // lengths are positive.
      *k.target = positive ? parse_number_in(value, {source, lines[i].number, column},
                                             std::string("a positive ") + k.key, 0.0, 1e6, true)
                           : parse_number_in(value, {source, lines[i].number, column},
                                             std::string("a station ") + k.key, -1e6, 1e6);
      k.line = lines[i].number;
    }
  }
  if (!format_seen) {
    fail(i < lines.size() ? lines[i].number : 1, 0,
         std::string("not a caliber table file: expected a '# ") + kFormat +
             "' line among the comment lines before the header");
  }
  for (const RefKey& k : keys) {
    if (k.line == 0) {
      fail(i < lines.size() ? lines[i].number : 1, 0,
           std::string("the comment line '# ") + k.key +
               ": <value>' is missing; expected all four reference quantities before the "
               "header");
    }
  }
  if (i >= lines.size()) fail(lines.empty() ? 1 : lines.back().number, 0, "no header line");

  // The header: columns by name.
  const int header_line = lines[i].number;
  bool balanced = true;
  const auto header = split_csv_fields(lines[i].text, balanced);
  if (!balanced) fail(header_line, 0, "a quote is not closed in the header");
  constexpr int kMach = kCoefficientCount, kBeta = kCoefficientCount + 1,
                kAlpha = kCoefficientCount + 2, kPowerOn = kCoefficientCount + 3,
                kCnAlpha0 = kCoefficientCount + 4, kClmAlpha0 = kCoefficientCount + 5,
                kCllDelta = kCoefficientCount + 6;
  std::array<int, kCoefficientCount + 7> column_of;
  column_of.fill(-1);
  auto name_of = [&](int slot) -> std::string {
    if (slot < kCoefficientCount) return coefficient_names()[slot];
    if (slot == kMach) return "mach";
    if (slot == kBeta) return "beta_deg";
    if (slot == kAlpha) return "alpha_deg";
    if (slot == kCnAlpha0) return "CN_alpha0";
    if (slot == kClmAlpha0) return "CLM_alpha0";
    if (slot == kCllDelta) return "CLL_delta";
    return "dCA_power_on";
  };
  for (std::size_t c = 0; c < header.size(); ++c) {
    int slot = -1;
    for (int s = 0; s < static_cast<int>(column_of.size()); ++s) {
      if (header[c].text == name_of(s)) slot = s;
    }
    if (slot < 0) {
      std::string known;
      for (int s = 0; s < static_cast<int>(column_of.size()); ++s) {
        known += (known.empty() ? "" : ", ") + name_of(s);
      }
      fail(header_line, header[c].column,
           "unknown column " + quoted(header[c].text) + "; expected the columns " + known);
    }
    if (column_of[static_cast<std::size_t>(slot)] >= 0) {
      fail(header_line, header[c].column,
           "the column " + quoted(header[c].text) + " appears twice; expected each once");
    }
    column_of[static_cast<std::size_t>(slot)] = static_cast<int>(c);
  }
  for (int s = 0; s < kPowerOn; ++s) {
    if (column_of[static_cast<std::size_t>(s)] < 0) {
      fail(header_line, 0, "the header lacks the column '" + name_of(s) + "'");
    }
  }
  const bool have_power_on = column_of[kPowerOn] >= 0;
  // Format 2 adds the per-Mach static slopes (all three or none); a format-1 file has none and
  // the tables derive them from CN and CLM.
  const int slope_columns =
      (column_of[kCnAlpha0] >= 0) + (column_of[kClmAlpha0] >= 0) + (column_of[kCllDelta] >= 0);
  if (slope_columns != 0 && slope_columns != 3) {
    fail(header_line, 0,
         "give all three of CN_alpha0, CLM_alpha0 and CLL_delta, or none (format 1)");
  }
  const bool have_slopes = slope_columns == 3;
  // Far beyond any coefficient (DATCOM's largest damping derivatives are O(1e3)); the bound
  // keeps the interpolation of 8 corners finite whatever the file holds.
  constexpr double kMaxValue = 1e6;

  struct Row {
    double mach, beta, alpha;
    std::array<double, kCoefficientCount + 4> v;  // coefficients, dCA_power_on, the slopes
    int line;
  };
  std::vector<Row> rows;
  for (++i; i < lines.size(); ++i) {
    const std::string_view l = trim_blanks(lines[i].text);
    if (l.empty()) continue;
    const int n = lines[i].number;
    if (l.front() == '#') fail(n, 1, "a comment line among the table rows; expected data rows");
    const auto cells = split_csv_fields(lines[i].text, balanced);
    if (!balanced) fail(n, 0, "a quote is not closed");
    if (cells.size() != header.size()) {
      fail(n, 0,
           "expected " + std::to_string(header.size()) + " columns as in the header, found " +
               std::to_string(cells.size()));
    }
    auto cell = [&](int slot) {
      const TextField& f =
          cells[static_cast<std::size_t>(column_of[static_cast<std::size_t>(slot)])];
      return std::pair{f.text, TextLocation{source, n, f.column}};
    };
    Row r{};
    r.line = n;
    {
      const auto [t, at] = cell(kMach);
      r.mach = parse_number_in(t, at, "a Mach number (mach)", 0.0, 100.0);
    }
    {
      const auto [t, at] = cell(kBeta);
      r.beta = deg_to_rad(parse_number_in(t, at, "a sideslip in deg (beta_deg)", -180.0, 180.0));
    }
    {
      const auto [t, at] = cell(kAlpha);
      r.alpha = deg_to_rad(
          parse_number_in(t, at, "an angle of attack in deg (alpha_deg)", -180.0, 180.0));
    }
    for (int c = 0; c < kCoefficientCount; ++c) {
      const auto [t, at] = cell(c);
      r.v[static_cast<std::size_t>(c)] =
          parse_number_in(t, at, std::string("a coefficient (") + coefficient_names()[c] + ")",
                          -kMaxValue, kMaxValue);
    }
    if (have_power_on) {
      const auto [t, at] = cell(kPowerOn);
      r.v[kCoefficientCount] =
          parse_number_in(t, at, "a coefficient (dCA_power_on)", -kMaxValue, kMaxValue);
    }
    for (int q = 0; have_slopes && q < 3; ++q) {
      const int slot = kCnAlpha0 + q;
      const auto [t, at] = cell(slot);
      r.v[static_cast<std::size_t>(kCoefficientCount + 1 + q)] =
          parse_number_in(t, at, "a slope (" + name_of(slot) + ")", -kMaxValue, kMaxValue);
    }
    rows.push_back(r);
  }
  if (rows.empty()) fail(header_line, 0, "a header but no table rows");
  auto unique_sorted = [&](auto field) {
    std::vector<double> axis;
    for (const Row& r : rows) axis.push_back(field(r));
    std::sort(axis.begin(), axis.end());
    axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
    return axis;
  };
  const auto mach = unique_sorted([](const Row& r) { return r.mach; });
  const auto beta = unique_sorted([](const Row& r) { return r.beta; });
  const auto alpha = unique_sorted([](const Row& r) { return r.alpha; });
  // Each axis has at most rows.size() points: the product is checked without overflow.
  const bool rectangular = mach.size() * beta.size() <= rows.size() &&
                           mach.size() * beta.size() * alpha.size() == rows.size();
  if (!rectangular) {
    throw InputError(source + ": the rows do not fill a rectangular grid (" +
                     std::to_string(rows.size()) + " rows for " + std::to_string(mach.size()) +
                     " Mach x " + std::to_string(beta.size()) + " beta x " +
                     std::to_string(alpha.size()) + " alpha)");
  }
  const std::size_t n = rows.size();
  std::array<std::vector<double>, kCoefficientCount> values;
  for (auto& t : values) t.assign(n, 0.0);
  std::vector<int> line_at(n, 0);
  std::vector<double> ca_on(mach.size(), 0.0);
  std::vector<int> ca_on_line(mach.size(), 0);
  std::vector<MachSlopes> slopes(have_slopes ? mach.size() : 0);
  auto index = [](const std::vector<double>& axis, double x) {
    return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), x) - axis.begin());
  };
  for (const Row& r : rows) {
    const std::size_t im = index(mach, r.mach), j = index(beta, r.beta), k = index(alpha, r.alpha);
    const std::size_t at = (im * beta.size() + j) * alpha.size() + k;
    if (line_at[at] > 0) {
      fail(r.line, 0,
           "the grid point (mach " + format_number(r.mach) + ", beta " +
               format_number(rad_to_deg(r.beta)) + " deg, alpha " +
               format_number(rad_to_deg(r.alpha)) + " deg) was given at line " +
               std::to_string(line_at[at]) + " already; expected each point once");
    }
    line_at[at] = r.line;
    for (int c = 0; c < kCoefficientCount; ++c) values[c][at] = r.v[static_cast<std::size_t>(c)];
    if (ca_on_line[im] > 0 && ca_on[im] != r.v[kCoefficientCount]) {
      fail(r.line, 0,
           "dCA_power_on differs from line " + std::to_string(ca_on_line[im]) + " at mach " +
               format_number(r.mach) + "; expected one value per Mach number");
    }
    ca_on[im] = r.v[kCoefficientCount];
    ca_on_line[im] = r.line;
    if (have_slopes) {
      slopes[im] = {r.v[kCoefficientCount + 1], r.v[kCoefficientCount + 2],
                    r.v[kCoefficientCount + 3]};
    }
  }
  try {
    return AeroTables(alpha, beta, mach, std::move(values), ref,
                      have_power_on ? ca_on : std::vector<double>{}, std::move(slopes));
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace caliber
