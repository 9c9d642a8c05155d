# The behaviour engine (issue 3): conditions compiled to SQL, actions, the scheduler, templates, and
# the headless scenario pieces that drive it (the scripted robot and world).
add_library(teachshow_core_behaviour STATIC
  houseindex.h houseindex.cpp
  condition.h condition.cpp
  conditionfactory.h conditionfactory.cpp conditionjson.h
  conditions/kinds.h
  conditions/sensorvalue.h conditions/sensorvalue.cpp
  conditions/whereconditions.cpp
  conditions/timedconditions.h conditions/heldcondition.cpp conditions/withincondition.cpp
  conditions/timeconditions.cpp
  conditions/logicconditions.cpp
  action.h actionfactory.h actionfactory.cpp
  actions/kinds.h actions/robotactions.cpp actions/setaction.cpp actions/waitaction.cpp actions/carer.cpp
  actions/skillaction.cpp actions/signalactions.cpp actions/planaction.cpp
  planbridge.h planbridge.cpp
  behaviour.h behaviour.cpp
  behaviourstore.h behaviourstore.cpp
  executor.h executor.cpp
  scheduler.h scheduler.cpp
  history.h history.cpp historycsv.h historycsv.cpp
  explainer.h explainer.cpp
  outbox.h outbox.cpp
  templatespec.h templatespec.cpp
  templates/templatekind.h templates/templates.cpp templates/groups.cpp templates/diarytemplate.cpp
  templates/eventtemplates.cpp templates/repeattemplates.cpp
  behaviourservice.h behaviourservice.cpp skills.cpp behaviourjson.cpp
  behaviourcheck.h behaviourcheck.cpp
  ../robot/scriptedrobot.h ../robot/scriptedrobot.cpp
  ../scenario/scriptedworld.h ../scenario/scriptedworld.cpp
)
add_library(teachshow::core_behaviour ALIAS teachshow_core_behaviour)
target_include_directories(teachshow_core_behaviour PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_behaviour PUBLIC teachshow::core_base teachshow::core_planning PRIVATE teachshow_warnings)
