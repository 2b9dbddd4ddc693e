touchgrasp_module(geometry
  SOURCES pca.cpp polygon.cpp triangulation.cpp triangulation_cgal.cpp
  DEPENDS touchgrasp_core CGAL::CGAL)
