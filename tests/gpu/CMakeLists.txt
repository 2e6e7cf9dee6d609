# GPU tests: need an OpenGL 4.5 context, created through EGL (Mesa llvmpipe on CI).
add_executable(ves_gpu_tests
  EdgeCaseTest.cpp
  GridGeometryTest.cpp
  LabelOverlayTest.cpp
  ManyLabelsTest.cpp
  OracleTest.cpp
  ProgressiveTileTest.cpp
  RayCastProgramTest.cpp
  RayCastTest.cpp
  ReferenceImageTest.cpp
  SelectionOutlineTest.cpp
  StabilityTest.cpp
  StateGuardTest.cpp
  VariantTest.cpp)
target_link_libraries(ves_gpu_tests PRIVATE ves_headless ves_render ves_io ves_warnings GTest::gtest_main)
target_compile_definitions(ves_gpu_tests PRIVATE VES_TEST_DATA_DIR="${VES_TEST_DATA_DIR}")
gtest_discover_tests(ves_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# The CLI as a user runs it.
add_test(NAME cli.renders_phantom COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x80 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-phantom.png && \
$<TARGET_FILE:ves_cli_image_check> ${CMAKE_CURRENT_BINARY_DIR}/cli-phantom.png 96 80")
add_test(NAME cli.frames_prints_median COMMAND vesalius-render --phantom --phantom-voxel-mm 4 --size 64x64 --frames 3
         --out ${CMAKE_CURRENT_BINARY_DIR}/cli-frames.png)
set_tests_properties(cli.frames_prints_median PROPERTIES PASS_REGULAR_EXPRESSION "ms_per_frame_median: [0-9.]+\n$")
add_test(NAME cli.bad_input_fails_with_message COMMAND vesalius-render --ct ${CMAKE_CURRENT_BINARY_DIR}/missing.nii)
set_tests_properties(cli.bad_input_fails_with_message PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.bad_input_message COMMAND sh -c "$<TARGET_FILE:vesalius-render> --ct /nonexistent/ct.nii 2>&1 | grep -q 'ct.nii: file or folder not found'")
add_test(NAME cli.labels_overlay_and_layout_json COMMAND sh -c "$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 480x360 --labels-overlay --select Liver --out ${CMAKE_CURRENT_BINARY_DIR}/cli-labels.png --layout-out ${CMAKE_CURRENT_BINARY_DIR}/cli-layout.json && grep -q '\"caption\": \"Liver\", .*\"selected\": true' ${CMAKE_CURRENT_BINARY_DIR}/cli-layout.json")
add_test(NAME cli.label_coherence_prints_figures COMMAND vesalius-render --phantom --phantom-voxel-mm 6 --size 320x240 --label-coherence 3)
set_tests_properties(cli.label_coherence_prints_figures PROPERTIES PASS_REGULAR_EXPRESSION "mean_label_displacement_px_per_degree_coherent: [0-9.]+")
add_test(NAME cli.bench_quick COMMAND vesalius-bench --quick --out-dir ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
set_tests_properties(cli.bench_quick PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*bench-quick" TIMEOUT 300)
set_tests_properties(cli.bench_quick cli.renders_phantom cli.frames_prints_median cli.labels_overlay_and_layout_json cli.label_coherence_prints_figures PROPERTIES LABELS gpu)

# GPU faults provoked for real (issue 7): a driver below OpenGL 4.5, no EGL vendor at all, and a
# frame whose ray textures exceed what the driver can allocate (GL_OUT_OF_MEMORY from llvmpipe).
set(VES_EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/expect-failure.sh)
add_test(NAME cli.gl_below_4_5_is_named
         COMMAND ${VES_EXPECT_FAILURE} "OpenGL 4.5 core context" $<TARGET_FILE:vesalius-render> --phantom
                 --phantom-voxel-mm 8 --size 32x32 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-gl33.png)
set_tests_properties(cli.gl_below_4_5_is_named PROPERTIES LABELS gpu ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3")
add_test(NAME cli.missing_egl_is_named
         COMMAND ${VES_EXPECT_FAILURE} "no headless EGL display" $<TARGET_FILE:vesalius-render> --phantom
                 --phantom-voxel-mm 8 --size 32x32 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-noegl.png)
set_tests_properties(cli.missing_egl_is_named PROPERTIES LABELS gpu
                     ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json")
add_test(NAME cli.gpu_out_of_memory_is_named
         COMMAND ${VES_EXPECT_FAILURE} "GL_OUT_OF_MEMORY" $<TARGET_FILE:vesalius-render> --phantom
                 --phantom-voxel-mm 8 --size 16384x16384 --out ${CMAKE_CURRENT_BINARY_DIR}/cli-oom.png)
set_tests_properties(cli.gpu_out_of_memory_is_named PROPERTIES LABELS gpu SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     ENVIRONMENT "SKIP_IF_IT_SUCCEEDS=this GPU holds a 16384^2 frame (8 GiB of ray textures)")

add_test(NAME cli.renders_in_german_locale COMMAND vesalius-render --phantom --phantom-voxel-mm 4 --size 64x64
         --labels-overlay --out ${CMAKE_CURRENT_BINARY_DIR}/cli-de.png)
set_tests_properties(cli.renders_in_german_locale PROPERTIES LABELS gpu ENVIRONMENT "LC_ALL=de_DE.UTF-8")
# Smooth boundaries are the default: the default image is the smooth one, voxel boundaries differ,
# and a wrong mode is refused with the choices.
set(_b ${CMAKE_CURRENT_BINARY_DIR}/cli-boundaries)
add_test(NAME cli.boundaries_default_is_smooth COMMAND sh -c "\
R='$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x96' && \
$R --out ${_b}-default.png && $R --boundaries smooth --out ${_b}-smooth.png && \
$R --boundaries voxel --out ${_b}-voxel.png && \
cmp -s ${_b}-default.png ${_b}-smooth.png && ! cmp -s ${_b}-default.png ${_b}-voxel.png && \
! $R --boundaries round 2>${_b}-error.txt && grep -q 'smooth or voxel' ${_b}-error.txt")
set_tests_properties(cli.boundaries_default_is_smooth PROPERTIES LABELS gpu)
