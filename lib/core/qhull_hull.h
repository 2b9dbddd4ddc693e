#pragma once
// The one place that runs qhull (reentrant libqhull_r): the triangulated
// convex hull ("qhull Qt") of points in any dimension, in a context of its
// own, qhull's messages discarded. Used by grasp/quality.cpp (6D wrenches),
// grasp/mass_centre.cpp (3D cloud points) and object_mesh/convex_hull.cpp
// (the convex hull of a mesh). Deterministic: its output follows the input's
// order, not the memory it runs in.

#include <functional>
#include <vector>

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

namespace tg {

// Calls `visit` for every facet of the hull of the points (`coordinates`:
// `dimension` values per point); false, and no call, when qhull fails (too
// few points, or all of them in a hyperplane).
bool for_each_hull_facet(int dimension, std::vector<coordT>& coordinates,
                         const std::function<void(const facetT&)>& visit);

}  // namespace tg
