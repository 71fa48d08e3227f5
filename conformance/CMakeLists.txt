# The conformance side: the only part of glff that links Mesa's OSMesa.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# OpenImageIO through pkg-config: its Debian CMake package names /usr/include/opencv4, which
# exists only with libopencv-dev.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(glff_conformance STATIC backends.cpp image_diff.cpp)
target_compile_definitions(glff_conformance PUBLIC GL_GLEXT_PROTOTYPES)
target_include_directories(glff_conformance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glff_conformance PUBLIC glff PkgConfig::OSMESA PkgConfig::OIIO glff_options)

# Matrix arithmetic and flags against Mesa (glGetFloatv, glClipPlane/glGetClipPlane readback).
add_executable(matrix_osmesa_check matrix_osmesa_check.cpp)
target_link_libraries(matrix_osmesa_check PRIVATE glff_objects PkgConfig::OSMESA)
add_test(NAME matrix_vs_osmesa COMMAND matrix_osmesa_check 3000 1)

# The drop-in's OSMesa semantics against Mesa's, both loaded with dlopen in one process.
add_executable(osmesa_api_test osmesa_api_test.cpp)
target_include_directories(osmesa_api_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(osmesa_api_test PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME osmesa_api_vs_mesa COMMAND osmesa_api_test $<TARGET_FILE:glff_osmesa>)
