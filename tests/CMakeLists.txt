find_package(GTest REQUIRED)
include(GoogleTest)

# A mosquitto broker of a test's own (the MQTT tests, and the MQTT load benchmark in bench/).
add_library(teachshow_test_broker STATIC support/testbroker.h support/testbroker.cpp)
target_include_directories(teachshow_test_broker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teachshow_test_broker PUBLIC Qt6::Core PRIVATE teachshow_warnings)

# Shared fakes and the test main (a QCoreApplication so Qt Sql finds its driver).
add_library(teachshow_test_support STATIC
  support/gtest_main.cpp
  support/testdb.h support/testdb.cpp support/testindex.h
)
target_include_directories(teachshow_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teachshow_test_support PUBLIC teachshow::core_base teachshow_test_broker Qt6::Test GTest::gtest GTest::gmock
  PRIVATE teachshow_warnings)
target_compile_definitions(teachshow_test_support PUBLIC
  TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEACHSHOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# teachshow_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, discovered by ctest.
function(teachshow_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE teachshow_test_support ${T_LIBS} teachshow_warnings)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(mqtt)
add_subdirectory(gui)
add_subdirectory(app)
add_subdirectory(catalogue)
