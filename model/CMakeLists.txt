# The example tasks and the Franka Research 3's dynamics, generated at build time as the
# firmware uses them (targets tandem_task_<name>, tandem_robot_Fr3).
tandem_add_task(button_press ${CMAKE_CURRENT_SOURCE_DIR}/tasks/button_press/task.yaml)
tandem_add_task(leaf_polish ${CMAKE_CURRENT_SOURCE_DIR}/tasks/leaf_polish/task.yaml)
tandem_add_task(lasa_leaf_2 ${CMAKE_CURRENT_SOURCE_DIR}/tasks/lasa_leaf_2/task.yaml)
# The tool at the URDF's defaults; rotor inertia 0.1 kg m^2 per joint (the armature of
# MuJoCo Menagerie's FR3 model, not an identified value: the URDF has none, and without
# it the wrist is far too light for the paper's damping 2 sqrt(K) at 1 kHz).
tandem_add_robot(Fr3 ${CMAKE_CURRENT_SOURCE_DIR}/robots/fr3.urdf ARMATURE 0.1)
