#pragma once
#include <string>
#include <string_view>

namespace caliber {

/// Physical quantities that configuration values can have. Inside caliber every value is
/// SI (m, kg, s, N, rad ...); units exist only where text is read or written.
enum class Quantity {
  dimensionless,
  length,
  mass,
  time,
  angle,
  speed,
  acceleration,
  force,
  impulse,
  inertia,
  temperature_difference,
  area,
};

/// Name of a quantity in error messages ("a length").
std::string_view quantity_name(Quantity q);

/// Units accepted for a quantity, for error messages ("m, cm, mm, km, in, ft").
std::string accepted_units(Quantity q);

/// Parses a number with an optional unit ("5 in", "10000 ft", "83 deg", "0.3") and returns
/// it in SI. A plain number is taken in `default_unit` (angles are usually degrees at the
/// boundary). Throws InputError with a message that says what was expected.
double parse_quantity(std::string_view text, Quantity q, std::string_view default_unit);

/// Factor that converts a value in `unit` to SI for quantity q; throws InputError for a unit
/// that does not belong to q.
double unit_factor(std::string_view unit, Quantity q);

/// The SI unit caliber writes for a quantity ("m", "kg m^2").
std::string_view si_unit(Quantity q);

/// The units printed and reported values are shown in. CSV and JSON files keep SI with the
/// unit in the column name; this is for what people read.
enum class UnitSystem {
  si,        ///< m, kg, s, deg, m/s, m/s^2, N, N s, kg m^2, K
  imperial,  ///< ft, lb, s, deg, ft/s, ft/s^2, lbf, lbf s, lb ft^2, degF (a difference)
};

/// The unit a quantity is shown in (angles in degrees in both systems).
std::string_view display_unit(Quantity q, UnitSystem system);
/// A value in SI as shown in display_unit(q, system).
double to_display(double value_in_si, Quantity q, UnitSystem system);

/// The one place printed and reported numbers get their units: a value in SI formatted in a
/// unit system. Passed down to the renderers (text, report tables); physics never sees it.
class Display {
 public:
  explicit Display(UnitSystem system = UnitSystem::si) : system_(system) {}
  UnitSystem system() const { return system_; }
  bool si() const { return system_ == UnitSystem::si; }
  /// The unit q is shown in ("ft"; "" for dimensionless).
  std::string_view unit(Quantity q) const { return display_unit(q, system_); }
  /// The number shown for an SI value.
  double value(double si, Quantity q) const { return to_display(si, q, system_); }
  /// The number alone, printf-formatted ("%10.1f").
  std::string number(const char* format, double si, Quantity q) const;
  /// The number and its unit ("9842.5 ft"; the number alone for dimensionless).
  std::string with_unit(const char* format, double si, Quantity q) const;
  /// A value as given (a requirement's limit): the shortest exact text in SI ("3000"; 6
  /// significant digits when that text has more than 12, a value a rule derived), one decimal
  /// in imperial ("9842.5"), which converted values never end in exactly.
  std::string given(double si, Quantity q) const;
  /// The unit shown for a value written in the SI unit `si` ("m/s" -> "ft/s", "J" -> "ft lbf");
  /// `si` itself when it is none of the quantities' SI units ("cal", "deg", "%").
  std::string unit_for(std::string_view si) const;
  /// The number shown for a value in the SI unit `si`.
  double value_for(double x, std::string_view si) const;
  /// A short length for people: mm in SI, inches in imperial ("12.3 mm", "0.48 in").
  std::string short_length(const char* format, double si) const;

 private:
  UnitSystem system_;
};

/// [m/s^2] standard gravity g0 (CGPM 1901): the pound-force, the "g" unit, specific impulse.
inline constexpr double kStandardGravity = 9.80665;

/// Degrees <-> radians at the boundary.
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace caliber
