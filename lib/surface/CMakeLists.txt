touchgrasp_module(surface
  SOURCES sampling.cpp surface_options.cpp mesh_distance.cpp mesh_topology.cpp deviation.cpp simplify.cpp shapes.cpp simulation_copy.cpp
  DEPENDS touchgrasp_core CGAL::CGAL)
