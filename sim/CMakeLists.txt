# sim: the Box2D house, robot and person, and the QPainter renderer. Uses core and Qt Gui; never gui/.
add_library(teachshow_sim STATIC
  clearancemap.h clearancemap.cpp
  pathplanner.h pathplanner.cpp
  housephysics.h housephysics.cpp
  simperson.h simperson.cpp
  simrobot.h simrobot.cpp
  appliances.h appliances.cpp
  simworld.h simworld.cpp simobjects.cpp
  simrunner.h simrunner.cpp
  viewtransform.h viewtransform.cpp
  houserenderer.h houserenderer.cpp
  thingpainter.h thingpainter.cpp
  thinglayout.h thinglayout.cpp
  agentpainter.cpp
  objectpainter.cpp
)
add_library(teachshow::sim ALIAS teachshow_sim)
# Headers are included as "sim/simworld.h".
target_include_directories(teachshow_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_sim PUBLIC teachshow::core Qt6::Gui box2d::box2d PRIVATE teachshow_warnings)
