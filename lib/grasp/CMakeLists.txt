touchgrasp_add_children()
find_package(Threads REQUIRED)
touchgrasp_module(grasp
  SOURCES grasp.cpp grasps_io.cpp quality.cpp mass_centre.cpp antipodal.cpp planner.cpp grasp_options.cpp
  DEPENDS touchgrasp_faces touchgrasp_hand touchgrasp_cloud_geometry touchgrasp_core Threads::Threads)
