# app: the executable. Command-line parsing, start-up and wiring only; the work is in the libraries.
# What every command starts from (the database, its lock and its house), linked by the app-level tests.
add_library(teachshow_appcontext STATIC appcontext.h appcontext.cpp commands.h options.cpp)
target_include_directories(teachshow_appcontext PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_appcontext PUBLIC teachshow::core PRIVATE teachshow_warnings)

# The command line's MQTT options and the window on a real home, linked by their tests.
add_library(teachshow_apphome STATIC mqttoptions.h mqttoptions.cpp windowhome.h windowhome.cpp)
target_include_directories(teachshow_apphome PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_apphome PUBLIC teachshow::core teachshow::mqtt teachshow::gui PRIVATE teachshow_warnings)

add_executable(teachshow
  main.cpp
  commands.h commands.cpp
  cmd_sensors.cpp
  cmd_gui.cpp
  cmd_screenshots.cpp
  cmd_render.cpp
  cmd_simulate.cpp
  cmd_run.cpp
  stopsignals.h stopsignals.cpp
  worldfactory.h worldfactory.cpp
  cmd_evaluate.cpp
  cmd_import_uh.cpp cmd_export.cpp cmd_import.cpp
)
target_link_libraries(teachshow PRIVATE teachshow_appcontext teachshow_apphome teachshow::core teachshow::sim teachshow::mqtt teachshow::gui Qt6::Widgets teachshow_warnings)
target_compile_definitions(teachshow PRIVATE TEACHSHOW_VERSION="${PROJECT_VERSION}")
install(TARGETS teachshow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
