find_package(benchmark REQUIRED)
add_executable(demdfn_bench bench_step.cpp)
target_link_libraries(demdfn_bench PRIVATE demdfn::lib benchmark::benchmark demdfn_warnings)
