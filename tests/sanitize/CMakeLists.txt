# The sanitizer build's dlclose shim (see KeepModulesLoaded.c), compiled by hand so that none of
# the sanitizer flags every other target gets reach it.
set(VES_KEEP_MODULES_LOADED ${CMAKE_BINARY_DIR}/lib/libves_keep_modules_loaded.so)
add_custom_command(OUTPUT ${VES_KEEP_MODULES_LOADED}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/lib
                   COMMAND ${CMAKE_C_COMPILER} -shared -fPIC -O2 -o ${VES_KEEP_MODULES_LOADED}
                           ${CMAKE_CURRENT_SOURCE_DIR}/KeepModulesLoaded.c
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/KeepModulesLoaded.c
                   COMMENT "Building the dlclose shim for LeakSanitizer")
add_custom_target(ves_keep_modules_loaded ALL DEPENDS ${VES_KEEP_MODULES_LOADED})
