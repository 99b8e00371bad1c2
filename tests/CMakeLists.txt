include(GoogleTest)
file(GLOB CGW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cgw_tests ${CGW_TEST_SOURCES})
target_link_libraries(cgw_tests PRIVATE cgw_core cgw_workbench GTest::gtest GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(cgw_tests PRIVATE
  CGW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGW_WORKBENCH_EXE="$<TARGET_FILE:workbench>")
# The fuzz targets' entry points (fuzz/fuzz_entry.h), replayed on their saved inputs.
target_include_directories(cgw_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
add_dependencies(cgw_tests workbench)
gtest_discover_tests(cgw_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# Every C++ file formatted as .clang-format says (clang-format-14; bootstrap.sh installs it).
add_test(NAME source_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
