// Fuzz target: the motor readers (RASP .eng, RockSim .rse, thrust CSV), chosen by content as
// for a file without a known extension (detect_motor_format); an accepted curve must make a Motor
// whose every number is finite and inside the readers' limits (MotorFileLimits), and whose lookups
// stay finite.
#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/motor_file.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  const MotorFormat format = detect_motor_format("fuzz", text);
  try {
    for (const MotorFile& m : parse_motor_files(text, "fuzz", format)) {
      for (const ThrustPoint& p : m.points) {
        fuzz::require(fuzz::finite_in(p.time, 0.0, MotorFileLimits::kMaxTime), "curve time");
        fuzz::require(fuzz::finite_in(p.thrust, 0.0, MotorFileLimits::kMaxThrust), "thrust");
      }
      for (const std::optional<double>& x :
           {m.diameter, m.length, m.propellant_mass, m.total_mass}) {
        fuzz::require(!x || (std::isfinite(*x) && *x >= 0.0), "motor dimension or mass");
      }
      const Motor motor = m.motor(m.propellant_mass ? std::nullopt : std::optional<double>(1.0));
      fuzz::require(std::isfinite(motor.total_impulse()) && motor.total_impulse() > 0.0,
                    "total impulse");
      for (double t : {0.0, 0.5 * motor.burn_time(), motor.burn_time(), 2.0 * motor.burn_time()}) {
        fuzz::require(std::isfinite(motor.thrust(t)), "thrust lookup");
        const double f = motor.burned_fraction(t);
        fuzz::require(f >= 0.0 && f <= 1.0 + 1e-12, "burned fraction");
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
