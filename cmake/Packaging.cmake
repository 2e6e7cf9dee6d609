# Install rules and the Debian package (CPack DEB). The installed layout, under one prefix:
#   bin/vesalius, bin/vesalius-render     the programs
#   libexec/vesalius/vesalius-probe       the loader they start (found by findProbe relative to
#                                         bin/: keep the two folders as they are)
#   share/applications, share/icons/hicolor, share/metainfo, share/mime/packages
#   share/vesalius/samples/abdomen-ct     the abdominal CT sample, when the build has it
#                                         (cmake/Samples.cmake; found relative to bin/ too)
#   share/man/man1                        vesalius.1.gz, vesalius-render.1.gz (cmake/ManPages.cmake)
#   share/doc/vesalius                    copyright (Debian's machine-readable format), changelog.gz
#                                         (Debian's format) and CHANGELOG.md.gz, as Debian policy wants them
#   share/lintian/overrides/vesalius      what lintian flags on purpose, each with its reason
# Shaders and the anatomy files are compiled into the programs; fonts come from fontconfig. So
# the installed tree needs nothing from the source or build tree.
include(${CMAKE_CURRENT_LIST_DIR}/Samples.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/ManPages.cmake)

# Where the metainfo's homepage and screenshots point.
set(VES_HOMEPAGE "https://vesalius.example.org" CACHE STRING "Project homepage (AppStream metainfo, package)")
# The metainfo's <releases> and the date of project()'s version, from CHANGELOG.md.
include(${CMAKE_CURRENT_LIST_DIR}/Releases.cmake)
set(VES_PACKAGE_MAINTAINER "Vesalius maintainers <maintainers@vesalius.example.org>"
    CACHE STRING "Maintainer field of the Debian package")

set(_packaging ${CMAKE_SOURCE_DIR}/packaging)
set(VES_APP_ID org.vesalius.Vesalius)
configure_file(${_packaging}/${VES_APP_ID}.metainfo.xml.in ${CMAKE_BINARY_DIR}/packaging/${VES_APP_ID}.metainfo.xml
               @ONLY)

install(TARGETS vesalius vesalius-render RUNTIME DESTINATION bin)
install(TARGETS vesalius-probe RUNTIME DESTINATION libexec/vesalius)
install(FILES ${_packaging}/${VES_APP_ID}.desktop DESTINATION share/applications)
install(FILES ${CMAKE_BINARY_DIR}/packaging/${VES_APP_ID}.metainfo.xml DESTINATION share/metainfo)
install(FILES ${_packaging}/${VES_APP_ID}.mime.xml DESTINATION share/mime/packages RENAME ${VES_APP_ID}.xml)
install(FILES ${_packaging}/icons/${VES_APP_ID}.svg DESTINATION share/icons/hicolor/scalable/apps)
foreach(size 48 128 256)
  install(FILES ${_packaging}/icons/${size}x${size}/${VES_APP_ID}.png DESTINATION share/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${_packaging}/copyright DESTINATION share/doc/vesalius)
install(FILES ${_packaging}/vesalius.lintian-overrides DESTINATION share/lintian/overrides RENAME vesalius)
# The Debian changelog (changelog.gz, in Debian's format, one entry per release of CHANGELOG.md)
# and CHANGELOG.md itself beside it (CHANGELOG.md.gz), both gzip -9n: no name and no time stamp in
# the header, so the package is reproducible.
set(_debian_changelog "")
foreach(release IN LISTS VES_RELEASES)
  string(REPLACE "=" ";" release "${release}")
  list(GET release 0 _version)
  list(GET release 1 _date)
  execute_process(COMMAND date -u -R -d "${_date} 00:00:00" OUTPUT_VARIABLE _rfc2822_date OUTPUT_STRIP_TRAILING_WHITESPACE
                  COMMAND_ERROR_IS_FATAL ANY)
  string(APPEND _debian_changelog "vesalius (${_version}) unstable; urgency=medium\n\n"
         "  * Release ${_version}: the changes are listed in CHANGELOG.md.gz, in this\n    folder.\n\n"
         " -- ${VES_PACKAGE_MAINTAINER}  ${_rfc2822_date}\n\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/packaging/changelog "${_debian_changelog}")
set(_doc_files "")
foreach(pair "${CMAKE_BINARY_DIR}/packaging/changelog=changelog.gz" "${CMAKE_SOURCE_DIR}/CHANGELOG.md=CHANGELOG.md.gz")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 _source)
  list(GET pair 1 _name)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/packaging/${_name}
                     COMMAND sh -c "gzip -9n < \"$1\" > \"$2\"" sh ${_source} ${CMAKE_BINARY_DIR}/packaging/${_name}
                     DEPENDS ${_source}
                     COMMENT "${_name} for the package"
                     VERBATIM)
  list(APPEND _doc_files ${CMAKE_BINARY_DIR}/packaging/${_name})
endforeach()
add_custom_target(vesalius-changelog ALL DEPENDS ${_doc_files})
install(FILES ${_doc_files} DESTINATION share/doc/vesalius)

# `make package` (a Release build in build-release/): vesalius_<version>_amd64.deb.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vesalius)
set(CPACK_PACKAGE_VENDOR "The Vesalius developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "illustrative anatomy from segmented CT")
# Lines of at most 79 characters (dpkg shows them as they are; lintian's limit).
if(VES_HAVE_SAMPLE_DATA)
  set(_ships "data, and ships a real abdominal CT with 58 labelled structures and a torso\n\
phantom.")
else()
  set(_ships "data, and ships a torso phantom.")
endif()
set(CPACK_PACKAGE_DESCRIPTION
    "Vesalius shows a real, segmented human body rendered straight from CT data,\n\
for students of anatomy: a GPU ray caster with illustrative shading, an organ\n\
tree grouped by body system, labels with leader lines, a focus lens, lessons,\n\
sessions and a quiz. It opens NIfTI, NRRD, MetaImage, VTK image and DICOM\n\
${_ships} vesalius-render renders the same images without a window.")
set(CPACK_PACKAGE_CONTACT "${VES_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${VES_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${VES_HOMEPAGE}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # <name>_<version>-<release>_<arch>.deb, no release: vesalius_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not found by dpkg-shlibdeps: a font for the labels (fontconfig picks it) and the Mesa drivers
# behind libEGL/libGL (any other vendor's driver does as well).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core | fonts-freefont-ttf | fonts-liberation2")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_STRIP_FILES ON)
include(CPack)
