#include "faces/radius_search.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace tg {

struct RadiusSearch::Tree {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::KdTreeFLANN<pcl::PointXYZ> kd_tree;
};

RadiusSearch::RadiusSearch(const std::vector<float>& xyz) : tree_(std::make_unique<Tree>()) {
  const std::size_t size = xyz.size() / 3;
  tree_->cloud->resize(size);
  for (std::size_t i = 0; i < size; ++i) (*tree_->cloud)[i] = pcl::PointXYZ(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  tree_->kd_tree.setInputCloud(tree_->cloud);
}

RadiusSearch::~RadiusSearch() = default;

void RadiusSearch::within(std::size_t first, std::size_t last, double radius, std::vector<std::size_t>& ends,
                          std::vector<int>& indices) const {
  pcl::Indices found;
  std::vector<float> distances;
  for (std::size_t i = first; i < last; ++i) {
    tree_->kd_tree.radiusSearch((*tree_->cloud)[i], radius, found, distances);
    for (const auto j : found) indices.push_back(static_cast<int>(j));
    ends.push_back(indices.size());
  }
}

}  // namespace tg
