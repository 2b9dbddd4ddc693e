touchgrasp_module(object_mesh
  SOURCES sampling.cpp object_mesh_options.cpp mesh_distance.cpp mesh_topology.cpp deviation.cpp simplify.cpp shapes.cpp simulation_copy.cpp
  DEPENDS touchgrasp_core CGAL::CGAL)
