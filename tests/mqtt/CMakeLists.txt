# The MQTT bridge: reading payloads (no broker), and the bridge, robot, TLS and passwords against a
# mosquitto broker each test starts on 127.0.0.1 at a free port.
teachshow_add_test(test_mqtt_mapping SOURCES test_mapping.cpp LIBS teachshow::mqtt)
teachshow_add_test(test_mqtt_bridge SOURCES test_bridge.cpp mqtttestpeer.h LIBS teachshow::mqtt)
teachshow_add_test(test_mqtt_faults SOURCES test_faults.cpp mqtttestpeer.h LIBS teachshow::mqtt)
teachshow_add_test(test_mqtt_robot SOURCES test_robot.cpp mqtttestpeer.h LIBS teachshow::mqtt)
teachshow_add_test(test_mqtt_security SOURCES test_security.cpp mqtttestpeer.h LIBS teachshow::mqtt)

# End to end: `teachshow run --mqtt` against a broker of the test's own.
teachshow_add_test(test_mqtt_endtoend SOURCES test_endtoend.cpp mqtttestpeer.h LIBS teachshow::mqtt)
target_compile_definitions(test_mqtt_endtoend PRIVATE TEACHSHOW_BINARY="$<TARGET_FILE:teachshow>")
add_dependencies(test_mqtt_endtoend teachshow)
