# Helpers shared by every lib/, tools/ and tests/ folder, so each folder's
# CMakeLists.txt is a few declarative lines.

# touchgrasp_module(NAME SOURCES... DEPENDS targets...)
# Defines the static library touchgrasp_<NAME> from lib/<NAME>/. Headers are
# included as "<NAME>/header.h" (lib/ is the include root).
function(touchgrasp_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(touchgrasp_${name} STATIC ${ARG_SOURCES})
  target_include_directories(touchgrasp_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(touchgrasp_${name} PUBLIC ${ARG_DEPENDS})
  target_compile_options(touchgrasp_${name} PRIVATE ${TOUCHGRASP_WARNINGS})
  set_target_properties(touchgrasp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(TOUCHGRASP_FUZZ AND name IN_LIST TOUCHGRASP_FUZZ_COVERAGE_MODULES)
    target_compile_options(touchgrasp_${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# touchgrasp_tool(NAME SOURCES... DEPENDS targets...)
# Defines the executable NAME from tools/NAME/; all tools land in build/bin.
function(touchgrasp_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_compile_options(${name} PRIVATE ${TOUCHGRASP_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# touchgrasp_unit_test(NAME SOURCES... DEPENDS targets...)
# A GoogleTest executable registered with ctest (label "unit").
function(touchgrasp_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  # Shared test helpers: #include "support/<helper>.h" (tests/support/).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${TOUCHGRASP_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TOUCHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TOUCHGRASP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  include(GoogleTest)
  # gtest_discover_tests takes PROPERTIES as name/value pairs, so a list value
  # must have its semicolons escaped to stay one value.
  set(labels unit ${ARG_LABELS})
  string(REPLACE ";" "\\;" labels "${labels}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# Sets `var` to TRUE when every named target exists in this build (a tool may
# be switched off, or its dependency missing), else FALSE: for tests that run
# several tools.
function(touchgrasp_targets_exist var)
  set(all TRUE)
  foreach(target ${ARGN})
    if(NOT TARGET ${target})
      set(all FALSE)
    endif()
  endforeach()
  set(${var} ${all} PARENT_SCOPE)
endfunction()

# add_subdirectory for every direct child of the current folder that has a
# CMakeLists.txt, in name order, so adding a module or a tool touches no
# shared file.
function(touchgrasp_add_children)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
