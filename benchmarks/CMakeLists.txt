find_package(benchmark REQUIRED)
add_executable(synth_benchmarks synthesis_benchmark.cc)
target_link_libraries(synth_benchmarks PRIVATE synth_app benchmark::benchmark)
