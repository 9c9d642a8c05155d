cmake_minimum_required(VERSION 3.25)
project(teachshow VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Teach Me - Show Me: personalise a companion robot in a sensorised home")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TEACHSHOW_BUILD_TESTS "Build the test suites" ON)
option(TEACHSHOW_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(TEACHSHOW_FUZZ "Build the libFuzzer targets (clang only)" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql Gui Widgets Test TextToSpeech LinguistTools)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)

set(CMAKE_AUTOMOC ON)

# Warnings are errors-in-spirit: kept at zero, checked by the CI build log.
add_library(teachshow_warnings INTERFACE)
target_compile_options(teachshow_warnings INTERFACE -Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
if(TEACHSHOW_FUZZ)
  # Coverage for the fuzzers: every library is instrumented (fuzzer-no-link) and checked by the
  # sanitizers; only the fuzz targets link libFuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(mqtt)
add_subdirectory(gui)
add_subdirectory(app)

if(TEACHSHOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TEACHSHOW_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TEACHSHOW_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: the program, its desktop entry and icon in the usual places; a .deb with CPack.
install(FILES resources/desktop/teachshow.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/teachshow.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The background service (`teachshow run`) as a systemd user unit.
configure_file(resources/systemd/teachshow.service.in ${CMAKE_CURRENT_BINARY_DIR}/teachshow.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/teachshow.service DESTINATION lib/systemd/user)

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "teachshow")
set(CPACK_PACKAGE_CONTACT "Teach Me - Show Me maintainers <maintainers@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_PACKAGE_SECTION "utils")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6widgets6 (>= 6.4), libqt6sql6-sqlite (>= 6.4), libqt6texttospeech6 (>= 6.4), libbox2d2 (>= 2.4)")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-speech-flite-plugin")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
