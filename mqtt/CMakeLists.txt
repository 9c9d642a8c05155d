# mqtt: the bridge to a real home through an MQTT broker (docs/mqtt.md). Uses core and libmosquitto;
# core never uses it, and nothing of sim or gui is used here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)

add_library(teachshow_mqtt STATIC
  mqttsettings.h mqttsettings.cpp
  mqttclient.h mqttclient.cpp
  payloadreader.h payloadreader.cpp
  messages.h messages.cpp
  mqttbridge.h mqttbridge.cpp
  mqttrobot.h mqttrobot.cpp
  carerchannel.h carerchannel.cpp
  mqttworld.h mqttworld.cpp
  mqtthome.h mqtthome.cpp
)
add_library(teachshow::mqtt ALIAS teachshow_mqtt)
# Headers are included as "mqtt/mqttbridge.h".
target_include_directories(teachshow_mqtt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_mqtt PUBLIC teachshow::core PRIVATE PkgConfig::MOSQUITTO teachshow_warnings)
