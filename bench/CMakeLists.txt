find_package(benchmark REQUIRED)
add_executable(demdfn_bench bench_step.cpp)
target_link_libraries(demdfn_bench PRIVATE demdfn::lib benchmark::benchmark demdfn_warnings)

# DFN insertion into a bonded lattice (couple_fractures); run via bench/run_dfn_insert.sh.
add_executable(demdfn_bench_dfn bench_dfn_insert.cpp)
target_link_libraries(demdfn_bench_dfn PRIVATE demdfn::lib benchmark::benchmark demdfn_warnings)

# The per-stage roofline table (bench/roofline.sh): stage times, bytes and flops per
# particle-step, against a triad and the peak arithmetic measured in the same run.
add_executable(demdfn_roofline roofline.cpp machine_limits.cpp)
target_link_libraries(demdfn_roofline PRIVATE demdfn::lib demdfn_warnings)
# Its peak-arithmetic loops are compiled per path by target attributes, which GCC cannot
# inline into from a -march=native baseline (DEMDFN_NATIVE): this file keeps the portable one.
if(DEMDFN_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(machine_limits.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64")
endif()

# Grid phases a window sweep needs, and its cost against earlier versions' sweep, on the crack
# models of a study run with --keep-states (docs/coordination.md, "Grid phases").
add_executable(demdfn_grid_phases grid_phase_convergence.cpp)
target_link_libraries(demdfn_grid_phases PRIVATE demdfn::lib demdfn_warnings)
