include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(objects ${PROJECT_SOURCE_DIR}/data/objects)

# The sphere to 500 triangles: the mesh and its measured deviation.
touchgrasp_golden_test(NAME simplify-mesh.sphere-500
  COMMAND simplify-mesh ${objects}/sphere.off -o simple.ply --target-triangles 500 --deviation-samples 20000
          --report deviation.json --ascii
  OUTPUT simple.ply deviation.json
  GOLDEN golden/sphere-500.ply golden/sphere-500.deviation.json)

touchgrasp_determinism_test(NAME simplify-mesh.deterministic
  COMMAND simplify-mesh ${objects}/bunny.ply -o simple.ply --target-triangles 3000 --deviation-samples 10000
          --report deviation.json
  OUTPUT simple.ply deviation.json)

touchgrasp_exit_test(NAME simplify-mesh.bad-target EXIT_CODE 2 STDERR_MATCHES "target" NO_FILES_CREATED
  COMMAND simplify-mesh ${objects}/sphere.off -o simple.ply --target-triangles 2)
