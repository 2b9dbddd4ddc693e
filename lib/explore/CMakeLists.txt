touchgrasp_module(explore
  SOURCES spatial_hash_grid.cpp potential_field.cpp contact_recorder.cpp reconfiguration.cpp
          exploration_field.cpp estimate.cpp sensor_normal.cpp explorer.cpp explorer_options.cpp
  DEPENDS touchgrasp_core touchgrasp_scene touchgrasp_cloud_geometry touchgrasp_robot touchgrasp_sim)
