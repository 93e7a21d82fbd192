# End-to-end tests: the real skylink-netsvc and skylink-agent binaries as separate processes
# on localhost, driven by bash scripts (each on its own pid-derived DDS domain and partition,
# in its own temp dir). Only with SKYLINK_BUILD_DDS, once both programs exist.
if(NOT SKYLINK_BUILD_DDS OR NOT TARGET skylink-netsvc OR NOT TARGET skylink-agent)
  return()
endif()

# skylink_add_e2e_test(<name> <script> [<arg>...]): e2e_<name>, run as
# bash <script> <skylink-netsvc> <skylink-agent> [<arg>...].
function(skylink_add_e2e_test name script)
  add_test(NAME e2e_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   $<TARGET_FILE:skylink-netsvc> $<TARGET_FILE:skylink-agent> ${ARGN})
  # RUN_SERIAL: each runs several DDS processes with timeouts; the scripts would stay apart
  # anyway (domain and partition from their pid), but not compete for the cores.
  set_tests_properties(e2e_${name} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS e2e)
endfunction()

skylink_add_e2e_test(fleet_completes fleet_completes.sh)
skylink_add_e2e_test(agent_sigkill agent_sigkill.sh)
skylink_add_e2e_test(service_restart service_restart.sh)
# Hot standby: the primary killed mid-flight, the standby takes every flight over.
skylink_add_e2e_test(standby_takeover standby_takeover.sh)
# Hot standby: the standby killed mid-flight changes nothing for the UAVs.
skylink_add_e2e_test(standby_killed standby_killed.sh)
# Hot standby: both killed mid-flight, one service restarted with resume resumes every flight.
skylink_add_e2e_test(standby_both_killed standby_both_killed.sh)
# SIGTERM / SIGINT stop the service cleanly; a second signal during the stop ends it at once.
skylink_add_e2e_test(netsvc_signals netsvc_signals.sh)
# Batched delivery (docs/dds.md): per-UAV, batched and mixed fleets fly bit-identical missions.
skylink_add_e2e_test(batch_delivery batch_delivery.sh)

# systemd's notification protocol, against skylink-notify-listen (notify_listen.cpp,
# test-only, libc only) standing in for systemd.
add_executable(skylink-notify-listen notify_listen.cpp)
target_link_libraries(skylink-notify-listen PRIVATE skylink_warnings)
skylink_add_e2e_test(netsvc_systemd netsvc_systemd.sh $<TARGET_FILE:skylink-notify-listen>)

# A hostile DDS peer (hostile_peer.cpp), built from the IDL and the public Fast DDS API only,
# not from skylink_dds: what an attacker on another stack has. Test-only, never installed.
add_executable(skylink-hostile-peer hostile_peer.cpp)
target_link_libraries(skylink-hostile-peer PRIVATE skylink_idl fastrtps skylink_warnings)
set_target_properties(skylink-hostile-peer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# Each attack against a fleet of 20 UAVs (hostile_lib.sh): the fleet flies exactly as without
# it, at most 3x slower, and a UAV registered after it still flies. The peer's path is the
# scripts' third argument.
foreach(case front_run_copy front_run_invalid forge_status forge_kpi flood flood_table squat
             batch_steer)
  skylink_add_e2e_test(hostile_${case} hostile_${case}.sh $<TARGET_FILE:skylink-hostile-peer>)
endforeach()

# skylink-stress end to end: a small fleet with a registration ramp and faulty agents (one
# dies and must expire, one stalls, one lies). Its exit code is the verdict: 0 only if every
# registration was answered, no KPI was lost, duplicated or out of order, and each faulty
# behaviour ended as it must.
if(TARGET skylink-stress)
  add_test(NAME e2e_stress_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stress_smoke.sh $<TARGET_FILE:skylink-stress>
                   $<TARGET_FILE:skylink-netsvc> ${CMAKE_CURRENT_SOURCE_DIR}/config/e2e.yaml)
  set_tests_properties(e2e_stress_smoke PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS e2e)
  # Two shards over UDP on loopback: every UAV done, no shard rejecting or losing samples.
  add_test(NAME e2e_stress_shards
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stress_shards_smoke.sh
                   $<TARGET_FILE:skylink-stress> $<TARGET_FILE:skylink-netsvc>
                   ${CMAKE_CURRENT_SOURCE_DIR}/config/e2e.yaml)
  set_tests_properties(e2e_stress_shards PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS e2e)
endif()

# No plaintext on the wire: a UDP-only fleet, unsecured then under DDS Security, while
# skylink-udp-capture (udp_capture.cpp, test-only, libc only) records loopback's UDP payloads.
# KPI values the agent received must be in the unsecured capture and in none of the secured
# one. The capture needs CAP_NET_RAW: without it the test skips (exit 77).
add_executable(skylink-udp-capture udp_capture.cpp)
target_link_libraries(skylink-udp-capture PRIVATE skylink_warnings)
add_test(NAME e2e_security_wire
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_wire.sh $<TARGET_FILE:skylink-netsvc>
                 $<TARGET_FILE:skylink-agent> $<TARGET_FILE:skylink-udp-capture>)
set_tests_properties(e2e_security_wire PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS e2e)

# DDS Security end to end (security_lib.sh), each with its own PKIs from scripts/make-pki.sh:
# a secured fleet flies exactly as an unsecured one (fleet); participants without a
# certificate of the fleet's CA read and register nothing (refused); valid identities do
# only what their role grants, and another agent's commands cannot steer a UAV (roles); bad
# security files stop both programs with exit 2, naming the setting (bad_files).
skylink_add_e2e_test(security_fleet security_fleet.sh)
skylink_add_e2e_test(security_bad_files security_bad_files.sh)
# uav_id_owners bound to certificate subjects: another group's certificate cannot register
# the owner's ids, whatever name it announces.
skylink_add_e2e_test(security_owners security_owners.sh)
foreach(case refused roles)
  skylink_add_e2e_test(security_${case} security_${case}.sh $<TARGET_FILE:skylink-hostile-peer>)
endforeach()

# skylink-monitor against a real fleet: its options, list, echo (against the agent's
# segments.csv, field by field), hz and top.
if(TARGET skylink-monitor)
  skylink_add_e2e_test(monitor monitor.sh $<TARGET_FILE:skylink-monitor>)
endif()
# The monitor identity of a secured fleet reads it all; an unsecured monitor hears nothing.
if(TARGET skylink-monitor)
  skylink_add_e2e_test(security_monitor security_monitor.sh $<TARGET_FILE:skylink-monitor>)
endif()
# The live web page in a real browser (headless Chromium): what it shows equals what the
# service published, and bad or greedy viewers do not touch the fleet.
if(TARGET skylink-monitor)
  skylink_add_e2e_test(monitor_web monitor_web.sh $<TARGET_FILE:skylink-monitor>)
endif()
