include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(objects ${PROJECT_SOURCE_DIR}/data/objects)
# The mesh path is written relative to the output folder, which depends on
# where the build folder is: not compared.
set(ignore_path --ignore /object/mesh)

# --mesh: a box in millimetres with its origin outside it, scaled to metres
# and centred on its bounding box at the default position (0.40, 0, 0.20).
touchgrasp_golden_test(NAME make-scene.mesh-bbox-centre
  COMMAND make-scene --mesh ${cases}/offset-box-mm.obj --scale 0.001 -o scene.json
  OUTPUT scene.json GOLDEN golden/mesh-bbox-centre.json COMPARE_ARGS ${ignore_path})
# --size for the longest side, the surface centroid, a position and a yaw.
touchgrasp_golden_test(NAME make-scene.mesh-size-centroid-yaw
  COMMAND make-scene --mesh ${cases}/offset-box-mm.obj --size 0.1 --centre centroid --position 0.45 0.05 0.25
          --yaw-deg 90 --seed 3 -o scene.json
  OUTPUT scene.json GOLDEN golden/mesh-size-centroid-yaw.json COMPARE_ARGS ${ignore_path})

# Warnings (exit 0, the scene is written): no extent fits the 10 cm span;
# out of the arm's reach; only from above.
touchgrasp_exit_test(NAME make-scene.warns-no-extent-fits EXIT_CODE 0
  STDERR_MATCHES "warning: .*no extent of the object \\(15\\.0 cm x 21\\.0 cm x 45\\.0 cm\\) fits the hand's span d_max 10\\.0 cm"
  COMMAND make-scene --mesh ${cases}/offset-box-mm.obj --scale 0.003 --position 0.4 0 0.3 -o scene.json)
touchgrasp_exit_test(NAME make-scene.warns-out-of-reach EXIT_CODE 0
  STDERR_MATCHES "warning: .*100\\.0 cm from the arm base, outside the reach for grasps from above"
  COMMAND make-scene --mesh ${objects}/box.off --position 1.0 0 0.2 -o scene.json)
touchgrasp_exit_test(NAME make-scene.warns-not-all-sides EXIT_CODE 0
  STDERR_MATCHES "warning: .*60\\.0 cm from the arm base, outside the reach from all sides"
  COMMAND make-scene --mesh ${objects}/box.off --position 0.6 0 0.2 -o scene.json)
touchgrasp_exit_test(NAME make-scene.obj-without-mtl-is-a-note EXIT_CODE 0
  STDERR_MATCHES "note: .*banana\\.obj: line 3: material file \"textured_simple_reoriented\\.mtl\" not found; ignored"
  COMMAND make-scene --mesh ${objects}/ycb/banana.obj -o scene.json)

# Bad usage: exit 2, no file.
touchgrasp_exit_test(NAME make-scene.bad-centre EXIT_CODE 2 STDERR_MATCHES "--centre" NO_FILES_CREATED
  COMMAND make-scene --mesh ${objects}/box.off --centre middle -o scene.json)
touchgrasp_exit_test(NAME make-scene.base-and-mesh EXIT_CODE 2 STDERR_MATCHES "excludes" NO_FILES_CREATED
  COMMAND make-scene --mesh ${objects}/box.off --base ${PROJECT_SOURCE_DIR}/data/scenes/box.json -o scene.json)
touchgrasp_exit_test(NAME make-scene.negative-size EXIT_CODE 2 STDERR_MATCHES "--size" NO_FILES_CREATED
  COMMAND make-scene --mesh ${objects}/box.off --size -1 -o scene.json)
touchgrasp_exit_test(NAME make-scene.broken-mesh EXIT_CODE 2
  STDERR_MATCHES "mesh_obj_nan\\.obj: line 3: vertex 2: non-finite" NO_FILES_CREATED
  COMMAND make-scene --mesh ${PROJECT_SOURCE_DIR}/tests/malformed/files/mesh_obj_nan.obj -o scene.json)
