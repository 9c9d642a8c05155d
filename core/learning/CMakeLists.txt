# core/learning: Show Me (paper III-C2 to III-C5): the C4.5 / C5.0-style learner, recordings,
# recognition, and the import and evaluation of public activity data sets.
add_library(teachshow_core_learning STATIC
  dataset.h dataset.cpp
  control.h
  pessimistic.h pessimistic.cpp
  tree.h tree.cpp treegrow.cpp thresholdbins.cpp
  ruleset.h ruleset.cpp rulesimplify.h rulesimplify.cpp rulecoverage.h rulecoverage.cpp ruletext.cpp
  casebits.h rowsets.h rowsets.cpp
  globalprune.h globalprune.cpp
  boostedmodel.h boostedmodel.cpp
  compiledrules.h compiledrules.cpp
  eventlog.h eventlog.cpp logimport.cpp
  slicer.h slicer.cpp
  evaluator.h evaluator.cpp
  features.h showmeconfig.h
  onevsrest.h onevsrest.cpp
  evalreport.h evalreport.cpp
  activitystore.h activitystore.cpp
  recorder.h recorder.cpp
  activitymodel.h activitymodel.cpp
  placegroups.h placegroups.cpp
  trainingdata.h trainingdata.cpp
  selfcheck.h selfcheck.cpp
  recogniser.h recogniser.cpp
)
add_library(teachshow::core_learning ALIAS teachshow_core_learning)
target_include_directories(teachshow_core_learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_learning
  PUBLIC teachshow::core_base Eigen3::Eigen
  PRIVATE teachshow_warnings)
