# gui: Qt Widgets. The main window, the Teach Me wizard, the Show Me panel, and item models over core.
# One folder per part (main/, models/, house/, teach/, show/, ...); each folder's sources are picked up
# here, so parts can be added side by side without editing a shared list.
file(GLOB TEACHSHOW_GUI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
add_library(teachshow_gui STATIC ${TEACHSHOW_GUI_SOURCES})
add_library(teachshow::gui ALIAS teachshow_gui)
target_include_directories(teachshow_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_gui PUBLIC teachshow::sim teachshow::core Qt6::Widgets PRIVATE Qt6::TextToSpeech teachshow_warnings)

# Translations: translations/teachshow_<code>.ts, compiled (lrelease) at build time and built into the
# program as resources ":/i18n/teachshow_<code>.qm" (gui/i18n/language.h), and installed beside it.
# `cmake --build build --target update_translations` (lupdate) brings the .ts files up to date with the
# sources: the window (gui/), the command line (app/) and the sentences core makes for people.
set(TEACHSHOW_LANGUAGES fr nl de es it nb)
set(TEACHSHOW_TS_FILES)
foreach(lang IN LISTS TEACHSHOW_LANGUAGES)
  list(APPEND TEACHSHOW_TS_FILES ${PROJECT_SOURCE_DIR}/translations/teachshow_${lang}.ts)
endforeach()
file(GLOB_RECURSE TEACHSHOW_TR_SOURCES
  ${PROJECT_SOURCE_DIR}/gui/*.cpp ${PROJECT_SOURCE_DIR}/gui/*.h
  ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
  ${PROJECT_SOURCE_DIR}/sim/*.cpp ${PROJECT_SOURCE_DIR}/mqtt/*.cpp)
qt_add_lupdate(teachshow_gui TS_FILES ${TEACHSHOW_TS_FILES} SOURCES ${TEACHSHOW_TR_SOURCES}
  OPTIONS -locations none -no-obsolete)
qt_add_lrelease(teachshow_gui TS_FILES ${TEACHSHOW_TS_FILES} QM_FILES_OUTPUT_VARIABLE TEACHSHOW_QM_FILES
  OPTIONS -silent)
qt_add_resources(teachshow_gui teachshow_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${TEACHSHOW_QM_FILES})
install(FILES ${TEACHSHOW_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/teachshow/translations)
