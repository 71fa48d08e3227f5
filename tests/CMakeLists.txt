find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one file per source file, against independent math.
function(glff_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE glff_objects GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

glff_unit_test(matrix_test)
glff_unit_test(lighting_test)
glff_unit_test(texgen_test)
glff_unit_test(mipmap_test)
glff_unit_test(raster_test)
glff_unit_test(mesa_rules_test)
glff_unit_test(api_test)
glff_unit_test(display_list_test)
glff_unit_test(arrays_test)
glff_unit_test(robustness_test)
glff_unit_test(line_stipple_test)

# A short mutation-fuzz run of the API call stream (fuzz/fuzz_api.cpp through fuzz/fuzz_driver.cpp;
# the same file is a libFuzzer target in the clang build of `./run fuzz`).
add_executable(fuzz_api_driver fuzz/fuzz_driver.cpp fuzz/fuzz_api.cpp)
target_link_libraries(fuzz_api_driver PRIVATE glff_objects)
add_test(NAME fuzz_api_stream COMMAND fuzz_api_driver 4000 1 --bytes ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/api-corpus)

# The OSMesa drop-in end to end (needs Mesa's OSMesa and GLU to compare against).
if(GLFF_BUILD_CONFORMANCE)
  add_test(NAME dropin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dropin_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
endif()
if(GLFF_BUILD_CONFORMANCE)
  add_test(NAME html_report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/html_report_test.sh $<TARGET_FILE:glff-diff>
    ${CMAKE_SOURCE_DIR}/conformance/scenes)
  set_tests_properties(html_report PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(GLFF_BUILD_CONFORMANCE)
  add_test(NAME shard_merge COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.sh $<TARGET_FILE:glff-diff>
    ${CMAKE_SOURCE_DIR}/conformance/scenes)
endif()
if(GLFF_BUILD_CONFORMANCE)
  add_test(NAME diff_exit_status COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diff_exit_test.sh $<TARGET_FILE:glff-diff>
    ${CMAKE_SOURCE_DIR}/conformance/scenes)
endif()

# The scene-file parser: grammar, values, errors with file:line:column, did-you-mean, the dump
# round trip, and replay through the call table generated from gl_entry_points.def.
if(GLFF_BUILD_CONFORMANCE)
  add_executable(scene_test scene_test.cpp fuzz/fuzz_scene.cpp)
  target_link_libraries(scene_test PRIVATE glff_scene GTest::gtest_main)
  gtest_discover_tests(scene_test DISCOVERY_TIMEOUT 60)
  # A short mutation-fuzz run of the parser (fuzz/fuzz_driver.cpp; fuzz/fuzz_scene.cpp is also a
  # libFuzzer target when built with clang: clang++ -fsanitize=fuzzer,address,undefined).
  add_executable(fuzz_scene_driver fuzz/fuzz_driver.cpp fuzz/fuzz_scene.cpp)
  target_link_libraries(fuzz_scene_driver PRIVATE glff_scene)
  # A quarter of the inputs under the sanitizers, where each costs ten times as much (143 s there).
  if(CMAKE_CXX_FLAGS MATCHES "sanitize")
    set(GLFF_SCENE_FUZZ_RUNS 5000)
  else()
    set(GLFF_SCENE_FUZZ_RUNS 20000)
  endif()
  add_test(NAME fuzz_scene_parser COMMAND fuzz_scene_driver ${GLFF_SCENE_FUZZ_RUNS} 1 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene-corpus/ex1.scene
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene-corpus/seed0.scene)
endif()

# The precision modes: chosen by ContextConfig, OSMESA_GLFF_PRECISION and GLFF_PRECISION. Linked to
# the drop-in library alone, which carries both the C++ API and the OSMesa C API.
add_executable(precision_test precision_test.cpp)
target_include_directories(precision_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(precision_test PRIVATE glff_osmesa glff_options GTest::gtest_main)
gtest_discover_tests(precision_test DISCOVERY_TIMEOUT 60)
# Application threads: a context per thread at once, one context from thread to thread (also run
# under ThreadSanitizer by `./run tsan`); a second run sends every draw through the raster threads.
add_executable(threads_test threads_test.cpp)
target_include_directories(threads_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(threads_test PRIVATE glff_osmesa GTest::gtest_main)
gtest_discover_tests(threads_test DISCOVERY_TIMEOUT 60)
add_test(NAME threads_every_draw_threaded COMMAND threads_test)
set_tests_properties(threads_every_draw_threaded PROPERTIES ENVIRONMENT "GLFF_THREAD_MIN_VERTICES=0;GLFF_NUM_THREADS=3")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64|i.86")
  add_test(NAME isa_objects COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/isa_objects_test.sh "$<TARGET_OBJECTS:glff_objects>"
    COMMAND_EXPAND_LISTS)
endif()
