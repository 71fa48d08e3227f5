add_executable(glff-lecture lecture.cpp)
target_link_libraries(glff-lecture PRIVATE glff_conformance)
