# Integration tests: real processes over DDS, each on its own domain id (tests/README.md).
swiftlet_gtest(test_processes FLIES SOURCES test_processes.cpp LIBS swiftlet_common)
target_compile_definitions(test_processes PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_processes swiftlet_plant swiftlet_attitude_node swiftlet_mocap_node swiftlet_cli)

# Plant + INDI attitude loop in real time: hover 5 s under 2 deg error, then a 20 deg pitch step.
add_test(NAME integration.plant_attitude.hover_pitch_step
  COMMAND swiftlet_cli demo --steps --check --domain 73
    --sequence ${CMAKE_CURRENT_SOURCE_DIR}/hover_pitch.yaml
    --out ${CMAKE_BINARY_DIR}/test-runs/hover_pitch_step)
set_tests_properties(integration.plant_attitude.hover_pitch_step PROPERTIES LABELS integration TIMEOUT 120)

# Plant, mocap, estimator and attitude in real time: hover 5 s on the estimator, 120 Hz and 10 Hz mocap.
set(domain_120 74)
set(domain_10 75)
foreach(rate 120 10)
  add_test(NAME integration.estimator.hover_${rate}hz
    COMMAND swiftlet_cli demo --steps --check --estimator --mocap-rate ${rate} --domain ${domain_${rate}}
      --sequence ${CMAKE_CURRENT_SOURCE_DIR}/hover_estimator.yaml
      --out ${CMAKE_BINARY_DIR}/test-runs/hover_estimator_${rate}hz)
  set_tests_properties(integration.estimator.hover_${rate}hz PROPERTIES LABELS integration TIMEOUT 120)
endforeach()

# Scenarios in lockstep with their expect: blocks: the thesis's six motion primitives with every
# controller (domains 31-48), the rectangle with bang-bang and PID (49-50).
set(primitive_runs)
set(domain 30)
foreach(primitive forward backward sideways forward-sideways forward-up forward-down)
  foreach(controller bangbang bangbang-comp pid)
    math(EXPR domain "${domain} + 1")
    set(run ${CMAKE_BINARY_DIR}/test-runs/primitives/${primitive}-${controller})
    list(APPEND primitive_runs ${run})
    add_test(NAME scenario.${primitive}.${controller}
      COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/${primitive}.yaml --lockstep --quiet
        --controller ${controller} --domain ${domain} --out ${run})
    set_tests_properties(scenario.${primitive}.${controller} PROPERTIES LABELS scenario TIMEOUT 300
      FIXTURES_SETUP primitive_runs)
  endforeach()
endforeach()
set(rectangle_runs)
foreach(controller bangbang pid)
  math(EXPR domain "${domain} + 1")
  set(run ${CMAKE_BINARY_DIR}/test-runs/rectangle/rectangle-${controller})
  list(APPEND rectangle_runs ${run})
  add_test(NAME scenario.rectangle.${controller}
    COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/rectangle.yaml --lockstep --quiet
      --controller ${controller} --domain ${domain} --out ${run})
  set_tests_properties(scenario.rectangle.${controller} PROPERTIES LABELS scenario TIMEOUT 300
    FIXTURES_SETUP rectangle_runs)
endforeach()

# The thesis's Table III ordering across controllers, from the runs above.
add_test(NAME scenario.primitives.thesis_ordering
  COMMAND swiftlet_cli compare ${primitive_runs} --html ${CMAKE_BINARY_DIR}/test-runs/primitives/compare.html
    --expect "bangbang.time_of_arrival_s < pid.time_of_arrival_s"
    --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m"
    --expect "bangbang-comp.velocity_error_mps < bangbang.velocity_error_mps"
    --expect "pid.overshoot_m < bangbang-comp.overshoot_m")
set_tests_properties(scenario.primitives.thesis_ordering PROPERTIES LABELS scenario FIXTURES_REQUIRED primitive_runs)
add_test(NAME scenario.rectangle.thesis_ordering
  COMMAND swiftlet_cli compare ${rectangle_runs} --html ${CMAKE_BINARY_DIR}/test-runs/rectangle/compare.html
    --expect "bangbang.lap_time_s < pid.lap_time_s")
set_tests_properties(scenario.rectangle.thesis_ordering PROPERTIES LABELS scenario FIXTURES_REQUIRED rectangle_runs)

# Determinism: two lockstep runs, same scenario and seed, byte-identical CSV exports (domains 51-52).
add_test(NAME scenario.determinism
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward-sideways.yaml ${CMAKE_BINARY_DIR}/test-runs/determinism 51 52)
set_tests_properties(scenario.determinism PROPERTIES LABELS scenario TIMEOUT 300)
# The same flight composed in one process (--compose) and as processes: byte-identical too.
add_test(NAME scenario.compose.matches_processes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward-sideways.yaml ${CMAKE_BINARY_DIR}/test-runs/compose 60 61 "" --compose)
set_tests_properties(scenario.compose.matches_processes PROPERTIES LABELS scenario TIMEOUT 300)

# Real time: a short scenario completes (domain 53).
add_test(NAME scenario.realtime_smoke
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward.yaml --realtime --quiet --controller pid
    --domain 53 --out ${CMAKE_BINARY_DIR}/test-runs/realtime_smoke)
# Real-time flights run alone: beside two lockstep launches (scenario.determinism) on the 2-core
# CI machine, the smoke flight's loops were starved to half rate and it crashed on take-off.
set_tests_properties(scenario.realtime_smoke PROPERTIES LABELS scenario TIMEOUT 120 RUN_SERIAL TRUE)

# Real time, event-driven: the estimator publishes on mocap, attitude re-solves for setpoints
# from new mocap samples, bodies run inline on the listener threads; the flight still meets the
# scenario's expectations (domain 72).
add_test(NAME scenario.realtime_event
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward.yaml --realtime --quiet
    --set estimator.trigger=event --set guidance.trigger=event --set attitude.trigger=event
    --domain 72 --out ${CMAKE_BINARY_DIR}/test-runs/realtime_event)
set_tests_properties(scenario.realtime_event PROPERTIES LABELS scenario TIMEOUT 120 RUN_SERIAL TRUE)

# Ctrl-C and a crashing component leave no process behind (domains 54-55).
swiftlet_gtest(test_launch FLIES SOURCES test_launch.cpp LIBS swiftlet_common nlohmann_json::nlohmann_json)
target_compile_definitions(test_launch PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  SWIFTLET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_launch swiftlet_cli)

# `swiftlet plan` through its command line (no DDS).
swiftlet_gtest(test_plan_verb SOURCES test_plan_verb.cpp LIBS swiftlet_common nlohmann_json::nlohmann_json)
target_compile_definitions(test_plan_verb PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  SWIFTLET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_plan_verb swiftlet_cli)

# The topic tools: YAML printer and profile inference, then list/hz/delay/echo on a real
# launch (domains 56-59).
swiftlet_gtest(test_topic_tools FLIES SOURCES test_topic_tools.cpp LIBS swiftlet_topic)
target_compile_definitions(test_topic_tools PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  SWIFTLET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_topic_tools swiftlet_cli)

# Failsafes with expectations on what the vehicle does (domains 63-65): a mocap outage that
# ends in a landing, one that ends in time to resume, and guidance killed in flight (real time);
# and the rectangle with mocap rate, latency and dropout changed in flight (66).
set(domain 62)
foreach(failsafe failsafe-outage-land failsafe-outage-resume failsafe-setpoints rectangle-mocap-degrades)
  math(EXPR domain "${domain} + 1")
  add_test(NAME scenario.${failsafe}
    COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/${failsafe}.yaml --quiet --domain ${domain}
      --out ${CMAKE_BINARY_DIR}/test-runs/failsafe/${failsafe})
  set_tests_properties(scenario.${failsafe} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()

# Hot standby in lockstep (domains 67-69): the primary guidance is killed mid-leg, the PID
# standby takes over, the primary restarts and takes ownership back; expectations on the
# handovers are in the scenario. The same run twice must export byte-identical CSVs, so leaving
# and joining happen at the same ticks every run.
add_test(NAME scenario.failover
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/failover.yaml --quiet --domain 67
    --out ${CMAKE_BINARY_DIR}/test-runs/failover)
set_tests_properties(scenario.failover PROPERTIES LABELS scenario TIMEOUT 300)
add_test(NAME scenario.failover.determinism
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/failover.yaml ${CMAKE_BINARY_DIR}/test-runs/failover-determinism 68 69)
set_tests_properties(scenario.failover.determinism PROPERTIES LABELS scenario TIMEOUT 300)
# The failover flight (a kill, a restart that joins mid-run, a hot standby) with the lockstep clock
# by the tick board and by DDS: byte-identical, so the carrier changes nothing (domains 220-221).
add_test(NAME scenario.failover.board_matches_dds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/failover.yaml ${CMAKE_BINARY_DIR}/test-runs/failover-board-dds 220 221
    --lockstep-sync=board --lockstep-sync=dds)
set_tests_properties(scenario.failover.board_matches_dds PROPERTIES LABELS scenario TIMEOUT 300)

# `swiftlet ctl` on a running real-time launch (domain 70).
add_test(NAME scenario.ctl
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ctl.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}/deploy/scenarios/hot-standby.yaml
    ${CMAKE_BINARY_DIR}/test-runs/ctl 70)
set_tests_properties(scenario.ctl PROPERTIES LABELS scenario TIMEOUT 120 RUN_SERIAL TRUE)

# Hot-standby estimator in lockstep (domain 71): the primary estimator is killed mid-leg and the
# standby's estimate is followed; the flight completes.
add_test(NAME scenario.estimator-failover
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/estimator-failover.yaml --quiet --domain 71
    --out ${CMAKE_BINARY_DIR}/test-runs/estimator-failover)
set_tests_properties(scenario.estimator-failover PROPERTIES LABELS scenario TIMEOUT 300)
set_tests_properties(scenario.failsafe-setpoints PROPERTIES RUN_SERIAL TRUE)  # real time, see realtime_smoke

# Issue 14's acceptance check: the six Table III primitives with every controller and seeds 1 to
# 10 have a time of arrival, overshoot and velocity error on their last leg; every reached
# waypoint of the rectangle has one (domains 77-79, 20). Composed lockstep, no plots: about
# 2 s a flight, one test per controller so that ctest -j runs them side by side.
add_executable(test_arrival_coverage test_arrival_coverage.cpp)
target_link_libraries(test_arrival_coverage PRIVATE swiftlet_common nlohmann_json::nlohmann_json GTest::gtest
  GTest::gtest_main swiftlet_warnings swiftlet_root_include)
target_compile_definitions(test_arrival_coverage PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  SWIFTLET_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SWIFTLET_TEST_RUNS="${CMAKE_BINARY_DIR}/test-runs")
add_dependencies(test_arrival_coverage swiftlet_cli)
foreach(part PrimitivesBangbang PrimitivesBangbangComp PrimitivesPid Rectangle)
  add_test(NAME scenario.arrival_coverage.${part}
    COMMAND test_arrival_coverage --gtest_filter=ArrivalCoverage.${part})
  set_tests_properties(scenario.arrival_coverage.${part} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()

# sweep (2 values x 2 controllers: table, CSV, plot) and report DIR (metrics.json rebuilt from the
# recording, byte-identical), through the command line on composed lockstep runs (domain 98).
add_test(NAME integration.verbs.sweep_and_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verbs.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/verbs 98)
set_tests_properties(integration.verbs.sweep_and_report PROPERTIES LABELS integration TIMEOUT 300)

# `fit-transition RUN_DIR` on a launcher's recording, and bangbang-comp flown on that fit.
swiftlet_pool_domain(domain)
add_test(NAME integration.verbs.fit_transition_from_recording
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fit_from_recording.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/fit-from-recording ${domain})
set_tests_properties(integration.verbs.fit_transition_from_recording PROPERTIES LABELS integration TIMEOUT 300)
swiftlet_domain_lock(integration.verbs.fit_transition_from_recording ${domain})

# The default demo's comparison (bang-bang, then PID, in real time, and their table) on the short
# forward scenario instead of the rectangle. A pool domain; real-time flights run alone.
swiftlet_pool_domain(domain)
add_test(NAME integration.verbs.demo_comparison
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/demo ${domain})
set_tests_properties(integration.verbs.demo_comparison PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE)
swiftlet_domain_lock(integration.verbs.demo_comparison ${domain})

# sweep --jobs 1 and 2 give the same table; --emit's job list run by GNU parallel and --collect
# give it too; the Slurm script is valid and runs each task's line (domains 215-219: above the
# ephemeral port range, unlike 101-214).
add_test(NAME integration.sweep.jobs_emit_collect
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_jobs.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/sweep-jobs 215)
set_tests_properties(integration.sweep.jobs_emit_collect PROPERTIES LABELS integration TIMEOUT 600)


# launch --inproc (no DDS): the rectangle completes, deterministically, within tolerances of the
# composed lockstep run (on a pool domain); sweep --inproc; refused faults and options.
swiftlet_pool_domain(domain)
add_test(NAME integration.inproc.rectangle
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inproc.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/inproc ${domain})
set_tests_properties(integration.inproc.rectangle PROPERTIES LABELS integration TIMEOUT 300)
swiftlet_domain_lock(integration.inproc.rectangle ${domain})

# The NatNet path as processes on loopback unicast: mock Motive server (mocap, output: natnet)
# -> the NatNet ingest -> mocap/pose, and garbage on the data port (domain 225, UDP 6510-6511).
swiftlet_gtest(test_natnet_link SOURCES test_natnet_link.cpp LIBS swiftlet_common swiftlet_natnet)
target_compile_definitions(test_natnet_link PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_natnet_link swiftlet_natnet_node swiftlet_mocap_node)

# Real time with mocap over NatNet (mock Motive server -> swiftlet_natnet -> mocap/pose): the
# forward primitive completes with its expect: block. A pool domain; real-time flights run alone.
swiftlet_pool_domain(domain)
add_test(NAME scenario.realtime_natnet
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward-natnet.yaml --quiet
    --domain ${domain} --out ${CMAKE_BINARY_DIR}/test-runs/realtime_natnet)
set_tests_properties(scenario.realtime_natnet PROPERTIES LABELS scenario TIMEOUT 120 RUN_SERIAL TRUE)
swiftlet_domain_lock(scenario.realtime_natnet ${domain})

# `swiftlet mission send` against a running real-time launch: the refusals before sending and
# on board, and an accepted plan flown (tests/integration/mission_send.sh). A pool domain.
swiftlet_pool_domain(domain)
add_test(NAME integration.mission_send
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_send.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_CURRENT_SOURCE_DIR}/mission_send.yaml ${CMAKE_BINARY_DIR}/test-runs/mission-send ${domain})
set_tests_properties(integration.mission_send PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE)
swiftlet_domain_lock(integration.mission_send ${domain})

# The geofence enforced in flight: a flightplan through the arena's north wall ends in a hold
# inside (lockstep); without the in-flight fence the same run leaves the arena.
swiftlet_pool_domain(domain)
add_test(NAME scenario.geofence-hold
  COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/geofence-hold.yaml --quiet --no-report
    --domain ${domain} --out ${CMAKE_BINARY_DIR}/test-runs/geofence-hold)
set_tests_properties(scenario.geofence-hold PROPERTIES LABELS scenario TIMEOUT 120)
swiftlet_domain_lock(scenario.geofence-hold ${domain})
swiftlet_pool_domain(domain)
add_test(NAME scenario.geofence-hold.unenforced
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/geofence_unenforced.sh $<TARGET_FILE:swiftlet_cli>
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/geofence-hold.yaml ${CMAKE_BINARY_DIR}/test-runs/geofence-hold-unenforced ${domain})
set_tests_properties(scenario.geofence-hold.unenforced PROPERTIES LABELS scenario TIMEOUT 120)
swiftlet_domain_lock(scenario.geofence-hold.unenforced ${domain})

# Ground and vehicle on two hosts (domain 226): tests/integration/hosts.sh makes two network
# namespaces joined by a veth pair and flies a real-time rectangle lap with the NatNet hop
# between them, then the same with the link down for 0.5 s and with a Fast DDS discovery server;
# skipped (77) without root.
add_test(NAME scenario.hosts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hosts.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_BINARY_DIR}/test-runs/hosts 226
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/rectangle-hosts.yaml
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/rectangle-hosts-link-down.yaml
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/rectangle-hosts-discovery-server.yaml)
set_tests_properties(scenario.hosts PROPERTIES LABELS scenario TIMEOUT 240 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# Last, so that every flight of this folder leaves out the time-optimal gap.
swiftlet_flights_without_gap()

# DDS-Security (docs/security.md). The keystore and the refusal of bad credentials at start,
# then the attacks of issue 17 on a secured real-time rectangle (refused, the flight completes)
# and on an unsecured one (they succeed: the threat the secured mode closes).
swiftlet_pool_domain(domain)
add_test(NAME integration.security.keystore
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/keys.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
    ${CMAKE_BINARY_DIR}/test-runs/keys ${domain})
set_tests_properties(integration.security.keystore PROPERTIES LABELS integration TIMEOUT 300)
swiftlet_domain_lock(integration.security.keystore ${domain})

add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE swiftlet_common swiftlet_warnings swiftlet_root_include)
foreach(mode secured unsecured)
  swiftlet_pool_domain(domain)
  add_test(NAME scenario.security.${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_flight.sh ${mode} $<TARGET_FILE:swiftlet_cli>
      $<TARGET_FILE:security_probe> ${CMAKE_SOURCE_DIR}/deploy/scenarios/rectangle.yaml
      ${CMAKE_BINARY_DIR}/test-runs/security-${mode} ${domain})
  set_tests_properties(scenario.security.${mode} PROPERTIES LABELS scenario TIMEOUT 240 RUN_SERIAL TRUE)
  swiftlet_domain_lock(scenario.security.${mode} ${domain})
endforeach()
# A component silent on its first secured start (a lost handshake): restarted, the flight completes.
swiftlet_pool_domain(domain)
add_test(NAME scenario.security.restart_unheard
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_restart.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
    ${CMAKE_SOURCE_DIR}/deploy/scenarios/forward.yaml ${CMAKE_BINARY_DIR}/test-runs/security-restart ${domain})
set_tests_properties(scenario.security.restart_unheard PROPERTIES LABELS scenario TIMEOUT 240 RUN_SERIAL TRUE)
swiftlet_domain_lock(scenario.security.restart_unheard ${domain})
