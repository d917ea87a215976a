# The runtime API's reference, from the Doxygen comments of the installed headers
# (SG_PUBLIC_HEADERS, cmake/install.cmake): `cmake --build build --target docs` writes
# build/docs/html/index.html. The test runtime_api_docs runs the same Doxygen into a temporary
# folder and fails on any warning, an undocumented public name among them. Without Doxygen
# (it is a documentation tool, not a build need) neither exists.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no `docs` target and no runtime_api_docs test")
  return()
endif()
# Through the include root, so that the reference shows #include <sphereguard/...>.
list(TRANSFORM SG_PUBLIC_HEADERS PREPEND "${SG_INCLUDE_ROOT}/sphereguard/" OUTPUT_VARIABLE _sg_doc_inputs)
string(JOIN " " SG_DOXYGEN_INPUT ${_sg_doc_inputs})
set(SG_DOXYGEN_OUTPUT ${PROJECT_BINARY_DIR}/docs)
set(SG_DOXYGEN_WARN_AS_ERROR NO)
configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(docs
  COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Doxygen: the runtime API's reference in ${SG_DOXYGEN_OUTPUT}/html/index.html"
  VERBATIM)
if(SPHEREGUARD_BUILD_TESTS AND NOT SPHEREGUARD_RUNTIME_ONLY)
  add_test(NAME runtime_api_docs
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/runtime/api_docs_test.sh ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
