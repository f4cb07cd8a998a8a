find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE DEMDFN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(demdfn_tests ${DEMDFN_TEST_SOURCES})
target_link_libraries(demdfn_tests PRIVATE demdfn::lib GTest::gtest GTest::gtest_main demdfn_opencv
  demdfn_warnings)
target_compile_definitions(demdfn_tests PRIVATE
  DEMDFN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMDFN_BINARY="$<TARGET_FILE:demdfn>"
  DEMDFN_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(demdfn_tests demdfn)
gtest_discover_tests(demdfn_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
