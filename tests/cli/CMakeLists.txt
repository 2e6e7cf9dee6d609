# The CLI as a user runs it: every cli.* case, and the checks that measure its images.

# ves_cli_test(NAME <name> COMMAND <command> [<arg>...]
#              [LABELS <label>...] [ENVIRONMENT <variable>=<value>...]
#              [PASS_REGULAR_EXPRESSION <regex>] [SKIP_REGULAR_EXPRESSION <regex>] [SKIP_RETURN_CODE <code>]
#              [TIMEOUT <seconds>] [WILL_FAIL])
# One CLI case: add_test with the given properties (cases that render are labelled gpu).
function(ves_cli_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "WILL_FAIL" "NAME;PASS_REGULAR_EXPRESSION;SKIP_REGULAR_EXPRESSION;SKIP_RETURN_CODE;TIMEOUT"
                        "COMMAND;LABELS;ENVIRONMENT")
  if(NOT arg_NAME OR NOT arg_COMMAND OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ves_cli_test(NAME <name> COMMAND <command>...): got '${ARGV}'")
  endif()
  add_test(NAME ${arg_NAME} COMMAND ${arg_COMMAND})
  # One property a call, each value quoted: a list (several labels or variables) stays one value.
  foreach(property LABELS ENVIRONMENT PASS_REGULAR_EXPRESSION SKIP_REGULAR_EXPRESSION SKIP_RETURN_CODE TIMEOUT)
    if(NOT "${arg_${property}}" STREQUAL "")
      set_tests_properties(${arg_NAME} PROPERTIES ${property} "${arg_${property}}")
    endif()
  endforeach()
  if(arg_WILL_FAIL)
    set_tests_properties(${arg_NAME} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

add_executable(ves_cli_lens_check LensCheck.cpp)
add_executable(ves_cli_image_check ImageCheck.cpp)
add_executable(ves_cli_colour_check ColourCheck.cpp)
target_link_libraries(ves_cli_image_check PRIVATE ves_warnings PkgConfig::PNG)
target_link_libraries(ves_cli_colour_check PRIVATE ves_warnings PkgConfig::PNG)
target_link_libraries(ves_cli_lens_check PRIVATE ves_warnings PkgConfig::PNG)

set(_out ${CMAKE_CURRENT_BINARY_DIR})
ves_cli_test(NAME cli.renders_phantom LABELS gpu COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x80 --out ${_out}/cli-phantom.png && \
$<TARGET_FILE:ves_cli_image_check> ${_out}/cli-phantom.png 96 80")
ves_cli_test(NAME cli.frames_prints_median LABELS gpu
             COMMAND vesalius-render --phantom --phantom-voxel-mm 4 --size 64x64 --frames 3 --out ${_out}/cli-frames.png
             PASS_REGULAR_EXPRESSION "gpu_memory_mb: [0-9.]+ \\(per voxel: ct 2.00, gradient 6.00, labels 2.00, smooth boundaries 8.00, blocks [0-9.]+ B; per pixel [0-9.]+ B; TF table [0-9.]+ MB\\)\nms_per_frame_median: [0-9.]+\n$")
ves_cli_test(NAME cli.bad_input_fails_with_message COMMAND vesalius-render --ct ${_out}/missing.nii WILL_FAIL)
ves_cli_test(NAME cli.bad_input_message
             COMMAND sh -c "$<TARGET_FILE:vesalius-render> --ct /nonexistent/ct.nii 2>&1 | grep -q 'ct.nii: file or folder not found'")
# --anatomy-out: descriptions, languages and states of a TotalSegmentator data set, the round trip
# through --anatomy, and the message for an unwritable path (no GL needed: it renders nothing).
ves_cli_test(NAME cli.anatomy_out_round_trips
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/anatomy-out.sh $<TARGET_FILE:vesalius-render> ${_out}
             PASS_REGULAR_EXPRESSION "anatomy-out: ok")
ves_cli_test(NAME cli.anatomy_out_of_the_phantom COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 8 --anatomy-out ${_out}/cli-phantom-anatomy.xml && \
grep -q '<caption lang=\"de\">Leber</caption>' ${_out}/cli-phantom-anatomy.xml && \
grep -q '<name lang=\"de\">Rumpfphantom</name>' ${_out}/cli-phantom-anatomy.xml")
ves_cli_test(NAME cli.labels_overlay_and_layout_json LABELS gpu
             COMMAND sh -c "$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 480x360 --labels-overlay --select Liver --out ${_out}/cli-labels.png --layout-out ${_out}/cli-layout.json && grep -q '\"caption\": \"Liver\", .*\"selected\": true' ${_out}/cli-layout.json")
ves_cli_test(NAME cli.label_coherence_prints_figures LABELS gpu
             COMMAND vesalius-render --phantom --phantom-voxel-mm 6 --size 320x240 --label-coherence 3
             PASS_REGULAR_EXPRESSION "mean_label_displacement_px_per_degree_coherent: [0-9.]+")
ves_cli_test(NAME cli.bench_quick LABELS gpu TIMEOUT 300
             COMMAND vesalius-bench --quick --out-dir ${_out}/bench-quick
             PASS_REGULAR_EXPRESSION "wrote .*bench-quick")

# GPU faults provoked for real: a driver below OpenGL 4.5, no EGL vendor at all, and a
# frame whose ray textures exceed what the driver can allocate (GL_OUT_OF_MEMORY from llvmpipe).
set(_expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect-failure.sh)
ves_cli_test(NAME cli.gl_below_4_5_is_named LABELS gpu ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3"
             COMMAND ${_expect_failure} "OpenGL 4.5 core context" $<TARGET_FILE:vesalius-render> --phantom
                     --phantom-voxel-mm 8 --size 32x32 --out ${_out}/cli-gl33.png)
ves_cli_test(NAME cli.missing_egl_is_named LABELS gpu
             ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${_out}/no-such-vendor.json"
             COMMAND ${_expect_failure} "no headless EGL display" $<TARGET_FILE:vesalius-render> --phantom
                     --phantom-voxel-mm 8 --size 32x32 --out ${_out}/cli-noegl.png)
ves_cli_test(NAME cli.gpu_out_of_memory_is_named LABELS gpu SKIP_REGULAR_EXPRESSION "SKIPPED:"
             ENVIRONMENT "SKIP_IF_IT_SUCCEEDS=this GPU holds a 16384^2 frame (8 GiB of ray textures)"
             COMMAND ${_expect_failure} "GL_OUT_OF_MEMORY" $<TARGET_FILE:vesalius-render> --phantom
                     --phantom-voxel-mm 8 --size 16384x16384 --out ${_out}/cli-oom.png)

ves_cli_test(NAME cli.renders_in_german_locale LABELS gpu ENVIRONMENT "LC_ALL=de_DE.UTF-8"
             COMMAND vesalius-render --phantom --phantom-voxel-mm 4 --size 64x64 --labels-overlay
                     --out ${_out}/cli-de.png)
# Smooth boundaries are the default: the default image is the smooth one, voxel boundaries differ,
# and a wrong mode is refused with the choices.
set(_b ${_out}/cli-boundaries)
ves_cli_test(NAME cli.boundaries_default_is_smooth LABELS gpu COMMAND sh -c "\
R='$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x96' && \
$R --out ${_b}-default.png && $R --boundaries smooth --out ${_b}-smooth.png && \
$R --boundaries voxel --out ${_b}-voxel.png && \
cmp -s ${_b}-default.png ${_b}-smooth.png && ! cmp -s ${_b}-default.png ${_b}-voxel.png && \
! $R --boundaries round 2>${_b}-error.txt && grep -q 'smooth or voxel' ${_b}-error.txt")

# The lens at the default settings changes the image inside the disc (PSNR < 25 dB against
# the image without the lens) and keeps it outside (>= 35 dB), for the command the issue names.
ves_cli_test(NAME cli.lens_changes_inside_keeps_outside LABELS gpu TIMEOUT 300
             COMMAND ves_cli_lens_check $<TARGET_FILE:vesalius-render> ${_out}/lens 0.5,0.55,0.3)

# Lessons: --list-lessons, a built-in step and a lesson file rendered, wrong uses refused.
ves_cli_test(NAME cli.lessons_list_and_render LABELS gpu TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lessons.sh $<TARGET_FILE:vesalius-render> ${_out}/lessons
             PASS_REGULAR_EXPRESSION "lessons: ok")

# Pins: --pin labelled like the structures at the points given; wrong uses refused.
ves_cli_test(NAME cli.pins_are_labelled LABELS gpu TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pins.sh $<TARGET_FILE:vesalius-render> ${_out}/pins
             PASS_REGULAR_EXPRESSION "pins: ok")

# The interface translations: complete, current with the sources, placeholders and mnemonics kept.
ves_cli_test(NAME cli.translations_are_complete
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/translations-complete.sh ${CMAKE_SOURCE_DIR} ${_out}/translations
             PASS_REGULAR_EXPRESSION "translations: ok")

# Every numeric option refuses a value outside its declared range, with the range.
ves_cli_test(NAME cli.options_outside_their_range_are_refused
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/out-of-range.sh $<TARGET_FILE:vesalius-render>)

# Cross-sections (--slice): rendered on the CPU, so no GPU is needed. An axial slice of the
# phantom at a given size is a real image (ves_cli_image_check); without --size the image has the
# slice's natural size and the ID map holds label values; bad values are refused with a message.
set(_s ${_out}/cli-slice)
ves_cli_test(NAME cli.slice_axial_phantom COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --slice axial --size 96x80 --out ${_s}-axial.png && \
$<TARGET_FILE:ves_cli_image_check> ${_s}-axial.png 96 80")
ves_cli_test(NAME cli.slice_outline_bone_window_phantom COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --slice coronal --window bone --slice-labels outline \
  --select Liver --size 80x96 --out ${_s}-coronal.png && \
$<TARGET_FILE:ves_cli_image_check> ${_s}-coronal.png 80 96")
ves_cli_test(NAME cli.slice_natural_size_and_id_map COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --slice sagittal:0 --idmap-out ${_s}-idmap.json \
  --out ${_s}-sagittal.png > ${_s}-sagittal.txt && \
grep -q 'sagittal slice [0-9]* of [0-9]* at 0.00 mm, 4.000 mm per pixel, edges left A right P top S bottom I' ${_s}-sagittal.txt && \
grep -q '\"orientation\": \"sagittal\", \"position_mm\": 0, \"pixel_mm\": 4, \"label\": \\[0' ${_s}-idmap.json && \
grep -q ',[1-9][0-9]*,' ${_s}-idmap.json")
# Labels with leader lines on a slice (GPU: the captions are drawn by the 3D view's label renderer).
ves_cli_test(NAME cli.slice_labels_around_the_body LABELS gpu
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slice-labels.sh $<TARGET_FILE:vesalius-render> ${_s}-labels
             PASS_REGULAR_EXPRESSION "slice-labels: ok")
ves_cli_test(NAME cli.slice_bad_values_are_refused
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slice-errors.sh $<TARGET_FILE:vesalius-render> ${_s}-errors)

# Cuts of the 3D view (--cut, --crop, --cut-face): a coronal cut of the phantom seen from the
# front and an axial cut with label faces inside a crop box seen from above render and differ from
# the uncut views (ves_cli_image_check does not apply: a cap is black where the window says so);
# what the caps show is tested in tests/gpu (CutPlanes); bad values are refused with a message.
set(_c ${_out}/cli-cut)
ves_cli_test(NAME cli.cut_coronal_phantom LABELS gpu COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x128 --out ${_c}-uncut.png && \
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x128 --cut coronal --out ${_c}-coronal.png && \
! cmp -s ${_c}-uncut.png ${_c}-coronal.png")
ves_cli_test(NAME cli.cut_axial_labels_in_crop_box LABELS gpu COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x96 --view superior --out ${_c}-top.png && \
$<TARGET_FILE:vesalius-render> --phantom --phantom-voxel-mm 4 --size 96x96 --view superior --cut axial:0 \
  --cut-face labels --crop -120,120,-90,90,-400,400 --window lung --out ${_c}-axial.png && \
! cmp -s ${_c}-top.png ${_c}-axial.png")
ves_cli_test(NAME cli.cut_bad_values_are_refused
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cut-errors.sh $<TARGET_FILE:vesalius-render> ${_c}-errors)

# A label map of 65535 distinct values (the most the loader accepts) renders
# through the CLI, and its labels show.
add_executable(ves_cli_many_labels ManyLabelsCheck.cpp)
target_link_libraries(ves_cli_many_labels PRIVATE ves_io ves_warnings PkgConfig::PNG)
ves_cli_test(NAME cli.renders_65535_labels LABELS gpu TIMEOUT 300
             COMMAND ves_cli_many_labels $<TARGET_FILE:vesalius-render> ${_out}/many-labels)

# The hostile-input catalogue (tests/hostile): rejected cases must exit non-zero with the message
# on stderr, warned ones render and print the warning.
ves_cli_test(NAME cli.hostile_catalogue LABELS gpu TIMEOUT 600
             COMMAND ves_hostile_cli_check $<TARGET_FILE:vesalius-render> ${_out}/cli-catalogue)

# Every DICOM test file pydicom ships, alone in a folder: no signal, no hang; greyscale images
# render, the rest exit 1 naming what they are (tests/corpus/pydicom-dicom.tsv).
ves_cli_test(NAME cli.pydicom_dicom_corpus LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 900
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dicom-corpus.sh $<TARGET_FILE:vesalius-render>
                     ${VES_PYDICOM_TEST_FILES} ${CMAKE_SOURCE_DIR}/tests/corpus/pydicom-dicom.tsv ${_out}/pydicom-corpus)
# Every NIfTI and Analyze test file nibabel ships, alone in a folder: volumes render (4D series
# with a warning), the rest exit 1 naming what they are (tests/corpus/nibabel-nifti.tsv).
ves_cli_test(NAME cli.nibabel_nifti_corpus LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 600
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/nifti-corpus.sh $<TARGET_FILE:vesalius-render>
                     ${VES_NIBABEL_TEST_FILES} ${CMAKE_SOURCE_DIR}/tests/corpus/nibabel-nifti.tsv ${_out}/nibabel-corpus)
# A reader crash under vesalius-render is a message and exit 1 (the probe isolates it), not a signal.
ves_cli_test(NAME cli.render_reader_crash_is_a_message
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reader-crash.sh $<TARGET_FILE:vesalius-render> ${_out}/reader-crash)

# The version comes from project() in the top CMakeLists.txt: both programs print it, the window
# without a display, and --help names it.
string(REPLACE "." "\\." _version_regex "${PROJECT_VERSION}")
ves_cli_test(NAME cli.render_prints_version COMMAND vesalius-render --version
             PASS_REGULAR_EXPRESSION "^Vesalius ${_version_regex}\n$")
ves_cli_test(NAME cli.render_help_names_version COMMAND vesalius-render --help
             PASS_REGULAR_EXPRESSION "Vesalius ${_version_regex}")
ves_cli_test(NAME cli.app_prints_version COMMAND vesalius --version ENVIRONMENT "DISPLAY=" "QT_QPA_PLATFORM=xcb"
             PASS_REGULAR_EXPRESSION "^Vesalius ${_version_regex}\n$")
ves_cli_test(NAME cli.app_help_names_version COMMAND vesalius --help ENVIRONMENT "DISPLAY=" "QT_QPA_PLATFORM=xcb"
             PASS_REGULAR_EXPRESSION "Vesalius ${_version_regex}.*--sample <name>")

# The samples (core/io/Samples.hpp): --sample phantom always renders; --sample abdomen-ct renders
# the real CT when the build copied it (build/share/vesalius/samples, cmake/Samples.cmake), else
# skips saying so; a sample that is not installed is named with where it was looked for and what
# to do, an unknown one with the names, for vesalius-render and the window alike (the window
# before it needs a display: none is given here).
ves_cli_test(NAME cli.sample_phantom_renders LABELS gpu COMMAND sh -c "\
$<TARGET_FILE:vesalius-render> --sample phantom --phantom-voxel-mm 4 --size 96x80 --out ${_out}/cli-sample-phantom.png && \
$<TARGET_FILE:ves_cli_image_check> ${_out}/cli-sample-phantom.png 96 80")
ves_cli_test(NAME cli.sample_abdomen_ct_renders LABELS gpu SKIP_RETURN_CODE 77 COMMAND sh -c "\
if [ '${VES_HAVE_SAMPLE_DATA}' != ON ]; then echo 'SKIPPED: this build has no abdominal CT sample (VES_SAMPLE_DATA_DIR)'; exit 77; fi; \
$<TARGET_FILE:vesalius-render> --sample abdomen-ct --size 160x160 --out ${_out}/cli-sample-ct.png && \
$<TARGET_FILE:ves_cli_colour_check> ${_out}/cli-sample-ct.png 160 160 '#86401f'")
ves_cli_test(NAME cli.sample_not_installed_is_named ENVIRONMENT "VES_SAMPLES_DIR=${_out}/no-samples"
             COMMAND ${_expect_failure}
                     "the sample 'abdomen-ct', Abdominal CT (TotalSegmentator), is not installed; looked in:
  ${_out}/no-samples/abdomen-ct (no ct.nii.gz, labels.nii.gz, classes.tsv)
Install the vesalius package"
                     $<TARGET_FILE:vesalius-render> --sample abdomen-ct --out ${_out}/cli-no-sample.png)
ves_cli_test(NAME cli.sample_unknown_is_refused
             COMMAND ${_expect_failure} "unknown sample 'knee': the samples are abdomen-ct, phantom"
                     $<TARGET_FILE:vesalius-render> --sample knee)
ves_cli_test(NAME cli.sample_with_ct_is_refused
             COMMAND ${_expect_failure} "give one of --sample, --phantom and --ct"
                     $<TARGET_FILE:vesalius-render> --sample phantom --ct ${_out}/ct.nii)
ves_cli_test(NAME cli.app_sample_not_installed_is_named ENVIRONMENT "VES_SAMPLES_DIR=${_out}/no-samples" "DISPLAY="
             "QT_QPA_PLATFORM=xcb"
             COMMAND ${_expect_failure} "vesalius: the sample 'abdomen-ct', Abdominal CT (TotalSegmentator), is not installed"
                     $<TARGET_FILE:vesalius> --sample abdomen-ct)
ves_cli_test(NAME cli.app_sample_unknown_is_refused ENVIRONMENT "DISPLAY=" "QT_QPA_PLATFORM=xcb"
             COMMAND ${_expect_failure} "vesalius: unknown sample 'knee': the samples are abdomen-ct, phantom"
                     $<TARGET_FILE:vesalius> --sample knee)

# Not in the sanitizer build: the window runs outside a test harness there (see the installed
# package's test below).
if(NOT VES_SANITIZE)
  ves_cli_test(NAME cli.app_session_reaches_the_window LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 600
               COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app-session.sh $<TARGET_FILE:vesalius> ${_out}/app-session
               PASS_REGULAR_EXPRESSION "app-session: ok")
endif()

# The man pages (cmake/ManPages.cmake) render with groff and man without a warning, and say what
# --help says.
ves_cli_test(NAME cli.man_pages_render SKIP_RETURN_CODE 77
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/man-pages.sh ${CMAKE_BINARY_DIR}/man)

# The install rules (cmake/Packaging.cmake) give a tree that runs without the source or build
# tree: installed into a scratch prefix under the build folder, run from /.
ves_cli_test(NAME cli.installed_tree_runs LABELS gpu TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed-tree.sh ${CMAKE_BINARY_DIR} ${_out}/installed-tree
                     ${PROJECT_VERSION})
# The desktop entry, the AppStream metainfo (as configured) and the MIME package pass their validators.
ves_cli_test(NAME cli.desktop_files_validate
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/desktop-files.sh ${CMAKE_SOURCE_DIR}/packaging/${VES_APP_ID}.desktop
                     ${CMAKE_BINARY_DIR}/packaging/${VES_APP_ID}.metainfo.xml
                     ${CMAKE_SOURCE_DIR}/packaging/${VES_APP_ID}.mime.xml ${_out}/desktop-files)
# The metainfo's releases are CHANGELOG.md's, its screenshots images of the repository.
ves_cli_test(NAME cli.metainfo_follows_the_changelog
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/metainfo-sources.sh ${CMAKE_BINARY_DIR}/packaging/${VES_APP_ID}.metainfo.xml
                     ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR} ${VES_HOMEPAGE} ${PROJECT_VERSION})
# scripts/run-tests.sh runs a test again only when LeakSanitizer's tracer crashed at its exit:
# the script that decides so, shown ctest logs with that crash and with real failures.
ves_cli_test(NAME cli.lsan_tracer_crashes_are_told_apart
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lsan-tracer-crashes.sh ${CMAKE_SOURCE_DIR}/scripts/lsan-tracer-crashes.py
                     ${_out}/lsan-tracer-crashes)
# The Debian package, packed by CPack from this build (make package packs a Release build the same
# way), holds the runtime files and the dependencies dpkg-shlibdeps finds (scripts/check-package.sh).
set(_deb ${_out}/package/vesalius_${PROJECT_VERSION}_amd64.deb)
ves_cli_test(NAME cli.package_holds_the_runtime_files TIMEOUT 300 COMMAND sh -c "\
rm -rf ${_out}/package && cpack --config ${CMAKE_BINARY_DIR}/CPackConfig.cmake -G DEB -B ${_out}/package >/dev/null && \
${CMAKE_SOURCE_DIR}/scripts/check-package.sh ${_deb}")
# That package installed as a user has it (tests/cli/installed-package.sh): it reuses the .deb of
# the test above (a fixture), packed from this build's tree rather than a Release build of its own,
# which would take the suite longer than CI gives it. Not in the sanitizer build: its programs
# start the window outside a test harness, where LeakSanitizer would judge Qt's and Mesa's exit,
# and the strict build checks the same packed files.
if(NOT VES_SANITIZE)
  set_tests_properties(cli.package_holds_the_runtime_files PROPERTIES FIXTURES_SETUP vesalius_deb)
  ves_cli_test(NAME cli.installed_package_shows_the_samples LABELS gpu TIMEOUT 600
               COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed-package.sh ${_deb} ${_out}/installed-package
                       ${PROJECT_VERSION} "${VES_HAVE_SAMPLE_DATA}" $<TARGET_FILE:ves_cli_colour_check>)
  # It starts the window on the suite's X display when there is one.
  set_tests_properties(cli.installed_package_shows_the_samples PROPERTIES FIXTURES_REQUIRED vesalius_deb
                       RESOURCE_LOCK x_display)
endif()
