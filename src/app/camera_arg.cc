#include "app/camera_arg.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace sb::app {
namespace {

constexpr std::string_view kOrbitPrefix = "orbit:";
constexpr const char* kExpected =
    "expected walker, jaco, auto or orbit:dist,azim,elev,lx,ly,lz (m, deg, deg, m, m, m)";

[[noreturn]] void Fail(const std::string& text, const std::string& problem) {
  throw InputError("--camera: value '" + text + "': " + problem + "; " + kExpected);
}

}  // namespace

render::OrbitCamera ParseCameraArg(const std::string& text, const std::string& robot) {
  if (text == "walker") return render::WalkerCamera();
  if (text == "jaco") return render::JacoCamera();
  if (text == "auto") {
    if (robot == "walker2d") return render::WalkerCamera();
    if (robot == "jaco") return render::JacoCamera();
    throw InputError("--camera: value 'auto': no preset for robot '" + robot +
                     "'; give walker, jaco or orbit:...");
  }
  if (!std::string_view(text).starts_with(kOrbitPrefix)) Fail(text, "unknown camera");
  std::vector<double> values;
  std::string_view rest = std::string_view(text).substr(kOrbitPrefix.size());
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view field = rest.substr(0, comma);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size())
      Fail(text, "'" + std::string(field) + "' is not a number");
    if (!std::isfinite(v)) Fail(text, "'" + std::string(field) + "' is not finite");
    values.push_back(v);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (values.size() != 6) Fail(text, std::to_string(values.size()) + " numbers, expected 6");
  if (values[0] <= 0.0) Fail(text, "distance must be > 0");
  render::OrbitCamera orbit;
  orbit.distance = values[0];
  orbit.azimuth_deg = values[1];
  orbit.elevation_deg = values[2];
  orbit.lookat = {values[3], values[4], values[5]};
  orbit.track_body.clear();  // fixed
  return orbit;
}

}  // namespace sb::app
