# Man pages for vesalius and vesalius-render, generated from their --help and --version by
# help2man (a Debian package; scripts/install-deps.sh installs it) each time the program is built,
# gzipped as Debian wants them (gzip -9n: no name, no time stamp) and installed to share/man/man1.
# cli.man_pages_render (tests/cli) renders them with groff and man, warnings being failures.
find_program(VES_HELP2MAN help2man)
set(VES_MAN_PAGES "")
if(NOT VES_HELP2MAN)
  message(WARNING "help2man not found: no man pages in this build or its package (scripts/install-deps.sh installs it)")
  return()
endif()

# ves_man_page(<target> <one-line description>)
function(ves_man_page target description)
  set(page ${CMAKE_BINARY_DIR}/man/${target}.1)
  # --version-string: both programs print "Vesalius X.Y.Z"; the page is named after the program.
  # The programs need no display for --help and --version; LeakSanitizer stays quiet in the
  # sanitize build (a leak report would become the page).
  add_custom_command(
    OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 VESALIUS_NO_HUGE_PAGES=1
            ${VES_HELP2MAN} --no-info --section=1 "--name=${description}"
            "--version-string=${target} ${PROJECT_VERSION}" --output=${page} $<TARGET_FILE:${target}>
    COMMAND gzip -9nf ${page}
    DEPENDS ${target}
    COMMENT "Man page ${target}.1.gz (help2man)"
    VERBATIM)
  add_custom_target(${target}-man ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION share/man/man1)
  set(VES_MAN_PAGES ${VES_MAN_PAGES} ${page}.gz PARENT_SCOPE)
endfunction()

ves_man_page(vesalius "illustrative anatomy from segmented CT")
ves_man_page(vesalius-render "render Vesalius images without a window")
