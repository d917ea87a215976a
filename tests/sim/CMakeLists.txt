# The simulation: FCL ground truth against analytic distances, planner/metrics/scenarios on a
# hand-built robot, and end to end on the demo robot and Baxter.
sg_add_test(test_sim_ground_truth SOURCES ground_truth_test.cpp LIBS sphereguard::sim)
sg_add_test(test_sim_core SOURCES simulation_test.cpp one_arm_test.cpp LIBS sphereguard::sim)
sg_add_test(test_sim_robots SOURCES robots_test.cpp LIBS sphereguard::sim)
sg_add_test(test_sim_tuner SOURCES tuner_test.cpp LIBS sphereguard::sim)
