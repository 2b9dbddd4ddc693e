// filter-grasps FACES.json [--hand HAND.json] [--threads N] -o GRASPS.json
#include "core/tool.h"
#include "grasp/grasp.h"
#include "hand/hand_profile.h"

int main(int argc, char** argv) {
  tg::Tool tool("filter-grasps",
                "Grasp affordances: every unordered face pair, scored by the four filters of Sec. IV-B.2\n"
                "(parallelism of n1 and -n2, minimum face size, mutual visibility in the grasping plane,\n"
                "face distance); valid when the score is >= 4; sorted by score. Each valid affordance\n"
                "gets the grasp of IV-B.3 (centre, approach, TCP target mirrored to the top, finger\n"
                "targets). Parameters come from the hand profile. No valid pair is a valid, empty result.");
  std::string input, output, hand_path;
  tool.add_input(input, "FACES", "faces document (JSON, from extract-faces)");
  tool.add_output(output, "grasps document (JSON; '-' for stdout)");
  tool.app().add_option("--hand", hand_path, "hand profile (JSON); default: the FRH-4 profile in data/hands/");
  int threads = 1;
  tool.app()
      .add_option("--threads", threads, "threads evaluating the pairs; the output is the same for every count")
      ->check(CLI::Range(1, 64));
  return tool.run(argc, argv, [&] {
    if (hand_path.empty()) hand_path = tg::default_hand_profile_path();
    const tg::HandProfile hand = tg::read_hand_profile(hand_path);
    tg::check_filter_parameters(hand.filters, hand_path);
    tg::check_geometry_parameters(hand.geometry, hand_path);
    const tg::FaceSet faces = tg::read_faces(input);
    tg::GraspSet grasps = tg::plan_grasps(faces, hand.filters, hand.geometry, threads);
    grasps.source_faces = input;
    grasps.hand = hand.name;
    grasps.hand_profile = hand_path;
    tg::write_json(output, tg::grasps_to_json(grasps));
    return 0;
  });
}
