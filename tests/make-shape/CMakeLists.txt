include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

# The committed development and test shapes are make-shape's output
# (scripts/make-dev-objects.sh): one of each family, compared with the file.
set(dev ${PROJECT_SOURCE_DIR}/data/objects/dev)
set(test_shapes ${PROJECT_SOURCE_DIR}/data/objects/test)
foreach(name superquadric-1 rounded-box-1 bottle-1 torus-1 l-shape-1 prism-2)
  string(REGEX REPLACE "-[0-9]+$" "" kind ${name})
  string(REGEX REPLACE "^.*-" "" seed ${name})
  touchgrasp_golden_test(NAME make-shape.${name}
    COMMAND make-shape ${kind} --seed ${seed} -o shape.ply
    OUTPUT shape.ply GOLDEN ${dev}/${name}.ply COMPARE_ARGS --ordered)
endforeach()
touchgrasp_golden_test(NAME make-shape.t-shape-101
  COMMAND make-shape t-shape --seed 101 -o shape.ply
  OUTPUT shape.ply GOLDEN ${test_shapes}/t-shape-101.ply COMPARE_ARGS --ordered)

touchgrasp_determinism_test(NAME make-shape.deterministic
  COMMAND make-shape superquadric --seed 42 -o shape.ply OUTPUT shape.ply)
touchgrasp_exit_test(NAME make-shape.help EXIT_CODE 0 STDERR_MATCHES "" COMMAND make-shape --help)
touchgrasp_exit_test(NAME make-shape.describes-the-shape EXIT_CODE 0
  STDERR_MATCHES "make-shape: shape\\.ply: torus radius 0\\.029 m, tube radius 0\\.012 m, 1536 triangles"
  COMMAND make-shape torus --seed 1 -o shape.ply)
touchgrasp_exit_test(NAME make-shape.unknown-kind EXIT_CODE 2
  STDERR_MATCHES "unknown shape kind \"blob\" \\(known: superquadric, ellipsoid" NO_FILES_CREATED
  COMMAND make-shape blob -o shape.ply)
touchgrasp_exit_test(NAME make-shape.no-kind EXIT_CODE 2 STDERR_MATCHES "KIND" NO_FILES_CREATED
  COMMAND make-shape -o shape.ply)
