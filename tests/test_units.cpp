// Unit conversion at the input boundary. References: the exact definitions of the
// international inch, foot and pound (1959) and of the degree.
#include <catch2/catch.hpp>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"

using namespace caliber;

TEST_CASE("Numbers with units convert to SI", "[units]") {
  CHECK(parse_quantity("5 in", Quantity::length, "m") == Approx(0.127).epsilon(1e-15));
  CHECK(parse_quantity("10000 ft", Quantity::length, "m") == Approx(3048.0).epsilon(1e-15));
  CHECK(parse_quantity("10 lb", Quantity::mass, "kg") == Approx(4.5359237).epsilon(1e-15));
  CHECK(parse_quantity("83 deg", Quantity::angle, "deg") ==
        Approx(83.0 * kPi / 180.0).epsilon(1e-15));
  CHECK(parse_quantity("1 rad", Quantity::angle, "deg") == 1.0);
  CHECK(parse_quantity("7850 N s", Quantity::impulse, "N s") == 7850.0);
  CHECK(parse_quantity("7850 Ns", Quantity::impulse, "N s") == 7850.0);
  CHECK(parse_quantity("1 lbf", Quantity::force, "N") == Approx(4.4482216152605).epsilon(1e-13));
  CHECK(parse_quantity("36 km/h", Quantity::speed, "m/s") == Approx(10.0).epsilon(1e-15));
  CHECK(parse_quantity("5 mm", Quantity::length, "m") == Approx(0.005).epsilon(1e-15));
  CHECK(parse_quantity("  2.5e1 ", Quantity::length, "m") == 25.0);
  CHECK(parse_quantity("+3", Quantity::dimensionless, "") == 3.0);
}

TEST_CASE("A plain number takes the field's default unit", "[units]") {
  CHECK(parse_quantity("83", Quantity::angle, "deg") == Approx(deg_to_rad(83.0)));
  CHECK(parse_quantity("0.127", Quantity::length, "m") == 0.127);
}

TEST_CASE("Bad numbers and units say what was expected", "[units]") {
  CHECK_THROWS_WITH(parse_quantity("three", Quantity::dimensionless, ""),
                    Catch::Contains("expected a number") && Catch::Contains("'three'"));
  CHECK_THROWS_WITH(
      parse_quantity("5 parsec", Quantity::length, "m"),
      Catch::Contains("unknown unit 'parsec' for a length") && Catch::Contains("in, ft"));
  CHECK_THROWS_WITH(parse_quantity("5 kg", Quantity::length, "m"), Catch::Contains("for a length"));
  CHECK_THROWS_WITH(parse_quantity("0.3 m", Quantity::dimensionless, ""),
                    Catch::Contains("without a unit"));
  CHECK_THROWS_AS(parse_quantity("nan", Quantity::length, "m"), InputError);
  CHECK_THROWS_AS(parse_quantity("", Quantity::length, "m"), InputError);
}

TEST_CASE("Displayed values follow the chosen unit system", "[units]") {
  // Exact definitions: 1 ft = 0.3048 m, 1 lb = 0.45359237 kg, 1 lbf = 4.4482216152605 N.
  CHECK(to_display(3048.0, Quantity::length, UnitSystem::imperial) == Approx(10000.0));
  CHECK(display_unit(Quantity::length, UnitSystem::imperial) == "ft");
  CHECK(to_display(21.9, Quantity::mass, UnitSystem::imperial) == Approx(48.2809).epsilon(1e-5));
  CHECK(to_display(1706.0, Quantity::force, UnitSystem::imperial) ==
        Approx(383.5237).epsilon(1e-6));
  CHECK(to_display(7847.6, Quantity::impulse, UnitSystem::imperial) ==
        Approx(1764.2).epsilon(1e-4));
  CHECK(to_display(10.0, Quantity::temperature_difference, UnitSystem::imperial) == Approx(18.0));
  // SI shows SI, angles degrees in both.
  CHECK(to_display(3048.0, Quantity::length, UnitSystem::si) == 3048.0);
  CHECK(to_display(kPi / 2, Quantity::angle, UnitSystem::si) == Approx(90.0));
  CHECK(display_unit(Quantity::angle, UnitSystem::imperial) == "deg");
}

TEST_CASE("Fixed-point prints give a value that rounds to zero no sign", "[units][numbers]") {
  // printf's "%.3f" of -1e-6 is "-0.000", which a requirement table reads as a violated margin.
  CHECK(format_fixed("%.3f", -1e-6) == "0.000");
  CHECK(format_fixed("%7.3f", -1e-6) == "  0.000");  // the field keeps its width
  CHECK(format_fixed("%+.2f", -1e-4) == "+0.00");
  CHECK(format_fixed("%.3f", -0.0) == "0.000");
  // Values that do not round to zero keep their sign and text.
  CHECK(format_fixed("%.3f", -0.0005) == "-0.001");
  CHECK(format_fixed("%.3f cal", -1.25) == "-1.250 cal");
  CHECK(format_fixed("%.1e", -1e-6) == "-1.0e-06");
  CHECK(format_fixed("%.3f", -INFINITY) == "-inf");
}
