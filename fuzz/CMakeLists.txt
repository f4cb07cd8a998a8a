# The libFuzzer program of the readers (scripts/fuzz.sh), a project of its own because it is
# compiled by clang: only the sources that read bytes (the TOML config and its descriptor
# tables, the fracture files, checkpoints and model states, the image headers, the GIS entry)
# are compiled here, with coverage for the fuzzer and AddressSanitizer + UBSan; everything
# else they call comes from the release build's library (gcc, uninstrumented), so a fuzz
# build costs 21 compilations instead of the whole library's 165. The linker takes a
# member of that library only for a symbol these objects leave undefined, so no function is
# there twice.
#   cmake -S fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
#         -DDEMDFN_LIBRARY=build/release/libdemdfn_lib.a
cmake_minimum_required(VERSION 3.20)
project(demdfn_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(DEMDFN_LIBRARY "" CACHE FILEPATH "the release build's libdemdfn_lib.a")
if(NOT EXISTS "${DEMDFN_LIBRARY}")
  message(FATAL_ERROR "fuzz/: DEMDFN_LIBRARY='${DEMDFN_LIBRARY}': build the release preset first")
endif()

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(PNG REQUIRED)
include(${root}/cmake/opencv.cmake)

# The readers: what a fuzz target's input reaches before it is read or refused. The config's
# descriptor tables (config_sections.cpp, dfn_sections.cpp: two thirds of the compile time)
# come from the release library: the values they take pass through the key reader and
# checker, which are instrumented here.
set(readers
  config/toml_reader config/config_value config/key_reader config/key_checker
  config/config_parser config/config_rules config/descriptor config/config_text
  config/config_error
  dfn/fracture_io dfn/fracpaq_io dfn/csv_io dfn/json_io dfn/text_input dfn/ogr_reader
  io/input_file io/checkpoint solver/model_state imaging/image_reader)
list(TRANSFORM readers PREPEND ${root}/src/)
list(TRANSFORM readers APPEND .cpp)

add_executable(demdfn_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/libfuzzer_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_targets.cpp ${readers})
target_include_directories(demdfn_fuzz PRIVATE ${root}/src)
target_compile_definitions(demdfn_fuzz PRIVATE DEMDFN_VERSION="fuzz")
target_compile_options(demdfn_fuzz PRIVATE -O1 -g1 -ffp-contract=off
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(demdfn_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(demdfn_fuzz PRIVATE ${DEMDFN_LIBRARY} OpenMP::OpenMP_CXX fmt::fmt
  nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus demdfn_opencv GDAL::GDAL PNG::PNG)
