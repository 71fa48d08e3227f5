add_executable(glff-lecture lecture.cpp)
target_link_libraries(glff-lecture PRIVATE glff_conformance)
target_compile_definitions(glff-lecture PRIVATE GLFF_SCENE_DIR="${CMAKE_SOURCE_DIR}/conformance/scenes")

find_package(nlohmann_json REQUIRED)
add_executable(glff-diff glff-diff.cpp)
target_link_libraries(glff-diff PRIVATE glff_conformance nlohmann_json::nlohmann_json)

add_executable(glff-bench glff-bench.cpp)
target_link_libraries(glff-bench PRIVATE glff_conformance)
# The tiny whole-process workload, once against Mesa and once against the drop-in.
add_executable(glff-tiny-mesa tiny.c)
target_link_libraries(glff-tiny-mesa PRIVATE PkgConfig::OSMESA m)
add_executable(glff-tiny-glff tiny.c)
target_include_directories(glff-tiny-glff PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(glff-tiny-glff PRIVATE glff_osmesa m)
add_dependencies(glff-bench glff-tiny-mesa glff-tiny-glff)

add_executable(glff-explain glff-explain.cpp)
target_link_libraries(glff-explain PRIVATE glff_conformance)

# Error against run time per precision mode (./run accuracy writes docs/accuracy.md from it).
add_executable(glff-accuracy glff-accuracy.cpp)
target_link_libraries(glff-accuracy PRIVATE glff_conformance nlohmann_json::nlohmann_json)
if(GLFF_BUILD_TESTS)
  # The report's measuring tool runs end to end on one scene and one stiff case (the plots need
  # matplotlib, which only ./run accuracy installs).
  add_test(NAME accuracy_tool_smoke COMMAND glff-accuracy --repeat 1 --only 01-lambert --json
    ${CMAKE_BINARY_DIR}/accuracy-smoke.json ${CMAKE_SOURCE_DIR}/conformance/scenes)
endif()

# Microbenchmarks of the stages (Google Benchmark). -O3 -fno-math-errno let the plain reference
# loop vectorise as a hand-written loop would; glff's own code keeps the library's flags.
find_package(benchmark REQUIRED)
add_executable(glff-stage-bench stage_bench.cpp)
target_link_libraries(glff-stage-bench PRIVATE glff_objects benchmark::benchmark)
set_source_files_properties(stage_bench.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
if(GLFF_BUILD_TESTS)
  # Benchmark smoke: the tools run end to end (they must run, not meet a time).
  add_test(NAME stage_bench_smoke COMMAND glff-stage-bench --benchmark_min_time=0.01 --benchmark_filter=Lighting/1/8/0|Raster|Clear/512)
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")  # 640 k triangles: minutes under the sanitizers
    add_test(NAME bench_workloads_smoke COMMAND glff-bench --workloads --repeat 1 --tiny-dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()
