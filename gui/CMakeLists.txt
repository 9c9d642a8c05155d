# gui: Qt Widgets. The main window, the Teach Me wizard, the Show Me panel, and item models over core.
add_library(teachshow_gui STATIC
  main/mainwindow.h main/mainwindow.cpp
  models/sensortablemodel.h models/sensortablemodel.cpp
)
add_library(teachshow::gui ALIAS teachshow_gui)
target_include_directories(teachshow_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/main)
target_link_libraries(teachshow_gui PUBLIC teachshow::sim teachshow::core Qt6::Widgets PRIVATE teachshow_warnings)
