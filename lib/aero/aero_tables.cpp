#include "lib/aero/aero_tables.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace {

constexpr const char* kFormat = "caliber-aero-tables 1";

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

// Cell and weight on one axis, clamped at the ends.
struct Bracket {
  std::size_t i;
  double w;
};

Bracket bracket(const std::vector<double>& axis, double x) {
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
                       AeroReference reference, std::vector<double> power_on_ca_reduction)
    : alpha_(std::move(alpha)),
      beta_(std::move(beta)),
      mach_(std::move(mach)),
      values_(std::move(values)),
      reference_(reference),
      ca_on_(std::move(power_on_ca_reduction)) {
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
}

CoefficientSet AeroTables::evaluate(double alpha, double beta, double mach) const {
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
  CoefficientSet out{};
  for (int c = 0; c < kCoefficientCount; ++c) {
    const double* v = values_[c].data();
    out[c] = w000 * v[i000] + w001 * v[i001] + w010 * v[i010] + w011 * v[i011] + w100 * v[i100] +
             w101 * v[i101] + w110 * v[i110] + w111 * v[i111];
  }
  return out;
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
      << "# while the motor burns.\n";
  out << "mach,beta_deg,alpha_deg";
  for (const char* n : coefficient_names()) out << ',' << n;
  out << ",dCA_power_on\n";
  for (std::size_t i = 0; i < mach_.size(); ++i) {
    for (std::size_t j = 0; j < beta_.size(); ++j) {
      for (std::size_t k = 0; k < alpha_.size(); ++k) {
        out << shortest(mach_[i]) << ',' << shortest(rad_to_deg(beta_[j])) << ','
            << shortest(rad_to_deg(alpha_[k]));
        for (int c = 0; c < kCoefficientCount; ++c) {
          out << ',' << shortest(at(static_cast<Coefficient>(c), i, j, k));
        }
        out << ',' << shortest(ca_on_.empty() ? 0.0 : ca_on_[i]) << '\n';
      }
    }
  }
  std::ofstream file(path, std::ios::binary);
  file << out.str();
  file.close();  // the data reach the file (or fail: a full disk, a file-size limit) here
  if (!file) throw OutputError(path + ": cannot write the aerodynamic tables");
}

AeroTables AeroTables::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the aerodynamic tables");
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(path + ":" + std::to_string(line_no) + ": " + what);
  };
  AeroReference ref;
  bool format_seen = false, header_seen = false;
  struct Row {
    double mach, beta, alpha;
    std::array<double, kCoefficientCount + 1> v;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.find(kFormat) != std::string::npos) format_seen = true;
      auto value_of = [&](const std::string& key, double& target) {
        const auto pos = line.find(key + ":");
        if (pos != std::string::npos) target = std::stod(line.substr(pos + key.size() + 1));
      };
      value_of("reference_area_m2", ref.area);
      value_of("reference_length_m", ref.length);
      value_of("lateral_reference_length_m", ref.lateral_length);
      value_of("moment_reference_m", ref.moment_reference);
      continue;
    }
    if (!format_seen)
      fail(std::string("not a caliber table file: expected a '# ") + kFormat + "' line first");
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    Row r{};
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(cells, cell, ',')) {
      double x = 0.0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      if (ec != std::errc() || end != cell.data() + cell.size())
        fail("not a number: '" + cell + "'");
      v.push_back(x);
    }
    if (v.size() != 3 + kCoefficientCount + 1) {
      fail("expected " + std::to_string(3 + kCoefficientCount + 1) + " columns, found " +
           std::to_string(v.size()));
    }
    r.mach = v[0];
    r.beta = deg_to_rad(v[1]);
    r.alpha = deg_to_rad(v[2]);
    std::copy(v.begin() + 3, v.end(), r.v.begin());
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(path + ": no table rows");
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
  const std::size_t n = mach.size() * beta.size() * alpha.size();
  if (rows.size() != n) {
    throw InputError(path + ": the rows do not fill a rectangular grid (" +
                     std::to_string(rows.size()) + " rows for " + std::to_string(mach.size()) +
                     " Mach x " + std::to_string(beta.size()) + " beta x " +
                     std::to_string(alpha.size()) + " alpha)");
  }
  std::array<std::vector<double>, kCoefficientCount> values;
  for (auto& t : values) t.assign(n, NAN);
  std::vector<double> ca_on(mach.size(), 0.0);
  auto index = [](const std::vector<double>& axis, double x) {
    return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), x) - axis.begin());
  };
  for (const Row& r : rows) {
    const std::size_t i = index(mach, r.mach), j = index(beta, r.beta), k = index(alpha, r.alpha);
    const std::size_t at = (i * beta.size() + j) * alpha.size() + k;
    for (int c = 0; c < kCoefficientCount; ++c) values[c][at] = r.v[c];
    ca_on[i] = r.v[kCoefficientCount];
  }
  for (const auto& t : values) {
    for (double x : t) {
      if (std::isnan(x))
        throw InputError(path + ": a grid point appears twice and another is missing");
    }
  }
  return AeroTables(alpha, beta, mach, std::move(values), ref, ca_on);
}

}  // namespace caliber
