# Fault tests (docs/reliability.md): each case of fault_case.sh is one ctest
# faults.<case>, run in its own folder under the build tree.
if(NOT TARGET sample-surface)
  return()
endif()
set(fault_driver ${CMAKE_CURRENT_SOURCE_DIR}/fault_case.sh)
set(fault_cases unwritable-folder full-disk concurrent-writers)
foreach(fault_case IN LISTS fault_cases)
  add_test(NAME faults.${fault_case}
    COMMAND ${fault_driver} ${fault_case} ${PROJECT_BINARY_DIR}/faults/${fault_case}
            ${PROJECT_SOURCE_DIR}/data $<TARGET_FILE:sample-surface>)
  set_tests_properties(faults.${fault_case} PROPERTIES LABELS faults TIMEOUT 300)
endforeach()
if(TARGET simulate-explore)
  foreach(fault_case sigint-explore sigterm-explore)
    add_test(NAME faults.${fault_case}
      COMMAND ${fault_driver} ${fault_case} ${PROJECT_BINARY_DIR}/faults/${fault_case}
              ${PROJECT_SOURCE_DIR}/data $<TARGET_FILE:sample-surface> $<TARGET_FILE:simulate-explore>)
    set_tests_properties(faults.${fault_case} PROPERTIES LABELS faults TIMEOUT 300)
  endforeach()
endif()
# Physics faults (physics_fault_case.sh): scenes, meshes and robots written by
# the case into its folder; simulate-explore refuses them clearly or runs sanely.
if(TARGET simulate-explore)
  set(physics_fault_cases object-intersects-robot mesh-100-times-too-large zero-mass-link negative-mass-link
      massless-moving-link open-mesh non-manifold-mesh)
  foreach(fault_case IN LISTS physics_fault_cases)
    add_test(NAME faults.${fault_case}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/physics_fault_case.sh ${fault_case} ${PROJECT_BINARY_DIR}/faults/${fault_case}
              ${PROJECT_SOURCE_DIR}/data $<TARGET_FILE:simulate-explore>)
    set_tests_properties(faults.${fault_case} PROPERTIES LABELS faults TIMEOUT 300)
  endforeach()
endif()
if(TARGET execute-grasp AND TARGET extract-faces AND TARGET filter-grasps)
  foreach(fault_case sigint-execute sigterm-execute)
    add_test(NAME faults.${fault_case}
      COMMAND ${fault_driver} ${fault_case} ${PROJECT_BINARY_DIR}/faults/${fault_case}
              ${PROJECT_SOURCE_DIR}/data $<TARGET_FILE:sample-surface> $<TARGET_FILE:extract-faces>
              $<TARGET_FILE:filter-grasps> $<TARGET_FILE:execute-grasp>)
    set_tests_properties(faults.${fault_case} PROPERTIES LABELS faults TIMEOUT 300)
  endforeach()
endif()
