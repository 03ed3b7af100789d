# problems: the gait trainer's and the ergometer's mathematical problems, one
# folder per system (README.md there says which folder may include which).
add_library(synth_problems STATIC
  ${PROJECT_BINARY_DIR}/embedded_data.cc
  # gait/: the patient's gait cycle, the ankle path, fits over one cycle
  gait/gait_data.cc
  gait/ankle_trajectory.cc
  gait/cycle_fit.cc
  # linkage/: the four-bar whose coupler point carries the ankle
  linkage/cam_proxy.cc
  linkage/path_synthesis_problem.cc
  linkage/path_synthesis_search.cc
  linkage/design_continuation.cc
  linkage/linkage_evaluation.cc
  linkage/linkage_json.cc
  linkage/similar_design.cc
  linkage/linkage_tolerance.cc
  linkage/motion_bands.cc
  # timing/: the crank's timing, the follower motion, the gears
  timing/timing_map.cc
  timing/timing_function.cc
  timing/follower_profile.cc
  timing/gear_train.cc
  timing/timing_json.cc
  # cam/: the cam that makes the timing, proved by simulation
  cam/cam_center.cc
  cam/cam_design.cc
  cam/cam_figures.cc
  cam/cam_peaks.cc
  cam/cam_on_circle.cc
  cam/cam_alpha_choice.cc
  cam/cam_simulation.cc
  cam/cam_json.cc
  # machine/: the mechanism as a whole, its adjustments and its families
  machine/machine_layout.cc
  machine/machine_extent.cc
  machine/adjustable_machine.cc
  machine/machine_family.cc
  machine/tradeoff_front.cc
  machine/motion_safety.cc
  machine/hip_window.cc
  # dynamics/: the machine as a drive: torques, powers, pin loads, the cam's force closure
  dynamics/planar_dynamics.cc
  dynamics/trainer_bodies.cc
  dynamics/drive_dynamics.cc
  dynamics/cam_closure.cc
  dynamics/machine_masses.cc
  dynamics/bill_of_materials.cc
  # sensing/: accelerometers on a subject pedalling an ergometer
  sensing/pedalling_motion.cc
  sensing/sensor_error.cc
  sensing/sensor_placement.cc
  sensing/sensor_study.cc
  sensing/recording.cc)
target_link_libraries(synth_problems PUBLIC synth_geometry synth_solvers nlohmann_json::nlohmann_json)
