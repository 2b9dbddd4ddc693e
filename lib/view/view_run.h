#pragma once
// One self-contained HTML page of a run (view-run, docs/viewer.md): the
// scene's object and the robot, animated through the recorded exploration
// and execution poses, the contacts by sensor over the control steps, the
// faces, the grasp candidates with their filter values, the planned approach
// and the verdict. The page is three.js plus one JSON document of the run's
// data (`view_data`), so a golden test can check the data alone.

#include <cstddef>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace tg {

// The run's files; only the scene is required.
struct ViewInputs {
  std::string scene;
  std::string contacts;                  // contact cloud (PLY, with sensor and step)
  std::string faces;                     // faces (JSON)
  std::string grasps;                    // grasps (JSON)
  std::string result;                    // result of execute-grasp (JSON)
  std::vector<std::string> poses;        // poses documents (simulate-explore, execute-grasp)
};

struct ViewOptions {
  // The object is drawn from a copy with at most this many triangles
  // (object_mesh/simplify.h); the display needs no more.
  std::size_t max_object_triangles = 5000;
  // Most points of an attempt's object trajectory (the result has one row
  // per control step; evenly thinned, the last row kept).
  std::size_t max_trajectory_points = 400;
  int capsule_segments = 12;             // around a robot capsule
  void check() const;                    // InputError naming the bad option
};

class OptionList;
// The one declaration of the options above (view_run.cpp); view-run registers them from it.
void declare_options(OptionList& list, ViewOptions& options);

// The page's data (format "view-data", docs/viewer.md); InputError naming
// the file for an unreadable or inconsistent input (a poses file recorded
// with another robot, a cloud without steps).
Json view_data(const ViewInputs& inputs, const ViewOptions& options);

// three.js r111 (three.min.js) and its OrbitControls.js, the scripts the
// page inlines: from `three_dir`, or when empty from TOUCHGRASP_THREE_DIR (the
// environment) or the folder found at configure time (Debian's libjs-three,
// /usr/share/javascript/three). InputError naming the missing file.
struct ThreeScripts {
  std::string three;
  std::string orbit_controls;
};
ThreeScripts read_three_scripts(const std::string& three_dir);

// The whole page: scripts and data inlined, nothing fetched when opened.
std::string view_page(const Json& data, const ThreeScripts& scripts);

}  // namespace tg
