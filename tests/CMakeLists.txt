find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB TERRAMOB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(terramob_tests ${TERRAMOB_TEST_SOURCES})
target_link_libraries(terramob_tests PRIVATE terramob terramob_flags GTest::gtest GTest::gmock GTest::gtest_main)
target_include_directories(terramob_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(terramob_tests PRIVATE
  TERRAMOB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TERRAMOB_CLI_PATH="$<TARGET_FILE:terramob_cli>")
add_dependencies(terramob_tests terramob_cli)
gtest_discover_tests(terramob_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
