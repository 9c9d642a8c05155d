# GUI tests: GoogleTest with a QApplication (gui_main.cpp), widgets driven with QTest, offscreen.
teachshow_add_test(test_gui
  SOURCES
    gui_main.cpp
    guifixture.h guifixture.cpp
    teachdriver.h teachdriver.cpp
    test_models.cpp
    test_wizard.cpp
    test_teachbehaviours.cpp
    test_mainwindow.cpp
    test_historypanel.cpp
    test_settings.cpp
    test_messages.cpp
    test_robotsignals.cpp
    test_housethings.cpp
    test_windowfit.cpp
    test_reminderanswer.cpp
    test_teachfresh.cpp
    test_plaintext.cpp
    test_skillsnow.cpp
    test_historyreasons.cpp
    test_teachwarnings.cpp
    test_teachfetch.cpp
    test_whenpanels.cpp
    test_shownnames.cpp
    test_startnotices.cpp
  LIBS teachshow::gui Qt6::Test)
# The window on a real home: a broker of the test's own (tests/support/testbroker).
teachshow_add_test(test_gui_realhome SOURCES gui_main.cpp guifixture.h guifixture.cpp test_realhome.cpp
  LIBS teachshow_apphome teachshow_test_broker Qt6::Test)
teachshow_add_test(test_gui_speech SOURCES test_robotvoice.cpp LIBS teachshow::gui)
add_subdirectory(show)
add_subdirectory(i18n)
