#pragma once
// A cloud sampled from one of the bundled objects (data/objects), with the
// given sensor noise. Link touchgrasp_surface.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/cloud.h"
#include "core/mesh_io.h"
#include "core/random.h"
#include "support/data_path.h"
#include "surface/sampling.h"

namespace tg::testing {

// `count` points of data/objects/`name`, drawn with `seed`; position noise in
// m along the normal, normal noise in degrees.
inline OrientedCloud sample_object(const std::string& name, std::size_t count, std::uint64_t seed,
                                   double position_noise, double normal_noise_deg) {
  const TriangleMesh mesh = read_mesh(data_path("objects/" + name));
  SurfaceSamplingOptions options;
  options.count = count;
  options.position_noise = position_noise;
  options.normal_noise_deg = normal_noise_deg;
  Random random(seed);
  return sample_surface(mesh, options, random, name).cloud;
}

}  // namespace tg::testing
