# Multi-host test: two skylink-netsvc shards and a skylink-agent, each "host" in a network
# namespace of its own, joined by a bridge in a fourth (netns_fleet.sh). netns_fleet: they
# find each other through a Discovery Server on a third host. netns_fleet_secured: DDS
# Security (a fresh scripts/make-pki.sh PKI) and simple discovery, with no Discovery Server
# (Fast DDS 2.9 cannot authenticate through one). netns_standby (netns_standby.sh): a primary
# and a hot standby on two hosts, the primary's host cut off the network mid-flight; the
# standby takes every flight over, by simple discovery; netns_standby_ds: the same through a
# Discovery Server on a fourth host. Needs root and `ip netns`; skips (exit 77) without them.
# Only with SKYLINK_BUILD_DDS, once both programs exist.
if(NOT SKYLINK_BUILD_DDS OR NOT TARGET skylink-netsvc OR NOT TARGET skylink-agent)
  return()
endif()

add_test(NAME netns_fleet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_fleet.sh
                 $<TARGET_FILE:skylink-netsvc> $<TARGET_FILE:skylink-agent>)
add_test(NAME netns_fleet_secured
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_fleet.sh
                 $<TARGET_FILE:skylink-netsvc> $<TARGET_FILE:skylink-agent> secured)
add_test(NAME netns_standby
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_standby.sh
                 $<TARGET_FILE:skylink-netsvc> $<TARGET_FILE:skylink-agent>)
add_test(NAME netns_standby_ds
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_standby.sh
                 $<TARGET_FILE:skylink-netsvc> $<TARGET_FILE:skylink-agent> discovery-server)
# RUN_SERIAL: several DDS processes on a 2-core host; the namespaces keep runs apart anyway.
set_tests_properties(netns_fleet netns_fleet_secured netns_standby netns_standby_ds
                     PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS netns SKIP_RETURN_CODE 77)
