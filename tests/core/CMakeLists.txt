teachshow_add_test(test_core_base
  SOURCES
    util/test_timeutil.cpp
    clock/test_clock.cpp
    store/test_database.cpp
    store/test_sensorstore.cpp
    house/test_housefile.cpp
    house/test_houseinstaller.cpp
    scenario/test_script.cpp
  LIBS teachshow::core_base)

foreach(module behaviour learning)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
