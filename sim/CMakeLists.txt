# sim: the Box2D house, robot and person, and the QPainter renderer. Uses core; never gui.
# (Its sources arrive with the simulator work; until then it is an interface over core and Box2D.)
add_library(teachshow_sim INTERFACE)
add_library(teachshow::sim ALIAS teachshow_sim)
target_link_libraries(teachshow_sim INTERFACE teachshow::core box2d::box2d Qt6::Gui)
