touchgrasp_module(core
  SOURCES error.cpp cloud.cpp mesh.cpp random.cpp file_io.cpp json_io.cpp json_fields.cpp tool.cpp option_list.cpp ply_header.cpp ply_data_reader.cpp ply_read.cpp ply_write.cpp mesh_io.cpp qhull_hull.cpp forked.cpp
  DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11)
# Printed by --version and written into PLY comments.
target_compile_definitions(touchgrasp_core PRIVATE TOUCHGRASP_VERSION_STRING="${TOUCHGRASP_VERSION_STRING}")
# The OBJ reader (mesh_io.cpp) only; the double-precision build of tinyobjloader.
target_link_libraries(touchgrasp_core PRIVATE tinyobjloader::tinyobjloader_double)
# qhull (reentrant C library, Debian libqhull-dev), run in qhull_hull.cpp only.
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
target_link_libraries(touchgrasp_core PUBLIC ${QHULL_R_LIBRARY})
# Its macros stay out of the unity batches of the rest of core.
set_source_files_properties(qhull_hull.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
