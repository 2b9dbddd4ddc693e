touchgrasp_module(viz
  SOURCES picture.cpp charts.cpp statistics.cpp gnuplot.cpp figures.cpp table.cpp table_chart.cpp collect.cpp render.cpp scene_variant.cpp
  DEPENDS touchgrasp_grasp touchgrasp_faces touchgrasp_scene touchgrasp_core)
