# OpenCV (core, imgproc, imgcodecs only) from Debian's libopencv-imgproc-dev and
# libopencv-imgcodecs-dev, which ship no CMake package file: the pieces located directly, as
# the interface target demdfn_opencv (the main project and fuzz/ include this).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND OPENCV_LIBRARIES ${OPENCV_${module}_LIBRARY})
endforeach()
add_library(demdfn_opencv INTERFACE)
target_include_directories(demdfn_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(demdfn_opencv INTERFACE ${OPENCV_LIBRARIES})
