cmake_minimum_required(VERSION 3.25)
project(glff VERSION 0.1.0 LANGUAGES C CXX)

# glff: the OpenGL 1.x fixed-function pipeline in software, matching Mesa 22.3 llvmpipe.
option(GLFF_BUILD_TESTS "Build the unit tests" ON)
option(GLFF_BUILD_CONFORMANCE "Build the tools and tests that link Mesa's OSMesa" ON)
option(GLFF_LIBFUZZER "Build the fuzz targets of tests/fuzz as libFuzzer binaries (clang; ./run fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(GNUInstallDirs)
# Only the GL headers (<GL/gl.h>, from mesa-common-dev); glff never links libGL.
find_path(GLFF_GL_INCLUDE_DIR GL/gl.h REQUIRED)

# Warnings and floating-point flags for every glff target, in one place.
#  -ffp-contract=off: Mesa rounds a*b+c twice where it does not ask for a fused multiply-add;
#                     letting the compiler fuse would change the last bit (mesa_rules.h fuses
#                     explicitly where llvmpipe does).
#  no -ffast-math:    reassociation and reciprocal approximations would break bit-exactness.
#  no -march=native:  CI may run on another CPU; FMA use is decided at run time.
add_library(glff_options INTERFACE)
target_compile_options(glff_options INTERFACE -Wall -Wextra -ffp-contract=off -fno-fast-math)
# GLM (Debian's libglm-dev, header only) as it comes: no GLM_FORCE_INTRINSICS and no aligned
# types, so its arithmetic is plain scalar code under the flags above. glff uses it for the double
# arithmetic of the precise mode, where no Mesa bit pattern is to be matched.
find_package(glm REQUIRED)
target_link_libraries(glff_options INTERFACE glm::glm)
# The raster threads (glff/raster_threads.cpp).
find_package(Threads REQUIRED)
target_link_libraries(glff_options INTERFACE Threads::Threads)
target_include_directories(glff_options INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

set(GLFF_SOURCES
  glff/api_arrays.cpp glff/api_attrib.cpp glff/api_fog.cpp glff/api_get.cpp glff/api_matrix.cpp glff/api_readpixels.cpp
  glff/api_state.cpp glff/api_stipple.cpp glff/api_vertex.cpp glff/clip.cpp glff/context.cpp
  glff/framebuffer.cpp glff/lighting.cpp glff/vertex_avx2.cpp glff/vertex_avx512.cpp glff/matrix.cpp glff/mesa_rules.cpp
  glff/api_texture.cpp glff/pipeline.cpp glff/raster.cpp glff/raster_avx2.cpp glff/raster_points_lines.cpp glff/raster_threads.cpp glff/transform.cpp
  glff/unimplemented.cpp glff/validate.cpp glff/api_dispatch.cpp glff/display_list.cpp glff/vbo_exec.cpp)
add_library(glff_objects OBJECT ${GLFF_SOURCES})
# Inside the libraries, calls to glff's own functions and to the templates it instantiates bind
# directly (no PLT): inline functions are hidden, and no exported function is taken to be
# interposable. (A std::vector push_back through the PLT was 15% of an immediate-mode frame.)
target_compile_options(glff_objects PRIVATE -fvisibility-inlines-hidden -fno-semantic-interposition)
# The per-instruction-set objects of the vertex stage and the span shader (lanes.h); elsewhere they
# compile to stubs. Always optimised, Debug builds too: at -O0 the inline helpers they share with
# the rest of the library would be emitted in them, compiled for AVX, and the linker could pick
# those copies for the whole library (isa_objects checks that nothing but the entry points is
# defined there).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64|i.86")
  set_source_files_properties(glff/vertex_avx2.cpp glff/raster_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-O2")
  set_source_files_properties(glff/vertex_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-O2")
endif()
target_link_libraries(glff_objects PUBLIC glff_options)
target_include_directories(glff_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/glff)

# glff::glff — the C++ API (glff::Context). Exports no gl* symbol.
add_library(glff SHARED $<TARGET_OBJECTS:glff_objects>)
add_library(glff::glff ALIAS glff)
target_link_libraries(glff PUBLIC $<BUILD_INTERFACE:glff_options>)
target_include_directories(glff PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(glff PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME glff)

# glff::osmesa — the drop-in: OSMesa* and gl* with the standard C ABI.
add_library(glff_osmesa SHARED glff/osmesa.cpp $<TARGET_OBJECTS:glff_objects>)
add_library(glff::osmesa ALIAS glff_osmesa)
target_link_libraries(glff_osmesa PRIVATE glff_options)
target_include_directories(glff_osmesa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/glff PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include/GL/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/glff-osmesa>)
set_target_properties(glff_osmesa PROPERTIES OUTPUT_NAME glff-osmesa VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME osmesa)
target_link_options(glff_osmesa PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/glff-osmesa.map")
set_target_properties(glff_osmesa PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/glff-osmesa.map)

# --- install: libraries, headers, pkg-config and a CMake package ---
install(TARGETS glff glff_osmesa EXPORT glffTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/glff DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/GL/osmesa.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glff-osmesa/GL)
install(EXPORT glffTargets NAMESPACE glff:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glff)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/glffConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/glffConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glff)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glffConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glffConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/glffConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glff)
configure_file(cmake/glff-osmesa.pc.in ${CMAKE_CURRENT_BINARY_DIR}/glff-osmesa.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glff-osmesa.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(GLFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLFF_BUILD_CONFORMANCE)
  add_subdirectory(conformance)
  add_subdirectory(tools)
endif()
if(GLFF_LIBFUZZER)
  add_subdirectory(tests/fuzz)
endif()
