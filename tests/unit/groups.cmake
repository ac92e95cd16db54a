# Every unit test group, once:
#   tandem_unit_group(GROUP PROGRAM SOURCE... [ON_TARGET] [EXCEPTIONS])
# PROGRAM names the library under test; its test program (tandem_<PROGRAM>_tests) links only
# what that library needs (tests/CMakeLists.txt). ON_TARGET: the group runs in the Cortex-M7
# test image too (tests/target). EXCEPTIONS: the files throw or catch (file formats, the
# host's link); all others are built with -fno-exceptions like the core, so that coverage
# measures the core's own branches, not exception landing pads. Each group is the CTest test
# unit.GROUP.

# The core: the controller's parts and the tick.
tandem_unit_group(Placement core test_placement.cpp ON_TARGET)
tandem_unit_group(KdTree core test_kd_tree.cpp ON_TARGET)
tandem_unit_group(BoundedSearch core test_bounded_search.cpp)
tandem_unit_group(MotionGenerator core test_motion_generator.cpp ON_TARGET)
tandem_unit_group(AuthorityArbitrator core test_authority_arbitrator.cpp ON_TARGET)
tandem_unit_group(EnergyTank core test_energy_tank.cpp ON_TARGET)
tandem_unit_group(SpatialSpring core test_spatial_spring.cpp ON_TARGET)
tandem_unit_group(ImpedanceController core test_impedance_controller.cpp ON_TARGET)
tandem_unit_group(ReferenceIntegrator core test_reference_integrator.cpp ON_TARGET)
tandem_unit_group(TaskSpace core test_task_space.cpp ON_TARGET)
tandem_unit_group(NullSpaceCoupling core test_null_space_coupling.cpp)
tandem_unit_group(TankPort core test_tank_port.cpp)
tandem_unit_group(Controller core test_controller.cpp ON_TARGET)
tandem_unit_group(ControllerProperties core test_controller_properties.cpp ON_TARGET)
tandem_unit_group(Contact core test_contact.cpp)
tandem_unit_group(ClosedLoop core test_closed_loop.cpp)
tandem_unit_group(Elementary core test_elementary.cpp ON_TARGET)

# Code generation: the demonstration and task files, the generated tables, the LASA reader,
# robot descriptions.
tandem_unit_group(DemonstrationCsv codegen test_demonstration_csv.cpp EXCEPTIONS)
tandem_unit_group(TaskFile codegen test_task_file.cpp EXCEPTIONS)
tandem_unit_group(GeneratedTask codegen test_generated_task.cpp)
tandem_unit_group(Lasa codegen test_lasa.cpp EXCEPTIONS)
tandem_unit_group(RobotDescription codegen test_robot_description.cpp EXCEPTIONS)

# The generated robot dynamics against KDL and Simbody.
tandem_unit_group(RobotDynamics robot test_robot_dynamics.cpp)
tandem_unit_group(RobotDynamicsSimbody robot test_robot_dynamics_simbody.cpp EXCEPTIONS)

# The link's protocol: frames, tags, sessions.
tandem_unit_group(Protocol protocol test_protocol.cpp ON_TARGET)
tandem_unit_group(SipHash protocol test_siphash.cpp ON_TARGET)
tandem_unit_group(SipHashOpenSsl protocol test_siphash_openssl.cpp)
tandem_unit_group(AuthenticatedFrame protocol test_authenticated_frame.cpp ON_TARGET)
tandem_unit_group(Session protocol test_session.cpp ON_TARGET)

# The board's link server and network stack, and the host's end of the link.
tandem_unit_group(KeyFile link test_key_file.cpp)
tandem_unit_group(LinkSettings link test_link_settings.cpp ON_TARGET)
tandem_unit_group(LinkServer link test_link_server.cpp ON_TARGET)
tandem_unit_group(AuthenticatedLink link test_authenticated_link.cpp ON_TARGET)
tandem_unit_group(HostLink link test_host_link.cpp EXCEPTIONS)
tandem_unit_group(Net link test_net.cpp ON_TARGET)
