#include "lib/environment/turbulence.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/atmosphere.hpp"

namespace caliber {
namespace {

constexpr double kFoot = 0.3048;           // [m]
constexpr double kKnot = 1852.0 / 3600.0;  // [m/s]
constexpr double kVonKarmanA = 1.339;      // a / L of the von Karman forms (MIL-F-8785C)
constexpr double kTableStep = 1.0;         // [m] height step of the scale tables
constexpr std::uint64_t kStream = 0x54555242554C454Eull;  // "TURBULEN": the turbulence stream

// MIL-F-8785C Fig. 7: sigma [ft/s] of the medium/high-altitude turbulence against altitude
// [ft] for the seven probability-of-exceedance curves (as tabulated from the figure in
// JSBSim's FGWinds.cpp, which cites "Figure 7 from p. 49 of MIL-F-8785C").
constexpr std::array<double, 12> kFig7Altitude{500.0,   1750.0,  3750.0,  7500.0,
                                               15000.0, 25000.0, 35000.0, 45000.0,
                                               55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<double, 7> kFig7Probability{2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
constexpr std::array<std::array<double, 12>, 7> kFig7Sigma{{
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

int curve_index(double probability) {
  for (std::size_t i = 0; i < kFig7Probability.size(); ++i) {
    if (std::abs(probability - kFig7Probability[i]) <= 1e-9 * kFig7Probability[i])
      return static_cast<int>(i);
  }
  return -1;
}

// [ft/s] Fig. 7 sigma at an altitude [ft], linear between the tabulated altitudes, the end
// values held beyond them.
double fig7_sigma(int curve, double altitude_ft) {
  const auto& row = kFig7Sigma[static_cast<std::size_t>(curve)];
  if (!(altitude_ft > kFig7Altitude.front())) return row.front();
  if (altitude_ft >= kFig7Altitude.back()) return row.back();
  std::size_t i = 0;
  while (altitude_ft > kFig7Altitude[i + 1]) ++i;
  const double f = (altitude_ft - kFig7Altitude[i]) / (kFig7Altitude[i + 1] - kFig7Altitude[i]);
  return row[i] + f * (row[i + 1] - row[i]);
}

// sqrt(lambda/n) of a circulant embedding needs the eigenvalues, an FFT of the correlation;
// one iterative radix-2 FFT serves both that and the per-sample synthesis.
struct Fft {
  std::size_t n;
  std::vector<double> c, s;        // cos and -sin of 2 pi k / n, k < n/2
  std::vector<std::uint32_t> rev;  // bit-reversed indices

  explicit Fft(std::size_t size) : n(size), c(size / 2), s(size / 2), rev(size) {
    for (std::size_t k = 0; k < n / 2; ++k) {
      const double a = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(n);
      c[k] = std::cos(a);
      s[k] = -std::sin(a);
    }
    int bits = 0;
    while ((std::size_t{1} << bits) < n) ++bits;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t r = 0;
      for (int b = 0; b < bits; ++b)
        r |= static_cast<std::uint32_t>((i >> b) & 1u) << (bits - 1 - b);
      rev[i] = r;
    }
  }
};

void fft(const std::vector<double>& tc, const std::vector<double>& ts,
         const std::vector<std::uint32_t>& rev, double* re, double* im, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = rev[i];
    if (i < j) {
      std::swap(re[i], re[j]);
      std::swap(im[i], im[j]);
    }
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, stride = n / len;
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < half; ++k) {
        const double wr = tc[k * stride], wi = ts[k * stride];
        const std::size_t a = i + k, b = a + half;
        const double tr = wr * re[b] - wi * im[b];
        const double ti = wr * im[b] + wi * re[b];
        re[b] = re[a] - tr;
        im[b] = im[a] - ti;
        re[a] += tr;
        im[a] += ti;
      }
    }
  }
}

std::size_t next_power_of_two(std::size_t x) {
  std::size_t n = 1;
  while (n < x) n <<= 1;
  return n;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("turbulence: " + what);
}

}  // namespace

double turbulence_correlation(TurbulenceSpectrum spectrum, CorrelationForm form, double xi) {
  xi = std::abs(xi);
  if (spectrum == TurbulenceSpectrum::dryden) {
    return form == CorrelationForm::longitudinal ? std::exp(-xi) : (1.0 - 0.5 * xi) * std::exp(-xi);
  }
  if (xi == 0.0) return 1.0;
  const double y = xi / kVonKarmanA;
  if (y > 700.0) return 0.0;  // K underflows; the correlation is below 1e-300 there
  const double c = std::pow(2.0, 2.0 / 3.0) / std::tgamma(1.0 / 3.0);
  const double k13 = std::cyl_bessel_k(1.0 / 3.0, y);
  const double base = c * std::cbrt(y);
  if (form == CorrelationForm::longitudinal) return base * k13;
  return base * (k13 - 0.5 * y * std::cyl_bessel_k(2.0 / 3.0, y));
}

double turbulence_spectrum(TurbulenceSpectrum spectrum, CorrelationForm form, double x) {
  if (spectrum == TurbulenceSpectrum::dryden) {
    const double q = 1.0 + x * x;
    return form == CorrelationForm::longitudinal ? 2.0 / kPi / q
                                                 : (1.0 + 3.0 * x * x) / (kPi * q * q);
  }
  const double y2 = (kVonKarmanA * x) * (kVonKarmanA * x);
  return form == CorrelationForm::longitudinal
             ? 2.0 / kPi / std::pow(1.0 + y2, 5.0 / 6.0)
             : (1.0 + 8.0 / 3.0 * y2) / (kPi * std::pow(1.0 + y2, 11.0 / 6.0));
}

TurbulenceSettings TurbulenceSettings::for_severity(TurbulenceSeverity severity,
                                                    TurbulenceSpectrum spectrum) {
  TurbulenceSettings s;
  s.spectrum = spectrum;
  switch (severity) {
    case TurbulenceSeverity::light:
      s.wind_speed_20ft = 15.0 * kKnot;
      s.exceedance_probability = 1e-2;
      break;
    case TurbulenceSeverity::moderate:
      s.wind_speed_20ft = 30.0 * kKnot;
      s.exceedance_probability = 1e-3;
      break;
    case TurbulenceSeverity::severe:
      s.wind_speed_20ft = 45.0 * kKnot;
      s.exceedance_probability = 1e-5;
      break;
  }
  return s;
}

TurbulenceScales mil_f_8785c_scales(const TurbulenceSettings& settings, double height) {
  const double h = std::max(height / kFoot, 10.0);  // [ft], clipped at 10 ft
  const double sigma_w_low = 0.1 * settings.wind_speed_20ft;
  const bool fixed = std::isfinite(settings.sigma);
  auto high_sigma = [&](double h_ft) {
    const int curve = curve_index(settings.exceedance_probability);
    return curve < 0 ? 0.0 : fig7_sigma(curve, (settings.site_altitude / kFoot) + h_ft) * kFoot;
  };
  TurbulenceScales out{};
  if (h <= 1000.0) {
    const double k = 0.177 + 0.000823 * h;
    out.length_vertical = h * kFoot;
    out.length_horizontal = h / std::pow(k, 1.2) * kFoot;
    out.sigma_vertical = sigma_w_low;
    out.sigma_horizontal = sigma_w_low / std::pow(k, 0.4);
  } else if (h <= 2000.0) {
    // At 1000 ft the low-altitude model gives L_u = L_w = 1000 ft and sigma_u = sigma_w;
    // both go linearly to the 2000-ft values of the medium/high-altitude model.
    const double f = (h - 1000.0) / 1000.0;
    out.length_vertical = out.length_horizontal = (1000.0 + f * 750.0) * kFoot;
    out.sigma_vertical = out.sigma_horizontal =
        fixed ? 0.0 : sigma_w_low + f * (high_sigma(2000.0) - sigma_w_low);
  } else {
    out.length_vertical = out.length_horizontal = 1750.0 * kFoot;
    out.sigma_vertical = out.sigma_horizontal = fixed ? 0.0 : high_sigma(h);
  }
  if (fixed) out.sigma_vertical = out.sigma_horizontal = settings.sigma;
  return out;
}

GaussianField1D::GaussianField1D(TurbulenceSpectrum spectrum, CorrelationForm form, double step,
                                 std::size_t points)
    : points_(points), step_(step) {
  // The embedding must be at least twice the field and span many scale lengths, so that
  // the circulant eigenvalues are non-negative (Dietrich & Newsam 1997).
  n_ = next_power_of_two(
      std::max<std::size_t>(2 * points, 2 * static_cast<std::size_t>(std::ceil(16.0 / step))));
  std::vector<double> re(n_), im(n_, 0.0);
  for (std::size_t j = 0; j <= n_ / 2; ++j) {
    const double cj = turbulence_correlation(spectrum, form, static_cast<double>(j) * step);
    re[j] = cj;
    if (j > 0 && j < n_ / 2) re[n_ - j] = cj;
  }
  const Fft plan(n_);
  fft(plan.c, plan.s, plan.rev, re.data(), im.data(), n_);
  double largest = 0.0, most_negative = 0.0;
  for (double l : re) {
    largest = std::max(largest, l);
    most_negative = std::min(most_negative, l);
  }
  clipped_ = -most_negative / largest;
  amplitude_.resize(n_);
  for (std::size_t k = 0; k < n_; ++k) {
    amplitude_[k] = std::sqrt(std::max(re[k], 0.0) / static_cast<double>(n_));
  }
  twiddle_re_ = plan.c;
  twiddle_im_ = plan.s;
  reversed_ = plan.rev;
}

void GaussianField1D::generate(SampleRandom& rng, double* first, double* second) const {
  std::vector<double> re(n_), im(n_);
  for (std::size_t k = 0; k < n_; ++k) {
    re[k] = amplitude_[k] * rng.normal();
    im[k] = amplitude_[k] * rng.normal();
  }
  fft(twiddle_re_, twiddle_im_, reversed_, re.data(), im.data(), n_);
  std::copy(re.begin(), re.begin() + static_cast<std::ptrdiff_t>(points_), first);
  std::copy(im.begin(), im.begin() + static_cast<std::ptrdiff_t>(points_), second);
}

struct TurbulenceModel::Tables {
  TurbulenceSettings settings;
  std::size_t nodes;  // table nodes: heights k * kTableStep
  std::vector<double> s_h, sig_h, s_w, sig_w;
  GaussianField1D horizontal, vertical;  // transverse for u, v; longitudinal for w

  Tables(const TurbulenceSettings& s, std::vector<double> sh, std::vector<double> gh,
         std::vector<double> sw, std::vector<double> gw)
      : settings(s),
        nodes(sh.size()),
        s_h(std::move(sh)),
        sig_h(std::move(gh)),
        s_w(std::move(sw)),
        sig_w(std::move(gw)),
        horizontal(s.spectrum, CorrelationForm::transverse, 1.0 / s.points_per_scale,
                   static_cast<std::size_t>(std::ceil(s_h.back() * s.points_per_scale)) + 2),
        vertical(s.spectrum, CorrelationForm::longitudinal, 1.0 / s.points_per_scale,
                 static_cast<std::size_t>(std::ceil(s_w.back() * s.points_per_scale)) + 2) {}
};

TurbulenceModel::TurbulenceModel(const TurbulenceSettings& s) {
  require(s.spectrum == TurbulenceSpectrum::dryden || s.spectrum == TurbulenceSpectrum::von_karman,
          "unknown spectrum");
  require(std::isfinite(s.wind_speed_20ft) && s.wind_speed_20ft >= 0.0 && s.wind_speed_20ft <= 50.0,
          "expected a wind speed at 20 ft from 0 to 50 m/s (severe is 45 kt, 23 m/s), got " +
              format_number(s.wind_speed_20ft) + " m/s");
  require(std::isnan(s.sigma) || (std::isfinite(s.sigma) && s.sigma >= 0.0 && s.sigma <= 30.0),
          "expected an intensity sigma from 0 to 30 m/s, got " + format_number(s.sigma) + " m/s");
  require(!std::isnan(s.sigma) || curve_index(s.exceedance_probability) >= 0,
          "expected a probability of exceedance of MIL-F-8785C Fig. 7 (0.2, 0.1, 0.01, 0.001, "
          "1e-4, 1e-5 or 1e-6), got " +
              format_number(s.exceedance_probability));
  require(
      std::isfinite(s.top) && s.top > 0.0 && s.top <= 30000.0,
      "expected a field top from 0 to 30000 m above the site, got " + format_number(s.top) + " m");
  require(
      s.points_per_scale >= 8 && s.points_per_scale <= 256,
      "expected 8 to 256 grid points per scale length, got " + std::to_string(s.points_per_scale));
  require(std::isfinite(s.site_altitude) && s.site_altitude >= Atmosphere::kMinAltitude &&
              s.site_altitude <= Atmosphere::kMaxAltitude,
          "the site altitude " + format_number(s.site_altitude) + " m is out of range");
  const std::size_t nodes = static_cast<std::size_t>(std::ceil(s.top / kTableStep)) + 1;
  std::vector<double> sh(nodes), gh(nodes), sw(nodes), gw(nodes);
  // s(h) = integral of dh / L(h), Simpson's rule per table step (the table then defines s:
  // piecewise linear, so the local scale is piecewise constant over each metre).
  TurbulenceScales a = mil_f_8785c_scales(s, 0.0);
  gh[0] = a.sigma_horizontal;
  gw[0] = a.sigma_vertical;
  for (std::size_t k = 1; k < nodes; ++k) {
    const double h0 = static_cast<double>(k - 1) * kTableStep;
    const TurbulenceScales m = mil_f_8785c_scales(s, h0 + 0.5 * kTableStep);
    const TurbulenceScales b = mil_f_8785c_scales(s, h0 + kTableStep);
    sh[k] = sh[k - 1] +
            kTableStep / 6.0 *
                (1.0 / a.length_horizontal + 4.0 / m.length_horizontal + 1.0 / b.length_horizontal);
    sw[k] = sw[k - 1] +
            kTableStep / 6.0 *
                (1.0 / a.length_vertical + 4.0 / m.length_vertical + 1.0 / b.length_vertical);
    gh[k] = b.sigma_horizontal;
    gw[k] = b.sigma_vertical;
    a = b;
  }
  tables_ =
      std::make_shared<const Tables>(s, std::move(sh), std::move(gh), std::move(sw), std::move(gw));
}

const TurbulenceSettings& TurbulenceModel::settings() const { return tables_->settings; }

double TurbulenceModel::stretched_height(bool vertical, double height) const {
  if (std::isnan(height)) return height;  // the cast to an index below needs a number
  const std::vector<double>& t = vertical ? tables_->s_w : tables_->s_h;
  const double h = std::min(std::max(height, 0.0), tables_->settings.top);
  const double x = h / kTableStep;
  const std::size_t k = std::min(static_cast<std::size_t>(x), t.size() - 2);
  return t[k] + (x - static_cast<double>(k)) * (t[k + 1] - t[k]);
}

std::shared_ptr<const TurbulentWind> TurbulenceModel::realize(std::shared_ptr<const WindModel> mean,
                                                              std::uint64_t seed,
                                                              std::uint64_t sample,
                                                              double intensity_factor) const {
  require(std::isfinite(intensity_factor) && intensity_factor >= 0.0,
          "expected an intensity factor >= 0, got " + format_number(intensity_factor));
  SampleRandom rng(seed ^ kStream, sample);
  const GaussianField1D& fh = tables_->horizontal;
  const GaussianField1D& fv = tables_->vertical;
  std::vector<double> u(fh.points()), v(fh.points()), w(fv.points()), spare(fv.points());
  fh.generate(rng, u.data(), v.data());
  fv.generate(rng, w.data(), spare.data());
  return std::make_shared<const TurbulentWind>(tables_, std::move(mean), std::move(u), std::move(v),
                                               std::move(w), intensity_factor);
}

TurbulentWind::TurbulentWind(std::shared_ptr<const TurbulenceModel::Tables> tables,
                             std::shared_ptr<const WindModel> mean, std::vector<double> u,
                             std::vector<double> v, std::vector<double> w, double intensity_factor)
    : tables_(std::move(tables)),
      mean_(std::move(mean)),
      u_(std::move(u)),
      v_(std::move(v)),
      w_(std::move(w)),
      factor_(intensity_factor) {}

double TurbulentWind::top() const { return tables_->settings.top; }

namespace {

// Value and slope of a piecewise-linear grid function at x (grid spacing dx from 0),
// clamped to the grid.
inline void grid_lerp(const std::vector<double>& g, double x, double dx, double& value,
                      double& slope) {
  const double y = x / dx;
  const std::size_t n = g.size();
  std::size_t j = y > 0.0 ? static_cast<std::size_t>(y) : 0;
  if (j > n - 2) j = n - 2;
  const double f = std::min(std::max(y - static_cast<double>(j), 0.0), 1.0);
  slope = (g[j + 1] - g[j]) / dx;
  value = g[j] + f * (g[j + 1] - g[j]);
}

}  // namespace

void TurbulentWind::lookup(double height, double& s_h, double& sig_h, double& ds_h, double& dsig_h,
                           double& s_w, double& sig_w, double& ds_w, double& dsig_w) const {
  const TurbulenceModel::Tables& t = *tables_;
  const double h = std::min(std::max(height, 0.0), t.settings.top);
  grid_lerp(t.s_h, h, kTableStep, s_h, ds_h);
  grid_lerp(t.sig_h, h, kTableStep, sig_h, dsig_h);
  grid_lerp(t.s_w, h, kTableStep, s_w, ds_w);
  grid_lerp(t.sig_w, h, kTableStep, sig_w, dsig_w);
  if (height <= 0.0 || height >= t.settings.top) ds_h = dsig_h = ds_w = dsig_w = 0.0;
}

Eigen::Vector3d TurbulentWind::turbulence(double height) const {
  if (std::isnan(height))
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double s_h, sig_h, ds_h, dsig_h, s_w, sig_w, ds_w, dsig_w;
  lookup(height, s_h, sig_h, ds_h, dsig_h, s_w, sig_w, ds_w, dsig_w);
  const double step = tables_->horizontal.step();
  double gu, gv, gw, slope;
  grid_lerp(u_, s_h, step, gu, slope);
  grid_lerp(v_, s_h, step, gv, slope);
  grid_lerp(w_, s_w, step, gw, slope);
  return factor_ * Eigen::Vector3d(sig_h * gu, sig_h * gv, sig_w * gw);
}

Eigen::Vector3d TurbulentWind::velocity(double height) const {
  const Eigen::Vector3d t = turbulence(height);
  return mean_ ? Eigen::Vector3d(mean_->velocity(height) + t) : t;
}

Eigen::Vector3d TurbulentWind::gradient(double height) const {
  if (std::isnan(height))
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double s_h, sig_h, ds_h, dsig_h, s_w, sig_w, ds_w, dsig_w;
  lookup(height, s_h, sig_h, ds_h, dsig_h, s_w, sig_w, ds_w, dsig_w);
  const double step = tables_->horizontal.step();
  double gu, gv, gw, su, sv, sw;
  grid_lerp(u_, s_h, step, gu, su);
  grid_lerp(v_, s_h, step, gv, sv);
  grid_lerp(w_, s_w, step, gw, sw);
  // d/dh [sigma(h) g(s(h))] = sigma' g + sigma g' s'
  const Eigen::Vector3d d(dsig_h * gu + sig_h * su * ds_h, dsig_h * gv + sig_h * sv * ds_h,
                          dsig_w * gw + sig_w * sw * ds_w);
  const Eigen::Vector3d t = factor_ * d;
  return mean_ ? Eigen::Vector3d(mean_->gradient(height) + t) : t;
}

}  // namespace caliber
