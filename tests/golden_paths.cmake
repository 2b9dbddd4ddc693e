# Fails when a golden file holds an absolute path (tests/README.md): a golden
# file made in one checkout must not name that checkout's folders, or every
# regeneration elsewhere rewrites it and hides a real change among the paths.
#   cmake -DGOLDEN_ROOT=<folder> [-DGOLDEN_FOLDER_NAME=golden] -P golden_paths.cmake
# scans every file in a folder named GOLDEN_FOLDER_NAME below GOLDEN_ROOT. An absolute
# path is a quoted string of at least two segments starting with / (JSON), or
# such a word in a PLY comment or obj_info line.

if(NOT GOLDEN_ROOT)
  message(FATAL_ERROR "golden_paths.cmake: give -DGOLDEN_ROOT=<folder>")
endif()
if(NOT GOLDEN_FOLDER_NAME)
  set(GOLDEN_FOLDER_NAME golden)
endif()
file(GLOB_RECURSE files "${GOLDEN_ROOT}/*")
set(found "")
set(scanned 0)
foreach(path IN LISTS files)
  if(NOT path MATCHES "/${GOLDEN_FOLDER_NAME}/[^/]+$")
    continue()
  endif()
  math(EXPR scanned "${scanned} + 1")
  # file(STRINGS) reads the printable runs of a binary file too (a binary
  # PLY's header).
  file(STRINGS "${path}" lines REGEX "\"/[^\"/ ]+/|^(comment|obj_info) (.* )?/[^/ ]+/")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH name "${GOLDEN_ROOT}" "${path}")
    string(STRIP "${line}" line)
    string(APPEND found "  ${name}: ${line}\n")
  endforeach()
endforeach()
if(scanned EQUAL 0)
  message(FATAL_ERROR "golden_paths.cmake: no golden file below ${GOLDEN_ROOT}")
endif()
if(NOT found STREQUAL "")
  message(FATAL_ERROR "Golden files hold absolute paths (a test gives its inputs as paths in the source tree, tests/golden.cmake):\n${found}")
endif()
message(STATUS "${scanned} golden files, none holds an absolute path")
