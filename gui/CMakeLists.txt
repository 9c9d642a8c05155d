# gui: Qt Widgets. The main window, the Teach Me wizard, the Show Me panel, and item models over core.
# One folder per part (main/, models/, house/, teach/, show/, ...); each folder's sources are picked up
# here, so parts can be added side by side without editing a shared list.
file(GLOB TEACHSHOW_GUI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
add_library(teachshow_gui STATIC ${TEACHSHOW_GUI_SOURCES})
add_library(teachshow::gui ALIAS teachshow_gui)
target_include_directories(teachshow_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/main)
target_link_libraries(teachshow_gui PUBLIC teachshow::sim teachshow::core Qt6::Widgets PRIVATE Qt6::TextToSpeech teachshow_warnings)
