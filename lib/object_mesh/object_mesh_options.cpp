// The one declaration of the surface tools' options (core/option_list.h):
// command-line name, key, description and checks; sample-surface and
// simplify-mesh register them from it.
#include "core/option_list.h"
#include "object_mesh/deviation.h"
#include "object_mesh/sampling.h"
#include "object_mesh/simplify.h"

namespace tg {

void declare_options(OptionList& list, SurfaceSamplingOptions& o) {
  list.add("-n,--count", o.count, "number of points").at_least(1);
  list.add("--position-noise", o.position_noise,
           "standard deviation (m) of a Gaussian offset of each point along its true normal")
      .non_negative();
  list.add("--normal-noise", "normal_noise_deg", o.normal_noise_deg,
           "standard deviation (degrees) of the normal tilt: rotated by |N(0, sigma^2)| about a random tangent axis")
      .non_negative();
}

void declare_options(OptionList& list, SimplifyOptions& o) {
  list.add("--target-triangles", o.target_triangles, "collapse edges until at most this many triangles")
      .require([](double count) { return count >= 4.0; }, ">= 4 (the smallest closed mesh)");
}

void declare_options(OptionList& list, DeviationOptions& o) {
  // The cap keeps a typo from asking for gigabytes; 0 is vertices only.
  list.add("--deviation-samples", "samples", o.samples,
           "surface samples per mesh (besides all vertices) for the deviation measurement")
      .range(0, 1e8);
  list.add("", "seed", o.seed, "seed of the sampling (the tool's --seed)");
}

}  // namespace tg
