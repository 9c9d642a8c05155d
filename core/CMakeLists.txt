# core: the domain model and engine. Qt Core and Qt Sql (and Eigen in learning only); never Qt Gui or Widgets.
# Each module is its own static library so it builds and is tested on its own; teachshow::core
# gathers them for the layers above.

add_library(teachshow_core_base STATIC
  util/result.h
  util/timeutil.h util/timeutil.cpp
  util/jsonfile.h util/jsonfile.cpp
  util/plaintext.h util/plaintext.cpp
  util/faults.h util/faults.cpp
  clock/clock.h clock/clock.cpp
  store/database.h store/database.cpp store/databasecheck.cpp
  store/databaselock.h store/databaselock.cpp
  store/schema.h store/schema.cpp
  store/sensor.h store/sensor.cpp
  store/sensorstore.h store/sensorstore.cpp
  store/logretention.h store/logretention.cpp
  house/housemodel.h house/housemodel.cpp
  house/housefile.h house/housefile.cpp house/housereader.h
  house/houseobjects.h house/houseobjects.cpp
  house/mqttmapping.h house/mqttmapping.cpp
  house/shownnames.h house/shownnames.cpp
  house/houseinstaller.h house/houseinstaller.cpp
  robot/robot.h robot/robotsignals.h robot/robotsignals.cpp
  robot/manipulator.h robot/manipulator.cpp
  scenario/script.h scenario/script.cpp
  scenario/world.h
)
add_library(teachshow::core_base ALIAS teachshow_core_base)
target_include_directories(teachshow_core_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_base
  PUBLIC Qt6::Core Qt6::Sql
  PRIVATE teachshow_warnings)
# The built-in robot house travels inside the program.
qt_add_resources(teachshow_core_base "houses"
  PREFIX "/houses"
  BASE ${PROJECT_SOURCE_DIR}/resources/houses
  FILES ${PROJECT_SOURCE_DIR}/resources/houses/robot-house.json)

# The modules above the base, in the order they build on each other (docs/architecture.md).
add_subdirectory(planning)
add_subdirectory(behaviour)
add_subdirectory(learning)
add_subdirectory(import)
add_subdirectory(runtime)

add_library(teachshow_core INTERFACE)
add_library(teachshow::core ALIAS teachshow_core)
target_link_libraries(teachshow_core INTERFACE
  teachshow_core_base teachshow_core_planning teachshow_core_behaviour teachshow_core_learning
  teachshow_core_import teachshow_core_runtime)
