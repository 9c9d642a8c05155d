# Show Me in the window: the panel driven headless, and DESIGN.md section 7 behaviours 11-13 end to end.
teachshow_add_test(test_gui_show
  SOURCES
    show_main.cpp
    showfixture.h showfixture.cpp
    test_showmepanel.cpp
    test_learntbehaviours.cpp
    test_screenshots.cpp
    test_showmecheck.cpp
    test_showmefit.cpp
  LIBS teachshow::gui Qt6::Test)
