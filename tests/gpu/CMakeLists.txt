# GPU tests: need an OpenGL 4.5 context, created through EGL (Mesa llvmpipe on CI). The CLI cases
# are in tests/cli.
add_executable(ves_gpu_tests
  AnalyticCompositionGpuTest.cpp
  AnalyticImagesGpuTest.cpp
  CompositionGpuTest.cpp
  CutPlanesGpuTest.cpp
  EdgeCasesGpuTest.cpp
  EmptySpaceSkippingGpuTest.cpp
  GridGeometryGpuTest.cpp
  IdMapGpuTest.cpp
  LabelOverlayGpuTest.cpp
  ManyLabelsGpuTest.cpp
  ProgressiveQualityGpuTest.cpp
  ProgressiveTilesGpuTest.cpp
  RayCastGpuTest.cpp
  RayCastProgramGpuTest.cpp
  RayMarchPathsGpuTest.cpp
  ReferenceImagesGpuTest.cpp
  SelectionOutlinesGpuTest.cpp
  SmoothBoundariesGpuTest.cpp
  StabilityGpuTest.cpp
  StateGuardGpuTest.cpp
  StepInvarianceGpuTest.cpp
  VariantsGpuTest.cpp)
target_link_libraries(ves_gpu_tests PRIVATE ves_headless ves_render ves_io ves_warnings GTest::gtest_main)
target_compile_definitions(ves_gpu_tests PRIVATE VES_TEST_DATA_DIR="${VES_TEST_DATA_DIR}")
# TIMEOUT: compiling every shader variant with a cold Mesa cache takes minutes on a loaded CI machine.
gtest_discover_tests(ves_gpu_tests PROPERTIES LABELS gpu TIMEOUT 1200 DISCOVERY_TIMEOUT 60)
