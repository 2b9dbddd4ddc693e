// Points within a radius of each point of a set: pcl::KdTreeFLANN's
// radiusSearch, in a translation unit of its own. faces.cpp includes FLANN
// with hidden visibility (see there); clang gives a template instantiated
// on a hidden type hidden visibility too, so KdTreeFLANN<PointXYZ,
// flann::L2_Simple<float>> named there could not bind to the members
// libpcl_kdtree exports. Here FLANN is included as PCL includes it.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace tg {

class RadiusSearch {
 public:
  // xyz: x, y, z of every point, as the kd-tree holds them.
  explicit RadiusSearch(const std::vector<float>& xyz);
  ~RadiusSearch();
  RadiusSearch(const RadiusSearch&) = delete;
  RadiusSearch& operator=(const RadiusSearch&) = delete;

  // For each point first..last-1: the points within `radius` of it (itself
  // included) by increasing distance, appended to `indices`, and the new end
  // of `indices` appended to `ends`. Safe to call from several threads at once.
  void within(std::size_t first, std::size_t last, double radius, std::vector<std::size_t>& ends,
              std::vector<int>& indices) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace tg
