# The vehicle description and every component's model built from it.
swiftlet_gtest(test_vehicle SOURCES test_vehicle.cpp
  LIBS swiftlet_sim swiftlet_estimator swiftlet_guidance swiftlet_attitude swiftlet_params)
target_compile_definitions(test_vehicle PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")

# Every shipped vehicle flies the six Table III primitives and the rectangle with every
# controller, in lockstep and composed in one process (the cheapest deterministic run), named by
# --vehicle so that every component is given the vehicle (pool domains, tests/CMakeLists.txt). Then, per vehicle,
# the thesis's ordering: bang-bang arrives before PID on every primitive and laps the rectangle
# faster, and compensation cuts bang-bang's overshoot on all of them. PID flies the gains of
# each vehicle's <name>.pid.yaml (docs/vehicles.md, PID gains per vehicle).
set(primitives forward backward sideways forward-sideways forward-up forward-down)
foreach(vehicle bebop crazyflie camera-quad)
  set(runs_${vehicle}_primitives)
  set(runs_${vehicle}_rectangle)
  foreach(scenario ${primitives} rectangle)
    set(group primitives)
    if(scenario STREQUAL "rectangle")
      set(group rectangle)
    endif()
    foreach(controller bangbang bangbang-comp pid)
      swiftlet_pool_domain(domain)
      set(run ${CMAKE_BINARY_DIR}/test-runs/vehicles/${vehicle}/${scenario}-${controller})
      list(APPEND runs_${vehicle}_${group} ${run})
      add_test(NAME vehicle.${vehicle}.${scenario}.${controller}
        COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/${scenario}.yaml --lockstep --compose --quiet
          --no-report --vehicle ${CMAKE_SOURCE_DIR}/deploy/vehicles/${vehicle}.yaml --controller ${controller}
          --domain ${domain} --out ${run})
      set_tests_properties(vehicle.${vehicle}.${scenario}.${controller} PROPERTIES LABELS vehicle TIMEOUT 300
        FIXTURES_SETUP vehicle_${vehicle}_${group})
      swiftlet_domain_lock(vehicle.${vehicle}.${scenario}.${controller} ${domain})
    endforeach()
  endforeach()
  add_test(NAME vehicle.${vehicle}.primitives.ordering
    COMMAND swiftlet_cli compare ${runs_${vehicle}_primitives}
      --expect "bangbang.time_of_arrival_s < pid.time_of_arrival_s"
      --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m")
  set_tests_properties(vehicle.${vehicle}.primitives.ordering PROPERTIES LABELS vehicle
    FIXTURES_REQUIRED vehicle_${vehicle}_primitives)
  add_test(NAME vehicle.${vehicle}.rectangle.ordering
    COMMAND swiftlet_cli compare ${runs_${vehicle}_rectangle}
      --expect "bangbang.lap_time_s < pid.lap_time_s"
      --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m")
  set_tests_properties(vehicle.${vehicle}.rectangle.ordering PROPERTIES LABELS vehicle
    FIXTURES_REQUIRED vehicle_${vehicle}_rectangle)
  # The shipped PID gains are what `swiftlet tune-pid` finds for the vehicle today.
  add_test(NAME vehicle.${vehicle}.pid_tuning_reproduces
    COMMAND swiftlet_cli tune-pid --vehicle ${CMAKE_SOURCE_DIR}/deploy/vehicles/${vehicle}.yaml --check)
  set_tests_properties(vehicle.${vehicle}.pid_tuning_reproduces PROPERTIES LABELS vehicle)
endforeach()

# Refusals of the launcher and a vehicle file a user writes (domain 19).
add_test(NAME vehicle.launch_refusals_and_user_vehicle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refusals.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/vehicles/refusals 19)
set_tests_properties(vehicle.launch_refusals_and_user_vehicle PROPERTIES LABELS vehicle TIMEOUT 300)

swiftlet_flights_without_gap()
