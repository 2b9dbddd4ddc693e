# Crash inputs found by fuzzing (manifest.txt, docs/reliability.md): each one
# runs through the tool that reads it, which must refuse it cleanly (exit 2,
# stderr naming the file, no output file) instead of crashing.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt lines)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt)
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words file tool)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    message(FATAL_ERROR "tests/regressions/manifest.txt: no file ${file}")
  endif()
  if(NOT TARGET ${tool})
    message(FATAL_ERROR "tests/regressions/manifest.txt: ${file}: no tool target ${tool}")
  endif()
  set(arguments)
  foreach(word IN LISTS words)
    string(REPLACE "@FILE@" "${CMAKE_CURRENT_SOURCE_DIR}/${file}" word "${word}")
    string(REPLACE "@DATA@" "${PROJECT_SOURCE_DIR}/data" word "${word}")
    list(APPEND arguments "${word}")
  endforeach()
  string(REPLACE "/" "." name "${file}")
  # The error must name the input (NAME_WE: a scene wrapper and its URDF share a stem).
  get_filename_component(base_name "${file}" NAME_WE)
  string(REPLACE "." "\\." base_regex "${base_name}")
  touchgrasp_exit_test(NAME regressions.${name} EXIT_CODE 2 STDERR_MATCHES "${base_regex}" NO_FILES_CREATED
    COMMAND ${tool} ${arguments} LABELS regressions)
endforeach()
