touchgrasp_module(sim
  SOURCES simulation.cpp simulation_options.cpp control_command.cpp sim_world.cpp robot_building.cpp object_building.cpp actuation.cpp
          joint_stops.cpp hinge_warm_start.cpp contacts.cpp tactile_sensing.cpp stepping.cpp
          sensor_surface.cpp snapshot.cpp object_mass.cpp demo.cpp pose_recorder.cpp
  DEPENDS touchgrasp_robot touchgrasp_scene touchgrasp_object_mesh touchgrasp_core PkgConfig::ODE)
