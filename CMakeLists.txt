cmake_minimum_required(VERSION 3.20)
project(demdfn VERSION 0.1.0 LANGUAGES CXX)

set(DEMDFN_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DEMDFN_TOP_LEVEL ON)
endif()
option(DEMDFN_BUILD_TESTS "Build the GoogleTest suite" ${DEMDFN_TOP_LEVEL})
option(DEMDFN_BUILD_BENCH "Build the Google Benchmark targets" ${DEMDFN_TOP_LEVEL})
option(DEMDFN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Off by default: the step kernels of every x86-64 instruction set are in the binary and chosen
# at run time (see below), so a portable build runs at full speed on any x86-64 machine.
option(DEMDFN_NATIVE "Compile everything for the building machine's processor (-march=native)" OFF)
option(DEMDFN_MPI "Build the MPI study runner when MPI (Debian's libopenmpi-dev) is found" ON)
option(DEMDFN_PYTHON "Build the Python module (python/: import demdfn)" ${DEMDFN_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# No contraction of a*b+c into fused multiply-adds: the results are then the same bits with
# every instruction set (vector units and scalar code round every operation alike), so state
# hashes depend neither on the machine that built the program nor on the kernel path it runs.
add_compile_options(-ffp-contract=off)
if(DEMDFN_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

include(${PROJECT_SOURCE_DIR}/cmake/opencv.cmake)

# GDAL/OGR (Debian's libgdal-dev ships GDAL's CMake package): GIS trace maps and target
# areas (Shapefile, GeoPackage, ...), their CRS, and GIS exports of networks.
find_package(GDAL CONFIG REQUIRED)
# libpng (Debian libpng-dev): the figures' PNG files without row filters
# (plot/detail/png_file.hpp).
find_package(PNG REQUIRED)

add_library(demdfn_warnings INTERFACE)
target_compile_options(demdfn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(DEMDFN_SANITIZE)
  target_compile_options(demdfn_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(demdfn_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One library holds every component; new source files under src/ are picked up automatically.
file(GLOB_RECURSE DEMDFN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
# The MPI study runner is its own library (below), so that MPI's flags reach no other file.
list(FILTER DEMDFN_SOURCES EXCLUDE REGEX "/study/mpi_queue(_absent)?\\.cpp$")
# The optimal-window table of the paper study, compiled in for `demdfn recommend`.
set(DEMDFN_SHIPPED_TABLE ${PROJECT_SOURCE_DIR}/data/optimal_windows.csv)
file(READ ${DEMDFN_SHIPPED_TABLE} DEMDFN_SHIPPED_TABLE_TEXT)
configure_file(${PROJECT_SOURCE_DIR}/cmake/shipped_table.cpp.in ${PROJECT_BINARY_DIR}/generated/shipped_table.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEMDFN_SHIPPED_TABLE})
# The step kernels of the wider x86-64 instruction sets (src/solver/kernels/step_kernels_<set>.cpp)
# are compiled apart with that set's flags and linked into the same library; the program runs
# the best one the processor has (core/instruction_set.hpp, ARCHITECTURE.md "Build flags").
list(FILTER DEMDFN_SOURCES EXCLUDE REGEX "/step_kernels_avx(2|512)\\.cpp$")
set(DEMDFN_KERNEL_OBJECTS "")
# The Python module links the library into a shared object: position-independent code, with
# calls inside the library still inlined and bound locally (as in the executable's -fPIE).
function(demdfn_shared_code target)
  if(DEMDFN_PYTHON)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()
function(demdfn_kernel_path set arch)
  add_library(demdfn_kernels_${set} OBJECT ${PROJECT_SOURCE_DIR}/src/solver/kernels/step_kernels_${set}.cpp)
  target_compile_options(demdfn_kernels_${set} PRIVATE -march=${arch})
  target_include_directories(demdfn_kernels_${set} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(demdfn_kernels_${set} PRIVATE OpenMP::OpenMP_CXX fmt::fmt demdfn_warnings)
  demdfn_shared_code(demdfn_kernels_${set})
  set(DEMDFN_KERNEL_OBJECTS ${DEMDFN_KERNEL_OBJECTS} $<TARGET_OBJECTS:demdfn_kernels_${set}> PARENT_SCOPE)
endfunction()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  demdfn_kernel_path(avx2 x86-64-v3)
  demdfn_kernel_path(avx512 x86-64-v4)
endif()
add_library(demdfn_lib STATIC ${DEMDFN_SOURCES} ${PROJECT_BINARY_DIR}/generated/shipped_table.cpp
  ${DEMDFN_KERNEL_OBJECTS})
add_library(demdfn::lib ALIAS demdfn_lib)
demdfn_shared_code(demdfn_lib)
if(DEMDFN_KERNEL_OBJECTS)
  target_compile_definitions(demdfn_lib PRIVATE DEMDFN_X86_KERNELS)
endif()
target_include_directories(demdfn_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(demdfn_lib
  PUBLIC OpenMP::OpenMP_CXX fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus demdfn_opencv GDAL::GDAL PNG::PNG demdfn_warnings)
target_compile_definitions(demdfn_lib PUBLIC DEMDFN_VERSION="${PROJECT_VERSION}")

# The MPI study runner (study/mpi_queue.cpp) with OpenMPI, or without MPI its stand-in that
# says so (study/mpi_queue_absent.cpp); only the program links it.
if(DEMDFN_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only, without the old C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(DEMDFN_MPI AND MPI_CXX_FOUND)
  add_library(demdfn_mpi STATIC ${PROJECT_SOURCE_DIR}/src/study/mpi_queue.cpp)
  target_link_libraries(demdfn_mpi PUBLIC demdfn::lib PRIVATE MPI::MPI_CXX demdfn_warnings)
  message(STATUS "demdfn: MPI study runner, launched with ${MPIEXEC_EXECUTABLE}")
else()
  add_library(demdfn_mpi STATIC ${PROJECT_SOURCE_DIR}/src/study/mpi_queue_absent.cpp)
  target_link_libraries(demdfn_mpi PUBLIC demdfn::lib PRIVATE demdfn_warnings)
  message(STATUS "demdfn: without the MPI study runner (DEMDFN_MPI=${DEMDFN_MPI}; needs libopenmpi-dev)")
endif()

# The command-line program: one file per subcommand group, each registering itself in main.cpp.
file(GLOB DEMDFN_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/demdfn/*.cpp)
add_executable(demdfn ${DEMDFN_APP_SOURCES})
target_include_directories(demdfn PRIVATE ${PROJECT_SOURCE_DIR}/apps/demdfn)
target_link_libraries(demdfn PRIVATE demdfn::lib demdfn_mpi CLI11::CLI11 demdfn_warnings)
install(TARGETS demdfn RUNTIME DESTINATION bin)

# The libFuzzer program of the readers is a project of its own (fuzz/CMakeLists.txt: clang).

if(DEMDFN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEMDFN_PYTHON)
  add_subdirectory(python)
endif()
if(DEMDFN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
