# The conformance side: the only part of glff that links Mesa's OSMesa.

# Under the sanitizers (./run sanitize) each case of the large *_osmesa_check programs takes ten
# times as long: they run a sample of every fifth case there, all of them in ./run test.
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(GLFF_CHECK_SAMPLE --every 5)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
# OpenImageIO through pkg-config: its Debian CMake package names /usr/include/opencv4, which
# exists only with libopencv-dev.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(glff_conformance STATIC backends.cpp image_diff.cpp exact_lighting.cpp stiff_cases.cpp)
target_compile_definitions(glff_conformance PUBLIC GL_GLEXT_PROTOTYPES)
target_include_directories(glff_conformance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The shared library, not the object files: its weak stubs for unimplemented entry points must be
# resolved against the strong definitions when the library is linked, never by archive order.
target_include_directories(glff_conformance PUBLIC ${CMAKE_SOURCE_DIR}/glff)
target_link_libraries(glff_conformance PUBLIC glff PkgConfig::OSMESA PkgConfig::OIIO glff_options)

# Matrix arithmetic and flags against Mesa (glGetFloatv, glClipPlane/glGetClipPlane readback).
add_executable(matrix_osmesa_check matrix_osmesa_check.cpp)
target_link_libraries(matrix_osmesa_check PRIVATE glff_objects PkgConfig::OSMESA)
add_test(NAME matrix_vs_osmesa COMMAND matrix_osmesa_check 3000 1)

# Client arrays, glGet* and glReadPixels against Mesa: images, errors, queries, read-backs.
add_executable(arrays_osmesa_check arrays_osmesa_check.cpp)
target_link_libraries(arrays_osmesa_check PRIVATE glff PkgConfig::OSMESA glff_options)
add_test(NAME arrays_vs_osmesa COMMAND arrays_osmesa_check ${GLFF_CHECK_SAMPLE})

# Mesa's vbo module (immediate mode, colour material, list materials, glPopAttrib, back products).
# Texturing against Mesa: objects, errors, queries, random textured draws, arrays, lists.
add_executable(texture_osmesa_check texture_osmesa_check.cpp)
target_link_libraries(texture_osmesa_check PRIVATE glff PkgConfig::OSMESA glff_options)
add_test(NAME texture_vs_osmesa COMMAND texture_osmesa_check ${GLFF_CHECK_SAMPLE})

add_executable(vbo_osmesa_check vbo_osmesa_check.cpp)
target_link_libraries(vbo_osmesa_check PRIVATE glff PkgConfig::OSMESA glff_options)
add_test(NAME vbo_vs_osmesa COMMAND vbo_osmesa_check ${GLFF_CHECK_SAMPLE})

# The draw module's vbuf stage: polygon stipple reaching the unfilled primitives it still holds.
add_executable(vbuf_osmesa_check vbuf_osmesa_check.cpp)
target_link_libraries(vbuf_osmesa_check PRIVATE glff PkgConfig::OSMESA glff_options)
add_test(NAME vbuf_vs_osmesa COMMAND vbuf_osmesa_check ${GLFF_CHECK_SAMPLE})

# The drop-in's OSMesa semantics against Mesa's, both loaded with dlopen in one process.
add_executable(osmesa_api_test osmesa_api_test.cpp)
target_include_directories(osmesa_api_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(osmesa_api_test PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME osmesa_api_vs_mesa COMMAND osmesa_api_test $<TARGET_FILE:glff_osmesa>)

# Scene files: the parser, the call table and the replay (scene.h, scene_replay.h).
add_library(glff_scene STATIC scene.cpp)
target_include_directories(glff_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glff_scene PUBLIC glff_options)
target_sources(glff_conformance PRIVATE random_scene.cpp)
target_link_libraries(glff_conformance PUBLIC glff_scene)

# Every scene of the corpus is a test: glff against llvmpipe within the scene's tolerance and the
# known-differences list. glff-diff writes no images here; run it on the folder for the report.
set(GLFF_SCENE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
file(GLOB_RECURSE GLFF_SCENES RELATIVE ${GLFF_SCENE_DIR} CONFIGURE_DEPENDS ${GLFF_SCENE_DIR}/*.scene)
foreach(scene ${GLFF_SCENES})
  add_test(NAME scene/${scene}
    COMMAND glff-diff --quiet --no-images -j 1 --out ${CMAKE_BINARY_DIR}/scene-tests --only ${scene} ${GLFF_SCENE_DIR})
endforeach()
# Generated scenes from fixed seeds.
add_test(NAME scene/random-seeds-1-40
  COMMAND glff-diff --quiet --no-images -j 2 --out ${CMAKE_BINARY_DIR}/random-tests --random 40 --seed 1)

# The same corpus and generated scenes with every draw rasterized by 2 and by 4 raster threads
# (raster_threads.h): identical to llvmpipe as with one.
# Under the sanitizers, 2 threads and the scalar ISA only (each run costs ten times as much there).
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(GLFF_THREAD_COUNTS 2)
  set(GLFF_LOWER_ISAS scalar)
else()
  set(GLFF_THREAD_COUNTS 2 4)
  set(GLFF_LOWER_ISAS scalar avx2)
endif()
foreach(threads ${GLFF_THREAD_COUNTS})
  add_test(NAME corpus_threads_${threads}
    COMMAND glff-diff --quiet --no-images -j 1 --out ${CMAKE_BINARY_DIR}/threads-${threads} --random 40 --seed 1 ${GLFF_SCENE_DIR})
  set_tests_properties(corpus_threads_${threads} PROPERTIES
    ENVIRONMENT "GLFF_NUM_THREADS=${threads};GLFF_THREAD_MIN_VERTICES=0")
endforeach()

# The same with the vertex stage and the span shader on each instruction set glff dispatches to
# below the host's best (GLFF_ISA; lanes.h): scalar, and AVX2 where the host has AVX-512.
foreach(isa ${GLFF_LOWER_ISAS})
  add_test(NAME corpus_isa_${isa}
    COMMAND glff-diff --quiet --no-images -j 1 --out ${CMAKE_BINARY_DIR}/isa-${isa} --random 40 --seed 1 ${GLFF_SCENE_DIR})
  set_tests_properties(corpus_isa_${isa} PROPERTIES ENVIRONMENT "GLFF_ISA=${isa}")
endforeach()

# The same with every draw lit by the general lighting path instead of the specialised kernels
# (not under the sanitizers, where the corpus_isa_scalar run already takes the scalar kernels).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME corpus_general_lighting
    COMMAND glff-diff --quiet --no-images -j 1 --out ${CMAKE_BINARY_DIR}/general-lighting --random 40 --seed 1 ${GLFF_SCENE_DIR})
  set_tests_properties(corpus_general_lighting PROPERTIES ENVIRONMENT "GLFF_GENERAL_LIGHTING=1")
endif()

# Numerical stability: glff and Mesa per-vertex colours against the double-precision evaluator.
add_executable(stability_test stability_test.cpp)
target_link_libraries(stability_test PRIVATE glff_conformance)
add_test(NAME stability_vs_exact COMMAND stability_test)

# Random call sequences, valid and invalid, into both: same glGetError after every call, same image.
add_executable(differential_test differential_test.cpp)
target_link_libraries(differential_test PRIVATE glff_conformance)
# 100 of them under the sanitizers (69 s there for 300).
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME api_differential COMMAND differential_test 100 1)
else()
  add_test(NAME api_differential COMMAND differential_test 300 1)
endif()

# Precision::Fast within 1/255 of the default mode on every corpus scene.
add_executable(precision_corpus_test precision_corpus_test.cpp)
target_link_libraries(precision_corpus_test PRIVATE glff_conformance)
add_test(NAME precision_fast_corpus COMMAND precision_corpus_test ${GLFF_SCENE_DIR})
# Sequences the 10 000-seed sweep once found differing (a list's glVertex outside glBegin left in the
# immediate-mode buffer under a list's node), kept as regressions.
add_test(NAME api_differential_seed_2067 COMMAND differential_test 1 2067)
add_test(NAME api_differential_seed_7257 COMMAND differential_test 1 7257)
add_test(NAME api_differential_threads COMMAND differential_test 100 5001)
set_tests_properties(api_differential_threads PROPERTIES ENVIRONMENT "GLFF_NUM_THREADS=3;GLFF_THREAD_MIN_VERTICES=0")
