find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(celvk_unit_tests
  unit/builtin_meshes_test.cpp)
target_link_libraries(celvk_unit_tests PRIVATE celvk_apps GTest::gtest_main)
gtest_discover_tests(celvk_unit_tests PROPERTIES LABELS unit)
