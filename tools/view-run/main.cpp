// view-run SCENE -o VIEW.html [--contacts C.ply] [--faces F.json] [--grasps G.json] [--result R.json]
//          [--poses P.json]... [--data DATA.json]
// One self-contained HTML page of a run (docs/viewer.md): open it in a
// browser, offline, to turn the scene around, scrub through the exploration's
// contacts and watch the recorded exploration and grasp.

#include "core/file_io.h"
#include "core/json_io.h"
#include "core/option_list.h"
#include "core/tool.h"
#include "view/view_run.h"

int main(int argc, char** argv) {
  tg::Tool tool("view-run",
                "Writes one self-contained HTML page (three.js inlined, no network) of a run: the object, the "
                "robot animated through the recorded poses, the contacts by sensor over the control steps, the "
                "faces, the grasp candidates with their filter values, the planned approach and the verdict.");
  tg::ViewInputs inputs;
  tg::ViewOptions options;
  std::string output_path, data_path, three_dir;
  tool.add_input(inputs.scene, "SCENE", "scene (JSON) of the run");
  tool.add_output(output_path, "the page (HTML; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_option("--contacts", inputs.contacts, "contact cloud (PLY, from simulate-explore)")->type_name("PLY");
  app.add_option("--faces", inputs.faces, "faces (JSON, from extract-faces)")->type_name("JSON");
  app.add_option("--grasps", inputs.grasps, "grasp affordances (JSON, from filter-grasps)")->type_name("JSON");
  app.add_option("--result", inputs.result, "result (JSON, from execute-grasp)")->type_name("JSON");
  app.add_option("--poses", inputs.poses,
                 "poses (JSON, from --poses of simulate-explore and execute-grasp); repeatable, in run order")
      ->type_name("JSON");
  app.add_option("--data", data_path, "also write the page's data document here (JSON)")->type_name("JSON");
  app.add_option("--three-dir", three_dir,
                 "folder of three.min.js (r111) and examples/js/controls/OrbitControls.js (default: "
                 "$TOUCHGRASP_THREE_DIR, else Debian's libjs-three)");
  tg::add_declared(tool, options, "view options");

  return tool.run(argc, argv, [&] {
    const tg::ThreeScripts scripts = tg::read_three_scripts(three_dir);
    const tg::Json data = tg::view_data(inputs, options);
    const std::string page = tg::view_page(data, scripts);
    tg::write_file_atomically(output_path, page);
    if (!data_path.empty()) tg::write_json(data_path, data);
    return 0;
  });
}
