# Languages: every translation complete and up to date with the sources, and the window switching
# language at run time with nothing left in English.
teachshow_add_test(test_gui_i18n
  SOURCES i18n_main.cpp tsfile.h tsfile.cpp test_tsfiles.cpp test_language.cpp test_switch.cpp
  LIBS teachshow::gui Qt6::Test)
target_compile_definitions(test_gui_i18n PRIVATE
  TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEACHSHOW_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
# Every screen fits the smallest screen (1366x768) in every language and at Bigger text.
teachshow_add_test(test_gui_fit SOURCES fit_main.cpp test_fit.cpp LIBS teachshow::gui Qt6::Test)
