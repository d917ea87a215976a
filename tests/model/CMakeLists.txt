# The model builder on real robots with cuRobo's sphere sets, and tree kinematics against the
# arms' chains.
sg_add_test(test_model_builder
  SOURCES test_control_model_builder.cpp test_tree_kinematics.cpp
  LIBS sphereguard::model)
