teachshow_add_test(test_core_base
  SOURCES
    util/test_timeutil.cpp
    util/test_faults.cpp
    util/test_jsonfile.cpp
    clock/test_clock.cpp
    store/test_database.cpp
    store/test_databasefile.cpp
    store/test_databaselock.cpp
    store/test_sensorstore.cpp
    store/test_logretention.cpp
    house/test_housefile.cpp
    house/test_houselabels.cpp
    house/test_houseinstaller.cpp
    house/test_houseobjects.cpp
    scenario/test_script.cpp
    scenario/test_scriptstream.cpp
  LIBS teachshow::core_base)

add_subdirectory(planning)
add_subdirectory(behaviour)
add_subdirectory(learning)
add_subdirectory(import)
add_subdirectory(runtime)

# Crash tests: a child process that writes, killed with SIGKILL mid-write.
add_executable(teachshow_crashlogger crash/crashlogger.cpp)
target_link_libraries(teachshow_crashlogger PRIVATE teachshow::core teachshow_warnings)
teachshow_add_test(test_core_crash SOURCES crash/test_crash.cpp crash/test_twoprocess.cpp LIBS teachshow::core_base)
target_compile_definitions(test_core_crash PRIVATE TEACHSHOW_CRASHLOGGER="$<TARGET_FILE:teachshow_crashlogger>")
add_dependencies(test_core_crash teachshow_crashlogger)
