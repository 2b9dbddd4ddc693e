touchgrasp_unit_test(filter_grasps_objects_test SOURCES objects_test.cpp
  DEPENDS touchgrasp_grasp touchgrasp_faces touchgrasp_hand touchgrasp_object_mesh touchgrasp_core)

# Golden files of the tool on the golden faces of tests/extract-faces (clouds
# sampled from data/objects); without --hand the FRH-4 profile is used.
# --preset paper: the paper's pipeline, whose documents are those of before
# the mechanisms of issue 16 (golden/<case>.grasps.json, unchanged); the
# default preset (antipodal pairs on, quality off) reads the cloud:
# golden/<case>.default.grasps.json.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(faces ${PROJECT_SOURCE_DIR}/tests/extract-faces/golden)
set(clouds ${PROJECT_SOURCE_DIR}/tests/extract-faces/data)
set(hand ${PROJECT_SOURCE_DIR}/data/hands/frh4.json)
set(compare --tolerance-relative 1e-6 --tolerance-absolute 1e-9)
set(compare_default ${compare})
foreach(case box box-noisy cylinder receiver sphere)
  touchgrasp_golden_test(NAME filter-grasps.${case}
    COMMAND filter-grasps ${faces}/${case}.faces.json --hand ${hand} --preset paper -o grasps.json
    OUTPUT grasps.json GOLDEN golden/${case}.grasps.json COMPARE_ARGS ${compare})
  touchgrasp_golden_test(NAME filter-grasps.${case}-default
    COMMAND filter-grasps ${faces}/${case}.faces.json --cloud ${clouds}/${case}.ply --hand ${hand} -o grasps.json
    OUTPUT grasps.json GOLDEN golden/${case}.default.grasps.json COMPARE_ARGS ${compare_default})
endforeach()
# The fifth filter (quality) on the box and the receiver; ranked by quality on
# the sphere (antipodal pairs only: no planar pair of the sphere is valid).
foreach(case box receiver)
  touchgrasp_golden_test(NAME filter-grasps.${case}-quality
    COMMAND filter-grasps ${faces}/${case}.faces.json --cloud ${clouds}/${case}.ply --quality on -o grasps.json
    OUTPUT grasps.json GOLDEN golden/${case}.quality.grasps.json COMPARE_ARGS ${compare_default})
endforeach()
touchgrasp_golden_test(NAME filter-grasps.sphere-rank-by-quality
  COMMAND filter-grasps ${faces}/sphere.faces.json --cloud ${clouds}/sphere.ply --quality on --rank-by quality
    -o grasps.json
  OUTPUT grasps.json GOLDEN golden/sphere.rank-by-quality.grasps.json COMPARE_ARGS ${compare_default})
# Ranked by the lever of the weight about the pinch axis (grasp/mass_centre.h):
# on the receiver the pinches from its top to its bottom come first (a vertical
# pinch axis: no lever), then the level pinches by their lever.
touchgrasp_golden_test(NAME filter-grasps.receiver-rank-by-mass-centre
  COMMAND filter-grasps ${faces}/receiver.faces.json --cloud ${clouds}/receiver.ply --rank-by mass_centre
    -o grasps.json
  OUTPUT grasps.json GOLDEN golden/receiver.rank-by-mass-centre.grasps.json COMPARE_ARGS ${compare_default})
touchgrasp_exit_test(NAME filter-grasps.missing-cloud EXIT_CODE 2 NO_FILES_CREATED
  COMMAND filter-grasps ${faces}/box.faces.json --cloud ${CMAKE_CURRENT_SOURCE_DIR}/no-such-cloud.ply -o grasps.json
  STDERR_MATCHES "no-such-cloud.ply")
touchgrasp_exit_test(NAME filter-grasps.rank-by-quality-without-quality EXIT_CODE 2 NO_FILES_CREATED
  COMMAND filter-grasps ${faces}/box.faces.json --cloud ${clouds}/box.ply --quality off --rank-by quality -o grasps.json
  STDERR_MATCHES "rank-by")
# No valid pair (the box for a hand of 3 cm span) and no face at all:
# valid, empty results, exit 0; the second without --hand (FRH-4 default).
touchgrasp_golden_test(NAME filter-grasps.box-narrow-hand
  COMMAND filter-grasps ${faces}/box.faces.json --hand ${CMAKE_CURRENT_SOURCE_DIR}/data/narrow-hand.json --preset paper -o grasps.json
  OUTPUT grasps.json GOLDEN golden/box-narrow-hand.grasps.json COMPARE_ARGS ${compare}
  EXPECT "grasps.json /valid_count == 0")
touchgrasp_golden_test(NAME filter-grasps.empty-default-hand
  COMMAND filter-grasps ${faces}/empty.faces.json --preset paper -o grasps.json
  OUTPUT grasps.json GOLDEN golden/empty.grasps.json COMPARE_ARGS ${compare}
  EXPECT "grasps.json /affordance_count == 0" "grasps.json /hand == FRH-4")
touchgrasp_determinism_test(NAME filter-grasps.deterministic
  COMMAND filter-grasps ${faces}/receiver.faces.json --cloud ${clouds}/receiver.ply -o grasps.json OUTPUT grasps.json)
touchgrasp_exit_test(NAME filter-grasps.not-a-faces-document EXIT_CODE 2 NO_FILES_CREATED
  COMMAND filter-grasps ${hand} -o grasps.json STDERR_MATCHES "frh4.json")
touchgrasp_exit_test(NAME filter-grasps.missing-hand EXIT_CODE 2 NO_FILES_CREATED
  COMMAND filter-grasps ${faces}/box.faces.json --hand ${CMAKE_CURRENT_SOURCE_DIR}/no-such-hand.json -o grasps.json
  STDERR_MATCHES "no-such-hand.json")
