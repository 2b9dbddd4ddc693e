// The `faces` document (docs/formats/faces.md).
#include <cmath>
#include <set>

#include "core/error.h"
#include "faces/faces.h"

namespace tg {
namespace {

constexpr int kFacesVersion = 1;

Eigen::Vector3d unit_vector(const JsonView& view) {
  const Eigen::Vector3d v = view.vector3();
  if (!(std::abs(v.norm() - 1.0) < 1e-6)) view.fail("expected a unit vector");
  return v;
}

}  // namespace

Json faces_to_json(const FaceSet& set) {
  Json document = make_document("faces", kFacesVersion);
  document["source"] = set.source;
  document["options"] = set.options;
  document["normals"] = set.normals;
  document["point_count"] = set.point_count;
  document["unassigned_count"] = set.unassigned_count;
  document["cloud"] = Json{{"centroid", to_json(set.cloud_centroid)},
                           {"principal_component", to_json(set.principal_component)},
                           {"principal_variances", to_json(set.principal_variances)}};
  document["area_method"] = "convex_hull_in_face_plane";
  Json faces = Json::array();
  for (const Face& face : set.faces) {
    Json boundary = Json::array();
    for (const Eigen::Vector3d& p : face.boundary) boundary.push_back(to_json(p));
    faces.push_back(Json{{"id", face.id},
                         {"point_count", face.members.size()},
                         {"members", face.members},
                         {"centroid", to_json(face.centroid)},
                         {"normal", to_json(face.normal)},
                         {"normal_method", face.normal_method},
                         {"area", face.area},
                         {"boundary", std::move(boundary)},
                         {"rms_residual", face.rms_residual},
                         {"max_normal_deviation", face.max_normal_deviation}});
  }
  document["faces"] = std::move(faces);
  return document;
}

FaceSet faces_from_json(const JsonDocument& document) {
  const JsonView root = document.root();
  FaceSet set;
  set.source = root.string_or("source", "");
  if (const auto options = root.find("options")) set.options = options->json();
  set.normals = root.string_or("normals", "given");
  set.point_count = static_cast<std::size_t>(root.integer_or("point_count", 0));
  set.unassigned_count = static_cast<std::size_t>(root.integer_or("unassigned_count", 0));
  const JsonView cloud = root.at("cloud");
  set.cloud_centroid = cloud.at("centroid").vector3();
  set.principal_component = unit_vector(cloud.at("principal_component"));
  set.principal_variances = cloud.vector3_or("principal_variances", Eigen::Vector3d::Zero());
  std::set<int> ids;
  for (const JsonView& entry : root.at("faces").elements()) {
    Face face;
    const long long id = entry.at("id").integer();
    if (id < 0 || id > 2147483647LL) entry.at("id").fail("expected a face id >= 0");
    face.id = static_cast<int>(id);
    for (const JsonView& m : entry.at("members").elements()) {
      const long long index = m.integer();
      if (index < 0 || (set.point_count > 0 && static_cast<std::size_t>(index) >= set.point_count)) {
        m.fail("member index out of range");
      }
      face.members.push_back(static_cast<int>(index));
    }
    face.centroid = entry.at("centroid").vector3();
    face.normal = unit_vector(entry.at("normal"));
    face.normal_method = entry.string_or("normal_method", "plane_fit");
    face.area = entry.at("area").number();
    if (face.area < 0.0) entry.at("area").fail("expected an area >= 0");
    for (const JsonView& p : entry.at("boundary").elements()) face.boundary.push_back(p.vector3());
    face.rms_residual = entry.number_or("rms_residual", 0.0);
    face.max_normal_deviation = entry.number_or("max_normal_deviation", 0.0);
    if (!ids.insert(face.id).second) entry.at("id").fail("face id " + std::to_string(face.id) + " appears twice");
    set.faces.push_back(std::move(face));
  }
  return set;
}

FaceSet read_faces(const std::string& path) {
  return faces_from_json(JsonDocument::read(path, "faces", kFacesVersion));
}

}  // namespace tg
