sg_add_test(test_fit_analytic SOURCES test_fit_analytic.cpp LIBS sphereguard::fit)
sg_add_test(test_fit_robot SOURCES test_fit_robot.cpp LIBS sphereguard::fit)
sg_add_test(test_fit_joint_sweep SOURCES test_joint_sweep.cpp LIBS sphereguard::fit)
sg_add_test(test_fit_foreign_spheres SOURCES test_foreign_spheres.cpp LIBS sphereguard::fit)
