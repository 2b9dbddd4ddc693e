touchgrasp_add_children()
find_package(Threads REQUIRED)
touchgrasp_module(grasp
  SOURCES grasp.cpp grasps_io.cpp
  DEPENDS touchgrasp_faces touchgrasp_hand touchgrasp_geometry touchgrasp_core Threads::Threads)
