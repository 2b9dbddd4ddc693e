touchgrasp_module(faces
  SOURCES faces.cpp faces_io.cpp radius_search.cpp
  DEPENDS touchgrasp_cloud_geometry touchgrasp_core ${PCL_LIBRARIES})
target_include_directories(touchgrasp_faces SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# Its own translation unit also in a unity build: faces.cpp includes FLANN
# with hidden visibility (faces/radius_search.h says why that must not reach it).
set_source_files_properties(radius_search.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
