#include "lib/io/motor_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/text_lines.hpp"
#include "lib/io/eng_file.hpp"
#include "lib/io/rse_file.hpp"
#include "lib/io/thrust_csv.hpp"

namespace caliber {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string_view motor_format_name(MotorFormat format) {
  switch (format) {
    case MotorFormat::rasp_eng:
      return "RASP .eng";
    case MotorFormat::rocksim_rse:
      return "RockSim .rse";
    case MotorFormat::thrust_csv:
      return "thrust CSV";
  }
  return "motor file";
}

std::optional<double> MotorFile::case_mass() const {
  if (!total_mass || !propellant_mass) return std::nullopt;
  return *total_mass - *propellant_mass;
}

double MotorFile::total_impulse() const {
  // Trapezoids, from (0, 0) when the curve starts later (Motor::from_curve does the same).
  double impulse = 0.0;
  double t0 = 0.0, f0 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0 && points[0].time == 0.0) {
      f0 = points[0].thrust;
      continue;
    }
    impulse += 0.5 * (f0 + points[i].thrust) * (points[i].time - t0);
    t0 = points[i].time;
    f0 = points[i].thrust;
  }
  return impulse;
}

std::string MotorFile::display_name() const {
  if (designation && !designation->empty()) return *designation;
  return std::filesystem::path(source).stem().string();
}

Motor MotorFile::motor(std::optional<double> propellant) const {
  const std::optional<double> mass = propellant ? propellant : propellant_mass;
  if (!mass) {
    throw InputError(source + ": the " + std::string(motor_format_name(format)) +
                     " file gives no propellant mass" +
                     (format == MotorFormat::rasp_eng ? " (it has no RASP header line)" : "") +
                     "; give motor.propellant_mass in the design file");
  }
  try {
    return Motor::from_curve(points, *mass, display_name());
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

MotorFormat detect_motor_format(std::string_view source, std::string_view text) {
  const std::string ext = lower(std::filesystem::path(std::string(source)).extension().string());
  if (ext == ".eng") return MotorFormat::rasp_eng;
  if (ext == ".rse") return MotorFormat::rocksim_rse;
  if (ext == ".csv") return MotorFormat::thrust_csv;
  for (const TextLine& l : split_lines(text)) {
    const std::string_view s = trim_blanks(l.text);
    if (s.empty() || s.front() == ';' || s.front() == '#') continue;
    if (s.front() == '<') return MotorFormat::rocksim_rse;
    if (s.find(',') != std::string_view::npos) return MotorFormat::thrust_csv;
    return MotorFormat::rasp_eng;
  }
  return MotorFormat::rasp_eng;
}

std::vector<MotorFile> parse_motor_files(std::string_view text, const std::string& source,
                                         MotorFormat format) {
  switch (format) {
    case MotorFormat::rasp_eng:
      return parse_eng(text, source);
    case MotorFormat::rocksim_rse:
      return parse_rse(text, source);
    case MotorFormat::thrust_csv:
      return {parse_thrust_csv(text, source)};
  }
  throw InputError(source + ": unknown motor file format");
}

std::vector<MotorFile> read_motor_files(const std::string& path) {
  const std::string text = read_text_file(path, "motor file");
  return parse_motor_files(text, path, detect_motor_format(path, text));
}

MotorFile parse_motor_file(std::string_view text, const std::string& source, MotorFormat format,
                           std::string_view designation) {
  std::vector<MotorFile> motors = parse_motor_files(text, source, format);
  auto list = [&] {
    std::string s;
    for (const MotorFile& m : motors) {
      s += (s.empty() ? "" : ", ") + m.display_name() + " (line " + std::to_string(m.line) + ")";
    }
    return s;
  };
  if (designation.empty()) {
    if (motors.size() == 1) return std::move(motors.front());
    throw InputError(source + ": the file holds " + std::to_string(motors.size()) + " motors (" +
                     list() + "); name the one to use by its designation");
  }
  const auto it = std::find_if(motors.begin(), motors.end(), [&](const MotorFile& m) {
    return m.designation && *m.designation == designation;
  });
  if (it == motors.end()) {
    throw InputError(source + ": no motor '" + std::string(designation) +
                     "' in the file (it holds " + list() + ")");
  }
  return std::move(*it);
}

MotorFile read_motor_file(const std::string& path, std::string_view designation) {
  const std::string text = read_text_file(path, "motor file");
  return parse_motor_file(text, path, detect_motor_format(path, text), designation);
}

}  // namespace caliber
