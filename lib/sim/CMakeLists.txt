touchgrasp_module(sim
  SOURCES simulation.cpp simulation_options.cpp sensor_surface.cpp snapshot.cpp object_mass.cpp demo.cpp pose_recorder.cpp
  DEPENDS touchgrasp_robot touchgrasp_scene touchgrasp_surface touchgrasp_core PkgConfig::ODE)
