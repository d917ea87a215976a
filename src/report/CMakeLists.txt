# Report images and the HTML index (OpenCV only inside the .cpp files).
# Debian ships OpenCVConfig.cmake only with the full libopencv-dev meta package; the three
# module packages the report needs (libopencv-{core,imgproc,imgcodecs}-dev) carry just the
# headers and libraries, so fall back to finding those directly.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(OpenCV_FOUND)
  set(SG_OPENCV_LIBS ${OpenCV_LIBS})
  set(SG_OPENCV_INCLUDE_DIRS ${SG_OPENCV_INCLUDE_DIRS})
else()
  find_path(SG_OPENCV_INCLUDE_DIRS opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  set(SG_OPENCV_LIBS)
  foreach(module core imgproc imgcodecs)
    find_library(SG_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
    list(APPEND SG_OPENCV_LIBS ${SG_OPENCV_${module}_LIBRARY})
  endforeach()
  message(STATUS "report: OpenCV modules from ${SG_OPENCV_INCLUDE_DIRS}: ${SG_OPENCV_LIBS}")
endif()
# The 3D viewer's script (viewer.js) compiled in as one string; viewer.cpp inlines it into
# viewer.html beside three.js. Editing the script re-runs this configure step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js SG_VIEWER_SCRIPT)
configure_file(viewer_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_script.cpp @ONLY)
add_library(sphereguard_report
  canvas.cpp
  style.cpp
  renderer.cpp
  plot.cpp
  format.cpp
  link_findings.cpp
  link_figure.cpp
  robot_scene.cpp
  robot_figure.cpp
  sim_figures.cpp
  html.cpp
  arm_spheres.cpp
  display_mesh.cpp
  viewer.cpp
  provenance.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_script.cpp
  report.cpp
  tuning_report.cpp
  report_requests.cpp)
add_library(sphereguard::report ALIAS sphereguard_report)
target_link_libraries(sphereguard_report PUBLIC sphereguard::sim sphereguard::fit sphereguard::robot sphereguard::config
  sphereguard::common Eigen3::Eigen
  PRIVATE ${SG_OPENCV_LIBS})
target_include_directories(sphereguard_report SYSTEM PRIVATE ${SG_OPENCV_INCLUDE_DIRS})
target_include_directories(sphereguard_report PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
set_target_properties(sphereguard_report PROPERTIES EXPORT_NAME report OUTPUT_NAME sphereguard_report)
