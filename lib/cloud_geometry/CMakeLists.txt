touchgrasp_module(cloud_geometry
  SOURCES pca.cpp polygon.cpp triangulation.cpp triangulation_cgal.cpp
  DEPENDS touchgrasp_core CGAL::CGAL)
