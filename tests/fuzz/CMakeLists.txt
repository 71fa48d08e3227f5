# The two fuzz targets as libFuzzer binaries (`./run fuzz`: clang, with
# -fsanitize=fuzzer-no-link,address,undefined on every glff object as well). The CTest builds of the
# same targets, through fuzz_driver.cpp, are in ../CMakeLists.txt.
add_executable(fuzz_api fuzz_api.cpp)
target_link_libraries(fuzz_api PRIVATE glff_objects)
target_link_options(fuzz_api PRIVATE -fsanitize=fuzzer)

# The scene parser needs only scene.cpp, not the OSMesa side of conformance/.
add_executable(fuzz_scene fuzz_scene.cpp ${PROJECT_SOURCE_DIR}/conformance/scene.cpp)
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/conformance)
target_link_libraries(fuzz_scene PRIVATE glff_options)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
# The parser's call tables are large templates: without optimisation they compile several times
# faster under the sanitizers, and the parser is fast enough at -O0 for a short run.
target_compile_options(fuzz_scene PRIVATE -O0)

# Both, in one build (so that make runs their compiles in parallel).
add_custom_target(fuzzers DEPENDS fuzz_api fuzz_scene)
