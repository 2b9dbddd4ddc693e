// The `grasps` document (docs/formats/grasps.md).
#include "core/error.h"
#include "grasp/grasp.h"

namespace tg {
namespace {

constexpr int kGraspsVersion = 1;

Json optional_point(const std::optional<Eigen::Vector3d>& p) { return p ? to_json(*p) : Json(nullptr); }

std::optional<Eigen::Vector3d> read_optional_point(const JsonView& view) {
  if (view.is_null()) return std::nullopt;
  return view.vector3();
}

Json grasp_to_json(const Grasp& g) {
  return Json{{"centre", to_json(g.centre)},
              {"plane_normal", to_json(g.plane_normal)},
              {"approach", to_json(g.approach)},
              {"tcp_target", to_json(g.tcp_target)},
              {"mirrored", g.mirrored},
              {"approach_fallback", g.approach_fallback},
              {"thumb_face", g.thumb_face},
              {"finger_face", g.finger_face},
              {"finger_line", to_json(g.finger_line)},
              {"fingers",
               Json{{"thumb", to_json(g.thumb)},
                    {"index", to_json(g.index)},
                    {"middle", to_json(g.middle)},
                    {"ring", optional_point(g.ring)},
                    {"pinkie", optional_point(g.pinkie)}}}};
}

Grasp grasp_from_json(const JsonView& v) {
  Grasp g;
  g.centre = v.at("centre").vector3();
  g.plane_normal = v.at("plane_normal").vector3();
  g.approach = v.at("approach").vector3();
  g.tcp_target = v.at("tcp_target").vector3();
  g.mirrored = v.at("mirrored").boolean();
  g.approach_fallback = v.boolean_or("approach_fallback", false);
  g.thumb_face = static_cast<int>(v.at("thumb_face").integer());
  g.finger_face = static_cast<int>(v.at("finger_face").integer());
  g.finger_line = v.vector3_or("finger_line", Eigen::Vector3d::UnitY());
  const JsonView fingers = v.at("fingers");
  g.thumb = fingers.at("thumb").vector3();
  g.index = fingers.at("index").vector3();
  g.middle = fingers.at("middle").vector3();
  g.ring = read_optional_point(fingers.at("ring"));
  g.pinkie = read_optional_point(fingers.at("pinkie"));
  return g;
}

Json quality_to_json(const std::optional<GraspQuality>& q) {
  if (!q) return Json(nullptr);
  return Json{{"force_closure", q->force_closure},
              {"epsilon", q->epsilon},
              {"wrench_rank", q->wrench_rank},
              {"contacts", q->contact_count}};
}

std::optional<GraspQuality> quality_from_json(const JsonView& v) {
  if (v.is_null()) return std::nullopt;
  GraspQuality q;
  q.force_closure = v.at("force_closure").boolean();
  q.epsilon = v.at("epsilon").number();
  q.wrench_rank = static_cast<int>(v.at("wrench_rank").integer());
  q.contact_count = static_cast<int>(v.at("contacts").integer());
  return q;
}

AffordanceSource source_from_json(const JsonView& v) {
  const std::string name = v.string();
  if (name == affordance_source_name(AffordanceSource::planar_faces)) return AffordanceSource::planar_faces;
  if (name == affordance_source_name(AffordanceSource::antipodal)) return AffordanceSource::antipodal;
  v.fail("unknown affordance source \"" + name + "\" (expected planar_faces or antipodal)");
}

}  // namespace

const char* affordance_source_name(AffordanceSource source) {
  return source == AffordanceSource::antipodal ? "antipodal" : "planar_faces";
}

Json grasps_to_json(const GraspSet& set) {
  Json document = make_document("grasps", kGraspsVersion);
  document["source_faces"] = set.source_faces;
  document["hand"] = set.hand;
  document["hand_profile"] = set.hand_profile;
  document["parameters"] = Json{{"phi_max", set.filters.phi_max},
                                {"a_min", set.filters.a_min},
                                {"k_a", set.filters.k_a},
                                {"k_mv", set.filters.k_mv},
                                {"d_min", set.filters.d_min},
                                {"d_max", set.filters.d_max},
                                {"approach_distance", set.geometry.approach_distance},
                                {"finger_spacing", set.geometry.finger_spacing}};
  document["cloud"] = Json{{"centroid", to_json(set.cloud_centroid)},
                           {"principal_component", to_json(set.principal_component)}};
  if (set.mass_centre_estimate) document["cloud"]["mass_centre_estimate"] = to_json(*set.mass_centre_estimate);
  document["face_count"] = set.face_count;
  document["affordance_count"] = set.affordances.size();
  document["valid_count"] = set.valid_count();
  const bool beyond_paper = !set.planning.is_null();
  if (beyond_paper) document["planning"] = set.planning;
  Json affordances = Json::array();
  for (const Affordance& a : set.affordances) {
    const FilterOutputs& f = a.filters;
    Json entry{{"faces", Json::array({a.face_1, a.face_2})},
                               {"phi", f.phi},
                               {"parallelism", f.parallelism},
                               {"smaller_area", f.smaller_area},
                               {"face_size", f.face_size},
                               {"intersection_area", f.intersection_area},
                               {"mutual_visibility", f.mutual_visibility},
                               {"distance", f.distance},
                               {"face_distance", f.face_distance},
                               {"score", f.score},
                               {"valid", f.valid},
                               {"grasp", a.grasp ? grasp_to_json(*a.grasp) : Json(nullptr)}};
    if (beyond_paper) {
      entry["source"] = affordance_source_name(a.source);
      entry["points"] = a.source == AffordanceSource::antipodal ? Json::array({a.point_1, a.point_2}) : Json(nullptr);
      entry["quality"] = quality_to_json(a.quality);
      entry["quality_filter"] = a.quality_filter;
      entry["mass_centre_offset"] = a.mass_centre_offset ? Json(*a.mass_centre_offset) : Json(nullptr);
    }
    affordances.push_back(std::move(entry));
  }
  document["affordances"] = std::move(affordances);
  return document;
}

GraspSet grasps_from_json(const JsonDocument& document) {
  const JsonView root = document.root();
  GraspSet set;
  set.source_faces = root.string_or("source_faces", "");
  set.hand = root.string_or("hand", "");
  set.hand_profile = root.string_or("hand_profile", "");
  const JsonView p = root.at("parameters");
  set.filters.phi_max = p.at("phi_max").number();
  set.filters.a_min = p.at("a_min").number();
  set.filters.k_a = p.at("k_a").number();
  set.filters.k_mv = p.at("k_mv").number();
  set.filters.d_min = p.at("d_min").number();
  set.filters.d_max = p.at("d_max").number();
  set.geometry.approach_distance = p.at("approach_distance").number();
  set.geometry.finger_spacing = p.at("finger_spacing").number();
  const JsonView cloud = root.at("cloud");
  set.cloud_centroid = cloud.at("centroid").vector3();
  set.principal_component = cloud.at("principal_component").vector3();
  if (const std::optional<JsonView> estimate = cloud.find("mass_centre_estimate")) {
    set.mass_centre_estimate = estimate->vector3();
  }
  set.face_count = static_cast<std::size_t>(root.integer_or("face_count", 0));
  if (const std::optional<JsonView> planning = root.find("planning")) set.planning = planning->json();
  for (const JsonView& entry : root.at("affordances").elements()) {
    Affordance a;
    const std::vector<JsonView> ids = entry.at("faces").elements();
    if (ids.size() != 2) entry.at("faces").fail("expected two face ids");
    a.face_1 = static_cast<int>(ids[0].integer());
    a.face_2 = static_cast<int>(ids[1].integer());
    if (const std::optional<JsonView> source = entry.find("source")) a.source = source_from_json(*source);
    if (a.source == AffordanceSource::antipodal) {
      const std::vector<JsonView> points = entry.at("points").elements();
      if (points.size() != 2) entry.at("points").fail("expected two cloud indices");
      a.point_1 = static_cast<int>(points[0].integer());
      a.point_2 = static_cast<int>(points[1].integer());
    }
    if (const std::optional<JsonView> quality = entry.find("quality")) a.quality = quality_from_json(*quality);
    a.quality_filter = entry.number_or("quality_filter", 0.0);
    if (const std::optional<JsonView> offset = entry.find("mass_centre_offset"); offset && !offset->is_null()) {
      a.mass_centre_offset = offset->number();
    }
    FilterOutputs& f = a.filters;
    f.phi = entry.at("phi").number();
    f.parallelism = entry.at("parallelism").number();
    f.smaller_area = entry.at("smaller_area").number();
    f.face_size = entry.at("face_size").number();
    f.intersection_area = entry.at("intersection_area").number();
    f.mutual_visibility = entry.at("mutual_visibility").number();
    f.distance = entry.at("distance").number();
    f.face_distance = entry.at("face_distance").number();
    f.score = entry.at("score").number();
    f.valid = entry.at("valid").boolean();
    const JsonView grasp = entry.at("grasp");
    if (!grasp.is_null()) a.grasp = grasp_from_json(grasp);
    if (f.valid && !a.grasp) entry.at("grasp").fail("a valid affordance needs a grasp");
    set.affordances.push_back(std::move(a));
  }
  return set;
}

GraspSet read_grasps(const std::string& path) {
  return grasps_from_json(JsonDocument::read(path, "grasps", kGraspsVersion));
}

}  // namespace tg
