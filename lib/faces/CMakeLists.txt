touchgrasp_module(faces
  SOURCES faces.cpp faces_io.cpp
  DEPENDS touchgrasp_cloud_geometry touchgrasp_core ${PCL_LIBRARIES})
target_include_directories(touchgrasp_faces SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
