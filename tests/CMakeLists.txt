find_package(GTest REQUIRED)
include(GoogleTest)

# Fast tests: run by default (`ctest`).
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(thermosed_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(thermosed_unit_tests PRIVATE thermosed_core GTest::gtest_main)
set_target_properties(thermosed_unit_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(thermosed_unit_tests PRIVATE THERMOSED_BINARY="$<TARGET_FILE:thermosed>")
add_dependencies(thermosed_unit_tests thermosed)
gtest_discover_tests(thermosed_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 600)

# Long validation runs: `ctest -L validation` (not part of the default test command). The
# unconfined cylinder alone runs about an hour on one thread, so each test may take two.
file(GLOB VALIDATION_TEST_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
if(VALIDATION_TEST_SOURCES)
  add_executable(thermosed_validation_tests ${VALIDATION_TEST_SOURCES})
  target_link_libraries(thermosed_validation_tests PRIVATE thermosed_core GTest::gtest_main)
  set_target_properties(thermosed_validation_tests PROPERTIES ENABLE_EXPORTS ON)
  gtest_discover_tests(thermosed_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 7200)
endif()
