touchgrasp_add_children()
find_package(Threads REQUIRED)
touchgrasp_module(grasp
  SOURCES grasp.cpp grasps_io.cpp qhull_hull.cpp quality.cpp mass_centre.cpp antipodal.cpp planner.cpp grasp_options.cpp
  DEPENDS touchgrasp_faces touchgrasp_hand touchgrasp_cloud_geometry touchgrasp_core Threads::Threads)
# qhull (reentrant C library, Debian libqhull-dev), run in qhull_hull.cpp only: the 6D wrench hull of
# quality.cpp and the cloud's 3D hull of mass_centre.cpp.
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
target_link_libraries(touchgrasp_grasp PRIVATE ${QHULL_R_LIBRARY})
