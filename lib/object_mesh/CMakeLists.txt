touchgrasp_module(object_mesh
  SOURCES sampling.cpp object_mesh_options.cpp mesh_distance.cpp mesh_topology.cpp deviation.cpp simplify.cpp convex_hull.cpp shapes.cpp simulation_copy.cpp
  DEPENDS touchgrasp_core CGAL::CGAL)
# qhull's macros (core/qhull_hull.h) stay out of the unity batches' CGAL code.
set_source_files_properties(convex_hull.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
