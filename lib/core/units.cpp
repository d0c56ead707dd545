#include "lib/core/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <span>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"

namespace caliber {
namespace {

struct UnitEntry {
  std::string_view name;
  double to_si;
};

// Exact definitions: international foot and pound (1959), pound-force = lb x g0.
constexpr double kFoot = 0.3048;
constexpr double kInch = 0.0254;
constexpr double kPound = 0.45359237;
constexpr double kPoundForce = kPound * kStandardGravity;

constexpr std::array kLength{UnitEntry{"m", 1.0},    UnitEntry{"cm", 0.01},
                             UnitEntry{"mm", 1e-3},  UnitEntry{"km", 1e3},
                             UnitEntry{"um", 1e-6},  UnitEntry{"in", kInch},
                             UnitEntry{"ft", kFoot}, UnitEntry{"mi", 1609.344}};
constexpr std::array kMass{UnitEntry{"kg", 1.0}, UnitEntry{"g", 1e-3}, UnitEntry{"lb", kPound},
                           UnitEntry{"oz", kPound / 16.0}};
constexpr std::array kTime{UnitEntry{"s", 1.0}, UnitEntry{"ms", 1e-3}, UnitEntry{"min", 60.0}};
constexpr std::array kAngle{UnitEntry{"deg", kPi / 180.0}, UnitEntry{"rad", 1.0}};
constexpr std::array kSpeed{UnitEntry{"m/s", 1.0}, UnitEntry{"km/h", 1.0 / 3.6},
                            UnitEntry{"ft/s", kFoot}, UnitEntry{"mph", 0.44704},
                            UnitEntry{"kn", 1852.0 / 3600.0}};
constexpr std::array kAcceleration{UnitEntry{"m/s^2", 1.0}, UnitEntry{"m/s2", 1.0},
                                   UnitEntry{"ft/s^2", kFoot}, UnitEntry{"ft/s2", kFoot},
                                   UnitEntry{"g", kStandardGravity}};
constexpr std::array kForce{UnitEntry{"N", 1.0}, UnitEntry{"kN", 1e3},
                            UnitEntry{"lbf", kPoundForce}};
constexpr std::array kImpulse{UnitEntry{"N s", 1.0},          UnitEntry{"Ns", 1.0},
                              UnitEntry{"N*s", 1.0},          UnitEntry{"N·s", 1.0},
                              UnitEntry{"kN s", 1e3},         UnitEntry{"lbf s", kPoundForce},
                              UnitEntry{"lbf*s", kPoundForce}};
constexpr std::array kInertia{UnitEntry{"kg m^2", 1.0},
                              UnitEntry{"kg m2", 1.0},
                              UnitEntry{"kg*m^2", 1.0},
                              UnitEntry{"kg·m²", 1.0},
                              UnitEntry{"lb in^2", kPound* kInch* kInch},
                              UnitEntry{"lb ft^2", kPound* kFoot* kFoot}};
constexpr std::array kTemperatureDifference{UnitEntry{"K", 1.0}, UnitEntry{"degC", 1.0},
                                            UnitEntry{"degF", 5.0 / 9.0}};
constexpr std::array kArea{UnitEntry{"m^2", 1.0}, UnitEntry{"m2", 1.0}, UnitEntry{"cm^2", 1e-4},
                           UnitEntry{"in^2", kInch* kInch}, UnitEntry{"ft^2", kFoot* kFoot}};
constexpr std::array<UnitEntry, 0> kNone{};

std::span<const UnitEntry> units_of(Quantity q) {
  switch (q) {
    case Quantity::length:
      return kLength;
    case Quantity::mass:
      return kMass;
    case Quantity::time:
      return kTime;
    case Quantity::angle:
      return kAngle;
    case Quantity::speed:
      return kSpeed;
    case Quantity::acceleration:
      return kAcceleration;
    case Quantity::force:
      return kForce;
    case Quantity::impulse:
      return kImpulse;
    case Quantity::inertia:
      return kInertia;
    case Quantity::temperature_difference:
      return kTemperatureDifference;
    case Quantity::area:
      return kArea;
    case Quantity::dimensionless:
      return kNone;
  }
  return kNone;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Collapses runs of blanks so that "N  s" and "N s" are the same unit.
std::string normalise_unit(std::string_view unit) {
  std::string out;
  for (char c : unit) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::string_view quantity_name(Quantity q) {
  switch (q) {
    case Quantity::dimensionless:
      return "a number";
    case Quantity::length:
      return "a length";
    case Quantity::mass:
      return "a mass";
    case Quantity::time:
      return "a time";
    case Quantity::angle:
      return "an angle";
    case Quantity::speed:
      return "a speed";
    case Quantity::acceleration:
      return "an acceleration";
    case Quantity::force:
      return "a force";
    case Quantity::impulse:
      return "an impulse";
    case Quantity::inertia:
      return "a moment of inertia";
    case Quantity::temperature_difference:
      return "a temperature difference";
    case Quantity::area:
      return "an area";
  }
  return "a value";
}

std::string_view si_unit(Quantity q) {
  switch (q) {
    case Quantity::dimensionless:
      return "";
    case Quantity::length:
      return "m";
    case Quantity::mass:
      return "kg";
    case Quantity::time:
      return "s";
    case Quantity::angle:
      return "rad";
    case Quantity::speed:
      return "m/s";
    case Quantity::acceleration:
      return "m/s^2";
    case Quantity::force:
      return "N";
    case Quantity::impulse:
      return "N s";
    case Quantity::inertia:
      return "kg m^2";
    case Quantity::temperature_difference:
      return "K";
    case Quantity::area:
      return "m^2";
  }
  return "";
}

std::string accepted_units(Quantity q) {
  std::string out;
  for (const auto& u : units_of(q)) {
    if (!out.empty()) out += ", ";
    out += u.name;
  }
  return out.empty() ? "no unit" : out;
}

double unit_factor(std::string_view unit, Quantity q) {
  const std::string wanted = normalise_unit(unit);
  for (const auto& u : units_of(q)) {
    if (u.name == wanted) return u.to_si;
  }
  throw InputError("unknown unit '" + wanted + "' for " + std::string(quantity_name(q)) +
                   " (accepted: " + accepted_units(q) + ")");
}

double parse_quantity(std::string_view text, Quantity q, std::string_view default_unit) {
  const std::string_view s = trim(text);
  const std::string expected =
      std::string(quantity_name(q)) +
      (q == Quantity::dimensionless ? std::string() : " with a unit (" + accepted_units(q) + ")");
  // std::from_chars does not accept a leading '+'.
  std::string_view number = s;
  if (!number.empty() && number.front() == '+') number.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc() || end == number.data()) {
    throw InputError("expected " + expected + ", got '" + std::string(s) + "'");
  }
  if (!std::isfinite(value)) {
    throw InputError("expected a finite number, got '" + std::string(s) + "'");
  }
  const std::string_view unit = trim(std::string_view(end, number.data() + number.size() - end));
  if (unit.empty()) {
    return default_unit.empty() ? value : value * unit_factor(default_unit, q);
  }
  if (q == Quantity::dimensionless) {
    throw InputError("expected a plain number without a unit, got '" + std::string(s) + "'");
  }
  return value * unit_factor(unit, q);
}

std::string_view display_unit(Quantity q, UnitSystem system) {
  if (q == Quantity::angle) return "deg";
  if (system == UnitSystem::si) return si_unit(q);
  switch (q) {
    case Quantity::length:
      return "ft";
    case Quantity::mass:
      return "lb";
    case Quantity::speed:
      return "ft/s";
    case Quantity::acceleration:
      return "ft/s^2";
    case Quantity::force:
      return "lbf";
    case Quantity::impulse:
      return "lbf s";
    case Quantity::inertia:
      return "lb ft^2";
    case Quantity::temperature_difference:
      return "degF";
    default:
      return si_unit(q);
  }
}

double to_display(double value_in_si, Quantity q, UnitSystem system) {
  const std::string_view unit = display_unit(q, system);
  return unit.empty() ? value_in_si : value_in_si / unit_factor(unit, q);
}

std::string Display::number(const char* format, double x, Quantity q) const {
  return format_fixed(format, value(x, q));
}

std::string Display::with_unit(const char* format, double x, Quantity q) const {
  const std::string_view u = unit(q);
  return u.empty() ? number(format, x, q) : number(format, x, q) + " " + std::string(u);
}

std::string Display::given(double x, Quantity q) const {
  if (!(si() || unit(q) == si_unit(q))) return format_fixed("%.1f", value(x, q));
  // A value typed in a file reads back as typed ("3000", "0.95", "12345.6789"); one a rule
  // derived (Launch Canada's 10 % of the length in calibers, 2.1568627450980395: 15 to 17
  // significant digits) is shown to 6.
  const std::string exact = format_number(x);
  std::size_t significant = 0;
  bool leading = true;
  for (char ch : exact) {
    if (ch == 'e' || ch == 'E') break;
    if (ch < '0' || ch > '9') continue;
    leading = leading && ch == '0';
    if (!leading) ++significant;
  }
  return significant <= 12 ? exact : format_fixed("%.6g", x);
}

namespace {

// The quantity whose SI unit is `si`; dimensionless for none.
Quantity quantity_of_si_unit(std::string_view si) {
  for (Quantity q :
       {Quantity::length, Quantity::mass, Quantity::time, Quantity::speed, Quantity::acceleration,
        Quantity::force, Quantity::impulse, Quantity::inertia, Quantity::area}) {
    if (si_unit(q) == si) return q;
  }
  return Quantity::dimensionless;
}

// 1 ft lbf = 0.3048 m x 4.4482216152605 N (energy has no Quantity: it is only printed).
constexpr double kFootPoundForce = 0.3048 * 4.4482216152605;

}  // namespace

std::string Display::unit_for(std::string_view si_name) const {
  if (si()) return std::string(si_name);
  if (si_name == "J") return "ft lbf";
  const Quantity q = quantity_of_si_unit(si_name);
  return q == Quantity::dimensionless ? std::string(si_name) : std::string(unit(q));
}

double Display::value_for(double x, std::string_view si_name) const {
  if (si()) return x;
  if (si_name == "J") return x / kFootPoundForce;
  return value(x, quantity_of_si_unit(si_name));
}

std::string Display::short_length(const char* format, double x) const {
  // 1 in = 0.0254 m exactly (international inch, 1959).
  return si() ? format_fixed(format, 1e3 * x) + " mm" : format_fixed(format, x / 0.0254) + " in";
}

}  // namespace caliber
