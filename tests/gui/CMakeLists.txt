teachshow_add_test(test_gui_speech SOURCES test_robotvoice.cpp LIBS teachshow::gui)
add_subdirectory(show)
