# The page template becomes a C++ string at configure time (re-run when it
# changes), so the page is one source file that a browser can also open.
set(page_source ${CMAKE_CURRENT_SOURCE_DIR}/page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page_source})
file(READ ${page_source} page_text)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/page_template.h.new
  "#pragma once\n// Generated from lib/view/page.html by lib/view/CMakeLists.txt.\nnamespace tg {\n"
  "inline constexpr char kPageTemplate[] = R\"TGPAGE(${page_text})TGPAGE\";\n}  // namespace tg\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/page_template.h.new ${CMAKE_CURRENT_BINARY_DIR}/generated/view/page_template.h COPYONLY)

# three.js r111 from Debian's libjs-three; view-run also takes --three-dir
# and TOUCHGRASP_THREE_DIR, and fails naming the file when it is missing.
find_path(TOUCHGRASP_THREE_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT TOUCHGRASP_THREE_DIR)
  message(WARNING "three.min.js not found (install libjs-three): view-run will need --three-dir")
  set(three_dir /usr/share/javascript/three)
else()
  set(three_dir ${TOUCHGRASP_THREE_DIR})
endif()

touchgrasp_module(view
  SOURCES view_run.cpp
  DEPENDS touchgrasp_sim touchgrasp_grasp touchgrasp_faces touchgrasp_object_mesh touchgrasp_robot touchgrasp_scene touchgrasp_core)
target_include_directories(touchgrasp_view PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(touchgrasp_view PRIVATE TOUCHGRASP_THREE_DIR_DEFAULT="${three_dir}")
