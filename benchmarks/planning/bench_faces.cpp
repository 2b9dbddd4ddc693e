// extract_faces against PCL's own NormalEstimation + RegionGrowing with the
// same parameters (k neighbours, normal neighbours, angle threshold, minimum
// points), on clouds sampled without noise and without normals (both
// estimate them), 10k to 1M points; extract_faces with 1 and 2 threads
// (the faces are the same for every thread count).
//   bench_faces --benchmark_filter='(points:|/)100000(/|$)'
// CPU time of a threaded run counts the main thread only: compare wall time.
#include <benchmark/benchmark.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include "bench_common.h"
#include "faces/faces.h"

namespace {

tg::OrientedCloud positions_only(std::size_t count) {
  tg::OrientedCloud cloud = tg::bench::receiver_cloud(count, 1, false);
  cloud.normals.clear();
  return cloud;
}

tg::FaceExtractionOptions options(int threads = 1) {
  tg::FaceExtractionOptions o;
  o.estimate_normals = true;
  o.threads = threads;
  return o;
}

void BM_ExtractFaces(benchmark::State& state) {
  const tg::OrientedCloud cloud = positions_only(static_cast<std::size_t>(state.range(0)));
  std::size_t faces = 0;
  for (auto _ : state) {
    const tg::FaceSet set = tg::extract_faces(cloud, options(static_cast<int>(state.range(1))));
    faces = set.faces.size();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_PclNormalEstimationRegionGrowing(benchmark::State& state) {
  const tg::OrientedCloud source = positions_only(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3d& p : source.positions) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  const tg::FaceExtractionOptions o = options();
  std::size_t clusters_found = 0;
  for (auto _ : state) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setSearchMethod(tree);
    estimation.setInputCloud(cloud);
    estimation.setKSearch(o.normal_neighbours);
    estimation.compute(*normals);
    pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
    growing.setMinClusterSize(o.min_points);
    growing.setSearchMethod(tree);
    growing.setNumberOfNeighbours(o.neighbours);
    growing.setInputCloud(cloud);
    growing.setInputNormals(normals);
    growing.setSmoothnessThreshold(static_cast<float>(o.angle_threshold));
    growing.setCurvatureTestFlag(false);
    std::vector<pcl::PointIndices> clusters;
    growing.extract(clusters);
    clusters_found = clusters.size();
    benchmark::DoNotOptimize(clusters_found);
  }
  state.counters["faces"] = static_cast<double>(clusters_found);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_ExtractFaces)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"points", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PclNormalEstimationRegionGrowing)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
