# libFuzzer targets, one per reader (docs/reliability.md). Configured only with
# -DTOUCHGRASP_FUZZ=ON and clang; scripts/ci-fuzz.sh builds and runs them.
# Coverage feedback inside the libraries needs them compiled with
# -fsanitize=fuzzer-no-link: ci-fuzz.sh passes it in CMAKE_CXX_FLAGS.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOUCHGRASP_FUZZ=ON needs clang (CC=clang CXX=clang++)")
endif()

function(touchgrasp_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPENDS})
  target_compile_options(fuzz_${name} PRIVATE ${TOUCHGRASP_WARNINGS}
    -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

touchgrasp_fuzz_target(cloud_ply DEPENDS touchgrasp_core)
touchgrasp_fuzz_target(mesh DEPENDS touchgrasp_core)
touchgrasp_fuzz_target(obj DEPENDS touchgrasp_core)
touchgrasp_fuzz_target(scene DEPENDS touchgrasp_scene touchgrasp_core)
touchgrasp_fuzz_target(faces DEPENDS touchgrasp_faces touchgrasp_core)
touchgrasp_fuzz_target(grasps DEPENDS touchgrasp_grasp touchgrasp_core)
touchgrasp_fuzz_target(hand_profile DEPENDS touchgrasp_hand touchgrasp_core)
touchgrasp_fuzz_target(urdf DEPENDS touchgrasp_robot touchgrasp_hand touchgrasp_core)

add_custom_target(fuzz_targets DEPENDS fuzz_cloud_ply fuzz_mesh fuzz_obj fuzz_scene fuzz_faces
                                       fuzz_grasps fuzz_hand_profile fuzz_urdf)
