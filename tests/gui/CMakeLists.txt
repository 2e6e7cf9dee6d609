# GUI tests: QTest driving the real window; run under xvfb-run (xcb platform, GL on llvmpipe).
set(CMAKE_AUTOMOC ON)

# ves_gui_test_program(<target> <source> [<library>...]): a QTest program on the application.
function(ves_gui_test_program target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ves_app ${ARGN} Qt6::Test ves_warnings)
endfunction()

# ves_gui_test(NAME <name> COMMAND <command> [<arg>...] [ENVIRONMENT <variable>=<value>...]
#              [PASS_REGULAR_EXPRESSION <regex>] [TIMEOUT <seconds>])
# One GUI case: labelled gui, on the xcb platform. One X display is shared by all GUI tests: each
# holds it, so they run one at a time and no test's window takes the keyboard focus or activation
# from another's.
function(ves_gui_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;PASS_REGULAR_EXPRESSION;TIMEOUT" "COMMAND;ENVIRONMENT")
  if(NOT arg_NAME OR NOT arg_COMMAND OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ves_gui_test(NAME <name> COMMAND <command>...): got '${ARGV}'")
  endif()
  add_test(NAME ${arg_NAME} COMMAND ${arg_COMMAND})
  set(environment QT_QPA_PLATFORM=xcb ${arg_ENVIRONMENT})
  # One property a call, each value quoted: the list of variables stays one value.
  set_tests_properties(${arg_NAME} PROPERTIES LABELS gui RESOURCE_LOCK x_display)
  set_tests_properties(${arg_NAME} PROPERTIES ENVIRONMENT "${environment}")
  foreach(property PASS_REGULAR_EXPRESSION TIMEOUT)
    if(NOT "${arg_${property}}" STREQUAL "")
      set_tests_properties(${arg_NAME} PROPERTIES ${property} "${arg_${property}}")
    endif()
  endforeach()
endfunction()

ves_gui_test_program(ves_gui_tests MainWindowGuiTest.cpp)
ves_gui_test(NAME gui.main_window COMMAND ves_gui_tests -platform xcb)
# The same tests at a device pixel ratio of 2: picking and labels in device pixels.
ves_gui_test(NAME gui.main_window_hidpi COMMAND ves_gui_tests -platform xcb ENVIRONMENT QT_SCALE_FACTOR=2)

# The application's workflows: tree actions, lens, views, opening, sessions, export, language.
ves_gui_test_program(ves_gui_workflow_tests AppWorkflowGuiTest.cpp)
ves_gui_test(NAME gui.app_workflow COMMAND ves_gui_workflow_tests -platform xcb)

# The render-settings panel on its own: plain widgets, no GL.
ves_gui_test_program(ves_gui_settings_tests RenderSettingsPanelGuiTest.cpp)
ves_gui_test(NAME gui.render_settings_panel COMMAND ves_gui_settings_tests -platform xcb)

# The quiz panel alone (I9): plain widgets on the phantom's scene, no GL.
ves_gui_test_program(ves_gui_quiz_tests QuizPanelGuiTest.cpp)
ves_gui_test(NAME gui.quiz_panel COMMAND ves_gui_quiz_tests -platform xcb)

# The hostile-input catalogue opened in the window: messages shown, the scene kept.
ves_gui_test_program(ves_gui_hostile_tests HostileInputWindowGuiTest.cpp ves_hostile)
ves_gui_test(NAME gui.hostile_inputs COMMAND ves_gui_hostile_tests -platform xcb TIMEOUT 900)

# The window on a context below OpenGL 4.5 (a context without what we need is named).
ves_gui_test_program(ves_gui_gl_fault_tests GlFaultWindowGuiTest.cpp)
ves_gui_test(NAME gui.gl_below_4_5 COMMAND ves_gui_gl_fault_tests -platform xcb
             ENVIRONMENT MESA_GL_VERSION_OVERRIDE=3.3)

# Remembered settings, presets, sessions across data sets, quiz, search,
# language, the Open dialog, absent structures, system highlight.
ves_gui_test_program(ves_gui_papercut_tests PapercutsWindowGuiTest.cpp)
ves_gui_test(NAME gui.papercuts COMMAND ves_gui_papercut_tests -platform xcb)
# Progressive full frames and budgeted drags.
ves_gui_test_program(ves_gui_responsive_tests ResponsiveWindowGuiTest.cpp)
ves_gui_test(NAME gui.responsive_window COMMAND ves_gui_responsive_tests -platform xcb)

# The lens at the default settings, selection framing and quiz highlights in the window.
ves_gui_test_program(ves_gui_lens_selection_tests LensSelectionWindowGuiTest.cpp)
ves_gui_test(NAME gui.lens_and_selection COMMAND ves_gui_lens_selection_tests -platform xcb TIMEOUT 600)

# The Cuts panel: cutting, the cap's CT grey, the label face, the crop sliders, sessions.
ves_gui_test_program(ves_gui_cut_panel_tests CutPanelGuiTest.cpp)
ves_gui_test(NAME gui.cut_panel COMMAND ves_gui_cut_panel_tests -platform xcb)

# The interaction benchmark runs (its figures are docs/BENCHMARKS.md's, not asserted here).
ves_gui_test(NAME gui.bench_interaction_runs COMMAND vesalius-bench --interaction --seconds 1
             PASS_REGULAR_EXPRESSION "event_latency_p99_ms: [0-9.]+\ndrag_ms_per_frame_median: [0-9.]+")

# Labels: every displayed layout keeps its guarantees while orbiting (checked by
# the test's own arithmetic), selection changes keep the boxes, the bottom view uses both sides,
# the lens ring lies beneath the labels.
ves_gui_test_program(ves_gui_labels_tests LabelsWindowGuiTest.cpp)
ves_gui_test(NAME gui.labels COMMAND ves_gui_labels_tests -platform xcb TIMEOUT 600)

# pydicom's DICOM test files opened in the window (tests/corpus/pydicom-dicom.tsv).
ves_gui_test_program(ves_gui_dicom_corpus_tests DicomCorpusGuiTest.cpp)
target_compile_definitions(ves_gui_dicom_corpus_tests PRIVATE VES_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests" VES_PYDICOM_TEST_FILES="${VES_PYDICOM_TEST_FILES}")
ves_gui_test(NAME gui.pydicom_dicom_corpus COMMAND ves_gui_dicom_corpus_tests -platform xcb TIMEOUT 900)

# nibabel's NIfTI test files opened in the window (tests/corpus/nibabel-nifti.tsv).
ves_gui_test_program(ves_gui_nifti_corpus_tests NiftiCorpusGuiTest.cpp)
target_compile_definitions(ves_gui_nifti_corpus_tests PRIVATE VES_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests" VES_NIBABEL_TEST_FILES="${VES_NIBABEL_TEST_FILES}")
ves_gui_test(NAME gui.nibabel_nifti_corpus COMMAND ves_gui_nifti_corpus_tests -platform xcb TIMEOUT 600)

# The slice views: layouts, click-to-select and crosshair, stepping, window/level, 3D planes,
# sessions, export, and the orientation on the real CT (skipped without it).
ves_gui_test_program(ves_gui_slice_views_tests SliceViewsWindowGuiTest.cpp)
target_compile_definitions(ves_gui_slice_views_tests PRIVATE VES_TEST_DATA_DIR="${VES_TEST_DATA_DIR}")
ves_gui_test(NAME gui.slice_views COMMAND ves_gui_slice_views_tests -platform xcb TIMEOUT 600)
# Help > About Vesalius (version, data and library licences) and File > Open sample (greyed with
# the reason when not installed; the real abdominal CT opened when the build has it).
ves_gui_test_program(ves_gui_about_samples_tests AboutAndSamplesGuiTest.cpp)
target_compile_definitions(ves_gui_about_samples_tests PRIVATE VES_BUILD_HAS_SAMPLE=$<BOOL:${VES_HAVE_SAMPLE_DATA}>)
ves_gui_test(NAME gui.about_and_samples COMMAND ves_gui_about_samples_tests -platform xcb TIMEOUT 300)
# Lessons: a built-in lesson played step by step with its question, links, and a lesson written in
# the window, saved, opened and kept in a session.
ves_gui_test_program(ves_gui_lessons_tests LessonsWindowGuiTest.cpp)
ves_gui_test(NAME gui.lessons COMMAND ves_gui_lessons_tests -platform xcb TIMEOUT 600)
# Pins: placed with Shift + click, noted, labelled in the layout, hidden from behind, in sessions
# and exported images, removed.
ves_gui_test_program(ves_gui_pins_tests PinsWindowGuiTest.cpp)
ves_gui_test(NAME gui.pins COMMAND ves_gui_pins_tests -platform xcb TIMEOUT 600)
# The interface in Swedish and German: every text translatable, nothing cut off, the language
# switched without losing the scene.
ves_gui_test_program(ves_gui_translations_tests TranslationsWindowGuiTest.cpp)
ves_gui_test(NAME gui.translations COMMAND ves_gui_translations_tests -platform xcb TIMEOUT 600)
