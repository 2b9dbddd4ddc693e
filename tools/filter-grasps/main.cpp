// filter-grasps FACES.json [--hand HAND.json] [--cloud CLOUD.ply] [--preset default|paper] [--threads N] -o GRASPS.json
#include "core/error.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "grasp/planner.h"
#include "hand/hand_profile.h"

namespace {

// "on" / "off" override the preset; "preset" keeps the preset's choice.
bool switch_value(const std::string& value, bool preset_value) {
  return value == "preset" ? preset_value : value == "on";
}

}  // namespace

int main(int argc, char** argv) {
  tg::Tool tool("filter-grasps",
                R"(Grasp affordances: every unordered face pair, scored by the four filters of Sec. IV-B.2
(parallelism of n1 and -n2, minimum face size, mutual visibility in the grasping plane,
face distance); valid when the score is >= 4; sorted by score. Each valid affordance
gets the grasp of IV-B.3 (centre, approach, TCP target mirrored to the top, finger
targets). Parameters come from the hand profile. No valid pair is a valid, empty result.
Beyond the paper (docs/planning.md): antipodal pairs of cloud patches on curved surfaces
(preset default: on), and the grasp quality (force closure, Ferrari-Canny L1 epsilon) at
the planned finger contacts as a fifth filter (--quality on); these read the cloud.
--preset paper is the paper's pipeline and its unchanged document.)");
  std::string input, output, hand_path, cloud_path;
  std::string preset = "default", antipodal = "preset", quality = "preset", rank_by = "preset";
  tg::GraspPlanningOptions options;
  tool.add_input(input, "FACES", "faces document (JSON, from extract-faces)");
  tool.add_output(output, "grasps document (JSON; '-' for stdout)");
  tool.app().add_option("--hand", hand_path, "hand profile (JSON); default: the FRH-4 profile in data/hands/");
  tool.app().add_option("--cloud", cloud_path,
                        "oriented cloud the faces came from (PLY); default: the faces document's source");
  tool.app().add_option("--preset", preset, "default (antipodal pairs on, quality off, rank by score) or paper (both off)")
      ->check(CLI::IsMember({"default", "paper"}));
  tool.app().add_option("--antipodal", antipodal, "antipodal patch pairs: on, off, or preset")
      ->check(CLI::IsMember({"on", "off", "preset"}));
  tool.app().add_option("--quality", quality, "fifth filter, force closure and epsilon: on, off, or preset")
      ->check(CLI::IsMember({"on", "off", "preset"}));
  tool.app().add_option("--rank-by", rank_by,
                        "ranking key of the valid affordances: score, quality (epsilon first), mass_centre (the grasp "
                        "nearest the centre of mass the cloud's convex hull gives, across gravity, first), or preset")
      ->check(CLI::IsMember({"score", "quality", "mass_centre", "preset"}));
  tg::add_declared(tool, options, "grasp planning options");
  return tool.run(argc, argv, [&] {
    if (hand_path.empty()) hand_path = tg::default_hand_profile_path();
    const tg::HandProfile hand = tg::read_hand_profile(hand_path);
    tg::check_filter_parameters(hand.filters, hand_path);
    tg::check_geometry_parameters(hand.geometry, hand_path);
    const tg::GraspPlanningOptions preset_options =
        preset == "paper" ? tg::GraspPlanningOptions::paper() : tg::GraspPlanningOptions{};
    options.antipodal = switch_value(antipodal, preset_options.antipodal);
    options.quality = switch_value(quality, preset_options.quality);
    options.rank_by = rank_by == "preset" ? preset_options.rank_by : rank_by;
    options.check("filter-grasps");
    const tg::FaceSet faces = tg::read_faces(input);
    tg::OrientedCloud cloud;
    if (options.beyond_paper()) {
      if (cloud_path.empty()) cloud_path = faces.source;
      cloud = tg::read_cloud_ply(cloud_path);
      if (faces.normals == "estimated" || !cloud.has_normals()) {
        // The faces were made with normals from the geometry: the same here.
        cloud.normals = tg::estimate_normals(cloud.positions, tg::FaceExtractionOptions{}.normal_neighbours);
      }
    }
    tg::GraspSet grasps = tg::plan_grasps_on_cloud(faces, cloud, hand.filters, hand.geometry, options);
    if (options.beyond_paper()) {
      grasps.planning["preset"] = preset;
      grasps.planning["cloud"] = cloud_path;
    }
    grasps.source_faces = input;
    grasps.hand = hand.name;
    grasps.hand_profile = hand_path;
    tg::write_json(output, tg::grasps_to_json(grasps));
    return 0;
  });
}
