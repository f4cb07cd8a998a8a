find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE DEMDFN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The fuzz targets run in the suite too (test_fuzz_targets.cpp).
add_executable(demdfn_tests ${DEMDFN_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_targets.cpp)
target_include_directories(demdfn_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(demdfn_tests PRIVATE demdfn::lib GTest::gtest GTest::gtest_main demdfn_opencv
  demdfn_warnings)
target_compile_definitions(demdfn_tests PRIVATE
  DEMDFN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMDFN_BINARY="$<TARGET_FILE:demdfn>"
  DEMDFN_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
# The MPI tests run the program under mpirun; built without MPI, they skip.
if(DEMDFN_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(demdfn_tests PRIVATE DEMDFN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(demdfn_tests demdfn)
gtest_discover_tests(demdfn_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The golden state hashes once more on each kernel path forced through DEMDFN_ISA (the run
# above takes the best path of the processor, so that path's forced pass is skipped, as is a
# path the processor lacks).
# The examples and the quick study are apart, so that each stays well inside the timeout.
foreach(set portable avx2 avx512)
  foreach(part examples quick_study)
    if(part STREQUAL "examples")
      set(filter "GoldenHashes/GoldenExample.*")
    else()
      set(filter "GoldenHashes.QuickPaperStudyModels")
    endif()
    add_test(NAME GoldenHashesOnPath.${set}.${part} COMMAND demdfn_tests --gtest_filter=${filter})
    set_tests_properties(GoldenHashesOnPath.${set}.${part} PROPERTIES ENVIRONMENT DEMDFN_ISA=${set}
      TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
endforeach()

# The kernel objects compiled for AVX2 and AVX-512 define no symbol that other code could be
# linked to (an inline function compiled there and picked by the linker for everyone would
# stop a processor without that set).
if(TARGET demdfn_kernels_avx2)
  add_test(NAME KernelPathSymbols COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/python/kernel_symbols.py
    avx2 $<TARGET_OBJECTS:demdfn_kernels_avx2> avx512 $<TARGET_OBJECTS:demdfn_kernels_avx512>)
endif()

# The bad-input battery through the program: every case of tests/bad_input/cli_*.tsv must
# exit with its code and name what was wrong (never a signal, a hang or "internal error").
# The config tables run in process (test_bad_input_battery.cpp).
add_test(NAME BadInputBattery COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/battery.py $<TARGET_FILE:demdfn>
  ${CMAKE_BINARY_DIR}/test-output/bad_input_battery)
set_tests_properties(BadInputBattery PROPERTIES TIMEOUT 600)
