# libFuzzer targets, one per file parser (configure with clang++ and
# -DSYNTH_FUZZ=ON; scripts/fuzz.sh does it and runs each for a bounded time).
foreach(name fuzz_gait_json fuzz_gait_csv fuzz_points_csv fuzz_csv_table fuzz_linkage_json fuzz_timing_json
             fuzz_design_config fuzz_sweep_shard fuzz_tradeoff_shard fuzz_cam_timing fuzz_accel_params fuzz_recording
             fuzz_patients_csv)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE synth_app)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
