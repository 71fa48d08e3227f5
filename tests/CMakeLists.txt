find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one file per source file, against independent math.
function(glff_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE glff_objects GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

glff_unit_test(matrix_test)
