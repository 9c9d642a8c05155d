# app: the executable. Command-line parsing, start-up and wiring only; the work is in the libraries.
add_executable(teachshow
  main.cpp
  appcontext.h appcontext.cpp
  commands.h commands.cpp
  cmd_sensors.cpp
  cmd_gui.cpp
  cmd_screenshots.cpp
  cmd_render.cpp
  cmd_simulate.cpp
  worldfactory.h worldfactory.cpp
  cmd_evaluate.cpp
  mqttoptions.h mqttoptions.cpp
)
target_link_libraries(teachshow PRIVATE teachshow::core teachshow::sim teachshow::mqtt teachshow::gui Qt6::Widgets teachshow_warnings)
target_compile_definitions(teachshow PRIVATE TEACHSHOW_VERSION="${PROJECT_VERSION}")
install(TARGETS teachshow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
