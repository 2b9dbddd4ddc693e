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
