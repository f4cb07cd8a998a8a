find_package(benchmark REQUIRED)
add_executable(demdfn_bench bench_step.cpp)
target_link_libraries(demdfn_bench PRIVATE demdfn::lib benchmark::benchmark demdfn_warnings)

# DFN insertion into a bonded lattice (couple_fractures); run via bench/run_dfn_insert.sh.
add_executable(demdfn_bench_dfn bench_dfn_insert.cpp)
target_link_libraries(demdfn_bench_dfn PRIVATE demdfn::lib benchmark::benchmark demdfn_warnings)
