#pragma once
// The oriented point cloud every stage exchanges: positions, optional outward
// normals and the optional per-contact properties of exploration (which sensor
// touched, at which control step). All vectors are either empty (property
// absent) or as long as `positions`.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tg {

// Which tactile sensor area made a contact (PLY property `uchar sensor`).
enum class Sensor : std::uint8_t { thumb = 0, index = 1, middle = 2, ring = 3, pinkie = 4, palm = 5 };
constexpr int kSensorCount = 6;
// "thumb", "index", ...; the names used in hand profiles and result files.
const char* sensor_name(Sensor sensor);
// Inverse of sensor_name; std::nullopt for an unknown name.
std::optional<Sensor> sensor_from_name(const std::string& name);

struct OrientedCloud {
  std::vector<Eigen::Vector3d> positions;   // metres, world frame
  std::vector<Eigen::Vector3d> normals;     // unit outward normals, or empty
  std::vector<std::uint8_t> sensors;        // Sensor values, or empty
  std::vector<std::uint32_t> steps;         // control step of each contact, or empty

  std::size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_sensors() const { return !sensors.empty(); }
  bool has_steps() const { return !steps.empty(); }
  // True when every present property has one entry per point.
  bool consistent() const;
};

}  // namespace tg
