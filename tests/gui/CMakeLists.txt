# GUI tests: QTest driving the real window; run under xvfb-run (xcb platform, GL on llvmpipe).
set(CMAKE_AUTOMOC ON)
add_executable(ves_gui_tests MainWindowTest.cpp)
target_link_libraries(ves_gui_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.main_window COMMAND ves_gui_tests -platform xcb)
set_tests_properties(gui.main_window PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
# The same tests at a device pixel ratio of 2: picking and labels in device pixels.
add_test(NAME gui.main_window_hidpi COMMAND ves_gui_tests -platform xcb)
set_tests_properties(gui.main_window_hidpi PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2")

# The application's workflows: tree actions, lens, views, opening, sessions, export, language.
add_executable(ves_gui_workflow_tests AppWorkflowTest.cpp)
target_link_libraries(ves_gui_workflow_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.app_workflow COMMAND ves_gui_workflow_tests -platform xcb)
set_tests_properties(gui.app_workflow PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# The render-settings panel on its own: plain widgets, no GL.
add_executable(ves_gui_settings_tests RenderSettingsPanelTest.cpp)
target_link_libraries(ves_gui_settings_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.render_settings_panel COMMAND ves_gui_settings_tests -platform xcb)
set_tests_properties(gui.render_settings_panel PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# The quiz panel alone (I9): plain widgets on the phantom's scene, no GL.
add_executable(ves_gui_quiz_tests QuizPanelTest.cpp)
target_link_libraries(ves_gui_quiz_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.quiz_panel COMMAND ves_gui_quiz_tests -platform xcb)
set_tests_properties(gui.quiz_panel PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# The hostile-input catalogue opened in the window: messages shown, the scene kept.
add_executable(ves_gui_hostile_tests HostileInputWindowTest.cpp)
target_link_libraries(ves_gui_hostile_tests PRIVATE ves_app ves_hostile Qt6::Test ves_warnings)
add_test(NAME gui.hostile_inputs COMMAND ves_gui_hostile_tests -platform xcb)
set_tests_properties(gui.hostile_inputs PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb" TIMEOUT 900)

# The window on a context below OpenGL 4.5 (issue 7: a context without what we need is named).
add_executable(ves_gui_gl_fault_tests GlFaultWindowTest.cpp)
target_link_libraries(ves_gui_gl_fault_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.gl_below_4_5 COMMAND ves_gui_gl_fault_tests -platform xcb)
set_tests_properties(gui.gl_below_4_5 PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb;MESA_GL_VERSION_OVERRIDE=3.3")

# Issue 12 items 5 and 6: remembered settings, presets, sessions across data sets, quiz, search,
# language, the Open dialog, absent structures, system highlight.
add_executable(ves_gui_papercut_tests PapercutsWindowTest.cpp)
target_link_libraries(ves_gui_papercut_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.papercuts COMMAND ves_gui_papercut_tests -platform xcb)
set_tests_properties(gui.papercuts PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
# Issue 12 item 3: progressive full frames and budgeted drags.
add_executable(ves_gui_responsive_tests ResponsiveWindowTest.cpp)
target_link_libraries(ves_gui_responsive_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.responsive_window COMMAND ves_gui_responsive_tests -platform xcb)
set_tests_properties(gui.responsive_window PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# Issue 12: the lens at the default settings, selection framing and quiz highlights in the window.
add_executable(ves_gui_lens_selection_tests LensSelectionWindowTest.cpp)
target_link_libraries(ves_gui_lens_selection_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.lens_and_selection COMMAND ves_gui_lens_selection_tests -platform xcb)
set_tests_properties(gui.lens_and_selection PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb" TIMEOUT 600)

# One X display is shared by all GUI tests: run them one at a time, so that no test's window
# takes the keyboard focus or activation from another's.
set_tests_properties(gui.main_window gui.main_window_hidpi gui.app_workflow gui.render_settings_panel gui.quiz_panel
                     gui.hostile_inputs gui.gl_below_4_5 gui.papercuts gui.lens_and_selection gui.responsive_window PROPERTIES RESOURCE_LOCK x_display)

# The interaction benchmark runs (its figures are docs/BENCHMARKS.md's, not asserted here).
add_test(NAME gui.bench_interaction_runs COMMAND vesalius-bench --interaction --seconds 1)
set_tests_properties(gui.bench_interaction_runs PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                     RESOURCE_LOCK x_display
                     PASS_REGULAR_EXPRESSION "event_latency_p99_ms: [0-9.]+\ndrag_ms_per_frame_median: [0-9.]+")

# Issue 12 item 6, labels: every displayed layout keeps its guarantees while orbiting (checked by
# the test's own arithmetic), selection changes keep the boxes, the bottom view uses both sides,
# the lens ring lies beneath the labels.
add_executable(ves_gui_labels_tests LabelsWindowTest.cpp)
target_link_libraries(ves_gui_labels_tests PRIVATE ves_app Qt6::Test ves_warnings)
add_test(NAME gui.labels COMMAND ves_gui_labels_tests -platform xcb)
set_tests_properties(gui.labels PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb" TIMEOUT 600 RESOURCE_LOCK x_display)

# pydicom's DICOM test files opened in the window (issue 15; tests/corpus/pydicom-dicom.tsv).
add_executable(ves_gui_dicom_corpus_tests DicomCorpusWindowTest.cpp)
target_link_libraries(ves_gui_dicom_corpus_tests PRIVATE ves_app Qt6::Test ves_warnings)
target_compile_definitions(ves_gui_dicom_corpus_tests PRIVATE VES_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests" VES_PYDICOM_TEST_FILES="${VES_PYDICOM_TEST_FILES}")
add_test(NAME gui.pydicom_dicom_corpus COMMAND ves_gui_dicom_corpus_tests -platform xcb)
set_tests_properties(gui.pydicom_dicom_corpus PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb" TIMEOUT 900)
