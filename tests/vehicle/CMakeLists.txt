# The vehicle description and every component's model built from it.
swiftlet_gtest(test_vehicle SOURCES test_vehicle.cpp
  LIBS swiftlet_sim swiftlet_estimator swiftlet_guidance swiftlet_attitude swiftlet_params)
target_compile_definitions(test_vehicle PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")

# Every shipped vehicle flies the forward primitive and the rectangle with every controller, in
# lockstep and composed in one process (the cheapest deterministic run), named by --vehicle so
# that every component is given the vehicle (domains 1-18). Then, per vehicle, the thesis's
# ordering: bang-bang arrives before PID on the primitive, and compensation cuts bang-bang's
# overshoot on both. (Lap times are not ordered for every vehicle: the camera quad's bang-bang
# laps the rectangle slower than PID, docs/vehicles.md.)
set(domain 0)
foreach(vehicle bebop crazyflie camera-quad)
  foreach(scenario forward rectangle)
    set(runs_${vehicle}_${scenario})
    foreach(controller bangbang bangbang-comp pid)
      math(EXPR domain "${domain} + 1")
      set(run ${CMAKE_BINARY_DIR}/test-runs/vehicles/${vehicle}/${scenario}-${controller})
      list(APPEND runs_${vehicle}_${scenario} ${run})
      add_test(NAME vehicle.${vehicle}.${scenario}.${controller}
        COMMAND swiftlet_cli launch ${CMAKE_SOURCE_DIR}/deploy/scenarios/${scenario}.yaml --lockstep --compose --quiet
          --vehicle ${CMAKE_SOURCE_DIR}/deploy/vehicles/${vehicle}.yaml --controller ${controller}
          --domain ${domain} --out ${run})
      set_tests_properties(vehicle.${vehicle}.${scenario}.${controller} PROPERTIES LABELS vehicle TIMEOUT 300
        FIXTURES_SETUP vehicle_${vehicle}_${scenario})
    endforeach()
  endforeach()
  add_test(NAME vehicle.${vehicle}.forward.ordering
    COMMAND swiftlet_cli compare ${runs_${vehicle}_forward}
      --expect "bangbang.time_of_arrival_s < pid.time_of_arrival_s"
      --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m")
  set_tests_properties(vehicle.${vehicle}.forward.ordering PROPERTIES LABELS vehicle
    FIXTURES_REQUIRED vehicle_${vehicle}_forward)
  add_test(NAME vehicle.${vehicle}.rectangle.ordering
    COMMAND swiftlet_cli compare ${runs_${vehicle}_rectangle}
      --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m")
  set_tests_properties(vehicle.${vehicle}.rectangle.ordering PROPERTIES LABELS vehicle
    FIXTURES_REQUIRED vehicle_${vehicle}_rectangle)
endforeach()

# Refusals of the launcher and a vehicle file a user writes (domain 19).
add_test(NAME vehicle.launch_refusals_and_user_vehicle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refusals.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-runs/vehicles/refusals 19)
set_tests_properties(vehicle.launch_refusals_and_user_vehicle PROPERTIES LABELS vehicle TIMEOUT 300)
