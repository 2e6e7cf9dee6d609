# GPU tests: need an OpenGL 4.5 context, created through EGL (Mesa llvmpipe on CI). The CLI cases
# are in tests/cli.
add_executable(ves_gpu_tests
  EdgeCaseTest.cpp
  GridGeometryTest.cpp
  LabelOverlayTest.cpp
  ManyLabelsTest.cpp
  OracleTest.cpp
  ProgressiveTileTest.cpp
  RayCastTest.cpp
  ReferenceImageTest.cpp
  SelectionOutlineTest.cpp
  StabilityTest.cpp
  StateGuardTest.cpp
  VariantTest.cpp)
target_link_libraries(ves_gpu_tests PRIVATE ves_headless ves_render ves_io ves_warnings GTest::gtest_main)
target_compile_definitions(ves_gpu_tests PRIVATE VES_TEST_DATA_DIR="${VES_TEST_DATA_DIR}")
gtest_discover_tests(ves_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
