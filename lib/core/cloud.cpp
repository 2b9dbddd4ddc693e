#include "core/cloud.h"

#include "core/error.h"

namespace tg {

namespace {
constexpr const char* kSensorNames[kSensorCount] = {"thumb", "index", "middle", "ring", "pinkie", "palm"};
}  // namespace

const char* sensor_name(Sensor sensor) {
  const auto i = static_cast<int>(sensor);
  TG_DEMAND(i >= 0 && i < kSensorCount);
  return kSensorNames[i];
}

std::optional<Sensor> sensor_from_name(const std::string& name) {
  for (int i = 0; i < kSensorCount; ++i) {
    if (name == kSensorNames[i]) return static_cast<Sensor>(i);
  }
  return std::nullopt;
}

bool OrientedCloud::consistent() const {
  const std::size_t n = positions.size();
  return (normals.empty() || normals.size() == n) && (sensors.empty() || sensors.size() == n) &&
         (steps.empty() || steps.size() == n);
}

}  // namespace tg
