#pragma once
// Clouds sampled from a mesh or from one of the bundled objects
// (data/objects), with the given sensor noise. Link touchgrasp_object_mesh.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/cloud.h"
#include "core/mesh_io.h"
#include "core/random.h"
#include "support/data_path.h"
#include "object_mesh/sampling.h"

namespace tg::testing {

// `count` points on `mesh`, drawn with `seed`; position noise in m along the
// normal, normal noise in degrees.
inline OrientedCloud sample_cloud(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed,
                                  double position_noise = 0.0, double normal_noise_deg = 0.0,
                                  const std::string& source = "mesh") {
  SurfaceSamplingOptions options;
  options.count = count;
  options.position_noise = position_noise;
  options.normal_noise_deg = normal_noise_deg;
  Random random(seed);
  return sample_surface(mesh, options, random, source).cloud;
}

// The same on data/objects/`name`.
inline OrientedCloud sample_object(const std::string& name, std::size_t count, std::uint64_t seed,
                                   double position_noise, double normal_noise_deg) {
  return sample_cloud(read_mesh(data_path("objects/" + name)), count, seed, position_noise, normal_noise_deg, name);
}

}  // namespace tg::testing
