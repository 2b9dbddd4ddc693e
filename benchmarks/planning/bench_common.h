#pragma once
// Clouds for the planning benchmarks: points sampled from the bundled
// receiver model, with the noise of a tactile sensor unless told otherwise.
#include <string>

#include "core/mesh_io.h"
#include "core/random.h"
#include "object_mesh/sampling.h"

namespace tg::bench {

inline OrientedCloud receiver_cloud(std::size_t count, std::uint64_t seed, bool noisy = true) {
  const TriangleMesh mesh = read_mesh(std::string(TOUCHGRASP_SOURCE_DIR) + "/data/objects/receiver.off");
  SurfaceSamplingOptions options;
  options.count = count;
  options.position_noise = noisy ? 0.0005 : 0.0;
  options.normal_noise_deg = noisy ? 3.0 : 0.0;
  Random random(seed);
  return sample_surface(mesh, options, random, "receiver.off").cloud;
}

}  // namespace tg::bench
