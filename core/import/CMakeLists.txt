# Importing other systems' behaviours (issue 16): the original UH robot house's MySQL dump.
add_library(teachshow_core_import STATIC
  uhdump.h uhdump.cpp
  uhmapping.h uhcontext.h uhmapping.cpp uhrules.cpp uhactions.cpp
  uhimporter.h uhimporter.cpp
  uhreport.h uhreport.cpp
)
add_library(teachshow::core_import ALIAS teachshow_core_import)
target_include_directories(teachshow_core_import PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_import PUBLIC teachshow::core_behaviour PRIVATE teachshow_warnings)
