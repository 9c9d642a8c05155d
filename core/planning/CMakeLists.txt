# The task planner (issue 15): HTN domains read from files and total-order decomposition (SHOP2-style).
# Plain data in and out, so it depends on the base module only; the behaviour engine calls it.
add_library(teachshow_core_planning STATIC
  planworld.h planworld.cpp
  domain.h domainfile.cpp domainwords.cpp
  planner.h planner.cpp
)
add_library(teachshow::core_planning ALIAS teachshow_core_planning)
target_include_directories(teachshow_core_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_planning PUBLIC teachshow::core_base PRIVATE teachshow_warnings)
qt_add_resources(teachshow_core_planning "planning"
  PREFIX "/planning"
  BASE ${PROJECT_SOURCE_DIR}/resources/planning
  FILES
    ${PROJECT_SOURCE_DIR}/resources/planning/fetch.json
    ${PROJECT_SOURCE_DIR}/resources/planning/carry.json
    ${PROJECT_SOURCE_DIR}/resources/planning/tidy.json)
