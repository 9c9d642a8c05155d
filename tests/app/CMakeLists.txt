# Integration: the engine against the Box2D world, as `teachshow simulate` runs them.
teachshow_add_test(test_integration SOURCES test_sim_engine.cpp LIBS teachshow::core teachshow::sim)
# Fast headless time: jumping gives exactly what stepping gives, on both houses.
teachshow_add_test(test_fasttime SOURCES test_fasttime.cpp LIBS teachshow::core teachshow::sim)

# Desktop citizen: the install layout and --version of the installed program.
add_test(NAME install_layout COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# A database remembers its house, its lock, read-only, and `teachshow sensors` (issue 11).
teachshow_add_test(test_appcontext SOURCES test_appcontext.cpp LIBS teachshow_appcontext)
target_compile_definitions(test_appcontext PRIVATE TEACHSHOW_BINARY="$<TARGET_FILE:teachshow>")
add_dependencies(test_appcontext teachshow)
# The program as a process: `teachshow run` started and stopped with SIGTERM, `simulate` on learnt activities.
teachshow_add_test(test_commands SOURCES test_commands.cpp LIBS teachshow::core)
target_compile_definitions(test_commands PRIVATE TEACHSHOW_EXE="$<TARGET_FILE:teachshow>")
add_dependencies(test_commands teachshow)
