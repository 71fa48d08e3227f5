add_executable(glff-lecture lecture.cpp)
target_link_libraries(glff-lecture PRIVATE glff_conformance)
target_compile_definitions(glff-lecture PRIVATE GLFF_SCENE_DIR="${CMAKE_SOURCE_DIR}/conformance/scenes")

find_package(nlohmann_json REQUIRED)
add_executable(glff-diff glff-diff.cpp)
target_link_libraries(glff-diff PRIVATE glff_conformance nlohmann_json::nlohmann_json)

add_executable(glff-bench glff-bench.cpp)
target_link_libraries(glff-bench PRIVATE glff_conformance)

add_executable(glff-explain glff-explain.cpp)
target_link_libraries(glff-explain PRIVATE glff_conformance)
