# Install rules. The installed layout, under one prefix:
#   bin/vesalius, bin/vesalius-render     the programs
#   libexec/vesalius/vesalius-probe       the loader they start (found by findProbe relative to
#                                         bin/: keep the two folders as they are)
#   share/applications, share/icons/hicolor, share/metainfo, share/mime/packages
# Shaders and the anatomy files are compiled into the programs; fonts come from fontconfig. So
# the installed tree needs nothing from the source or build tree.

# Where the metainfo's homepage and screenshots point.
set(VES_HOMEPAGE "https://vesalius.example.org" CACHE STRING "Project homepage (AppStream metainfo, package)")
# The date of the release named by project()'s version (the metainfo's <release>).
set(VES_RELEASE_DATE "2026-12-17")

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
