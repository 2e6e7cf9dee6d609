# Checks that run vesalius-render as a user does and measure its images.
add_executable(ves_cli_lens_check LensCheck.cpp)
add_executable(ves_cli_image_check ImageCheck.cpp)
target_link_libraries(ves_cli_image_check PRIVATE ves_warnings PkgConfig::PNG)
target_link_libraries(ves_cli_lens_check PRIVATE ves_warnings PkgConfig::PNG)

# Issue 12: the lens at the default settings changes the image inside the disc (PSNR < 25 dB against
# the image without the lens) and keeps it outside (>= 35 dB), for the command the issue names.
add_test(NAME cli.lens_changes_inside_keeps_outside
         COMMAND ves_cli_lens_check $<TARGET_FILE:vesalius-render> ${CMAKE_CURRENT_BINARY_DIR}/lens 0.5,0.55,0.3)
set_tests_properties(cli.lens_changes_inside_keeps_outside PROPERTIES LABELS gpu TIMEOUT 300)

# Issue 13.5: every numeric option refuses a value outside its declared range, with the range.
add_test(NAME cli.options_outside_their_range_are_refused
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/out-of-range.sh $<TARGET_FILE:vesalius-render>)

# Issue 13 item 4: a label map of 65535 distinct values (the most the loader accepts) renders
# through the CLI, and its labels show.
add_executable(ves_cli_many_labels ManyLabelsCheck.cpp)
target_link_libraries(ves_cli_many_labels PRIVATE ves_io ves_warnings PkgConfig::PNG)
add_test(NAME cli.renders_65535_labels
         COMMAND ves_cli_many_labels $<TARGET_FILE:vesalius-render> ${CMAKE_CURRENT_BINARY_DIR}/many-labels)
set_tests_properties(cli.renders_65535_labels PROPERTIES LABELS gpu TIMEOUT 300)

# Issue 15: every DICOM test file pydicom ships, alone in a folder: no signal, no hang; greyscale
# images render, the rest exit 1 naming what they are (tests/corpus/pydicom-dicom.tsv).
add_test(NAME cli.pydicom_dicom_corpus COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dicom-corpus.sh $<TARGET_FILE:vesalius-render> ${VES_PYDICOM_TEST_FILES} ${CMAKE_SOURCE_DIR}/tests/corpus/pydicom-dicom.tsv ${CMAKE_CURRENT_BINARY_DIR}/pydicom-corpus)
set_tests_properties(cli.pydicom_dicom_corpus PROPERTIES LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 900)
# A reader crash under vesalius-render is a message and exit 1 (the probe isolates it), not a signal.
add_test(NAME cli.render_reader_crash_is_a_message COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reader-crash.sh $<TARGET_FILE:vesalius-render> ${CMAKE_CURRENT_BINARY_DIR}/reader-crash)
