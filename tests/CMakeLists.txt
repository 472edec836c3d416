include(GoogleTest)

# The quick tests (`ctest -L quick`, under 2 minutes on 2 cores: docs/model-interface.md) for
# the edit-test loop: the layer rule, the building blocks' unit tests and the CLI scripts that
# run no solver of any size. The full suite is every test.
set(EW_QUICK_TESTS
  test_matfile test_assignment test_dense_sym_band test_axi_integrators test_solid_integrators test_wedge_elements
  test_profile test_s1002 test_section_mesher test_perturbation test_axis_regularity test_mesh_exports_wedges
  cli.profile2mesh cli.matinfo_matdiff cli.help_examples cli.bad_input_options
  test_noise test_bem_axi test_rotating_asymmetry test_large_modes)
list(APPEND EW_QUICK_TESTS cli.memory_tree)  # --max-memory over the process tree (modes and its Sturm count)

# Executables whose tests share one costly fixture (a 3-D model, its Campbell result, a modal
# basis, cached in a static): run whole, as under the sanitizers, the fixture is made once
# instead of once per discovered test (measured: docs/verification.md, "ctest wall time").
set(EW_WHOLE_TESTS test_fe3d_rotating test_coupling_map test_wheelset_labels test_frf test_shape_fields)

# Unit and verification tests: one GoogleTest executable per file in tests/unit/.
file(GLOB EW_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
foreach(src ${EW_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE eulerwheel GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set(labels unit)
  if(name IN_LIST EW_QUICK_TESTS)
    set(labels "unit;quick")
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(EW_SANITIZE OR name IN_LIST EW_WHOLE_TESTS)
    # Under the sanitizers each executable runs whole, once: the fixtures it caches (meshes,
    # matrices, spectra) are then made once, not once per test (scripts/test-sanitized).
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  else()
    # The discovered tests' properties pass through a generated script that splits a list:
    # one label, "unit-quick", which -L unit and -L quick (regular expressions) both select.
    string(REPLACE ";" "-" discovered_labels "${labels}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${discovered_labels}")
  endif()
  # GoogleTest and Eigen parsed once for all unit tests (a precompiled header), not once
  # per file: they are most of each test's compile time.
  if(EW_UNIT_TEST_TARGETS)
    target_precompile_headers(${name} REUSE_FROM ${EW_UNIT_TEST_PCH})
  else()
    set(EW_UNIT_TEST_PCH ${name})
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Dense> <Eigen/Sparse> <cmath> <map> <string> <vector>)
  endif()
  list(APPEND EW_UNIT_TEST_TARGETS ${name})
endforeach()
# The unit tests alone (scripts/test-sanitized --unit builds no tool).
add_custom_target(unit_tests)
add_dependencies(unit_tests ${EW_UNIT_TEST_TARGETS})

# Command-line tests: each script runs the tools the way users do.
file(GLOB EW_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${EW_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set(labels cli)
  if(cli.${name} IN_LIST EW_QUICK_TESTS)
    set(labels "cli;quick")
  endif()
  set_tests_properties(cli.${name} PROPERTIES LABELS "${labels}"
    ENVIRONMENT "EW_BIN=${CMAKE_BINARY_DIR}/bin;EW_SRC=${CMAKE_SOURCE_DIR};LANG=C;LC_ALL=C")
endforeach()

# The include-layer rule (tests/layers/include_layers.sh): no file of lib/ or tools/ includes
# a header of a higher layer; --self-test first shows that an upward include is caught.
add_test(NAME include_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/include_layers.sh --self-test ${CMAKE_SOURCE_DIR})
set_tests_properties(include_layers PROPERTIES LABELS "quick")

# The distributed backend (EW_SLEPC, docs/distributed.md): with 1 and 2 MPI ranks against the
# serial solvers. Built and run only with the backend.
if(EW_SLEPC)
  add_test(NAME mpi.slepc_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/slepc_modes.sh)
  set_tests_properties(mpi.slepc_modes PROPERTIES LABELS "mpi"
    ENVIRONMENT "EW_BIN=${CMAKE_BINARY_DIR}/bin;EW_SRC=${CMAKE_SOURCE_DIR};LANG=C;LC_ALL=C")
  add_test(NAME mpi.slepc_campbell COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/slepc_campbell.sh)
  set_tests_properties(mpi.slepc_campbell PROPERTIES LABELS "mpi"
    ENVIRONMENT "EW_BIN=${CMAKE_BINARY_DIR}/bin;EW_SRC=${CMAKE_SOURCE_DIR};LANG=C;LC_ALL=C")
  add_test(NAME mpi.pep_campbell COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/pep_campbell.sh)
  set_tests_properties(mpi.pep_campbell PROPERTIES LABELS "mpi"
    ENVIRONMENT "EW_BIN=${CMAKE_BINARY_DIR}/bin;EW_BENCH=${CMAKE_BINARY_DIR}/bench;LANG=C;LC_ALL=C")
endif()

# Scheduling (ctest -j): the long tests start first. A fresh clone (CI) has no timing history
# (Testing/Temporary/CTestCostData.txt), so ctest starts tests in their number order and a
# two-minute test that happens to start last stretches the wall time by its whole length.
# COST is the test's seconds as CI measured them (docs/verification.md, "ctest wall time"):
# only the order matters, and ctest replaces it by its own history once it has one.
if(EW_SANITIZE)
  set(EW_TEST_COSTS test_modal_vs_axi 129 test_fe3d_rotating 84 test_perturbation 83 test_wheelset_labels 52
    test_contact_campbell 51 test_frf 35 test_modal_model 33 test_solid_cylinder_3d 21 test_coupling_map 19
    test_fe3d_identities 17 test_gyro_solver 15 test_bem_axi 13 test_axi_plate_ring 6)
else()
  set(EW_TEST_COSTS cli.examples_figures 120 cli.wheelset 54 cli.frf_rotating 52 mpi.slepc_modes 44
    mpi.slepc_campbell 44 cli.rotating_frame 44 cli.extrude3d 43 mpi.pep_campbell 40 cli.bad_input 35 cli.frf 32
    cli.help_examples 32 cli.bad_input_options 30 cli.campbell 27 test_fe3d_rotating 20 cli.determinism_analyses 18
    cli.memory_limit 16 cli.rollnoise 16 cli.imperfect 15 cli.rollnoise_bem 15 cli.modeshapes_rotating 14
    cli.determinism_models 14 cli.modeshapes 12 cli.pipelines 12 cli.modal 12 cli.python_examples 11
    cli.mactrack_rotating 11 test_coupling_map 10 cli.orbits 10 test_wheelset_labels 10 test_frf 10)
endif()
list(LENGTH EW_TEST_COSTS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET EW_TEST_COSTS ${i} test)
  list(GET EW_TEST_COSTS ${j} cost)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES COST ${cost})
  endif()
endforeach()
