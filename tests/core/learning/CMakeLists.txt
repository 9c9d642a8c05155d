teachshow_add_test(test_core_learning
  SOURCES
    synthetic.h
    test_tree.cpp
    test_boosting.cpp
    test_compiled.cpp
    test_showme.cpp
    test_import.cpp
    test_logimport.cpp
    test_showmelearner.cpp
    test_selfcheck.cpp
    test_learnertuning.cpp
  LIBS teachshow::core_learning)
