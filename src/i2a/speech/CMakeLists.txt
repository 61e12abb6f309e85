# PocketSphinx (offline recognition) and libsoxr (resampling) through pkg-config; the model
# folder comes from pocketsphinx.pc so that another install location is found too
pkg_check_modules(POCKETSPHINX REQUIRED IMPORTED_TARGET pocketsphinx sphinxbase)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_get_variable(POCKETSPHINX_MODELDIR pocketsphinx modeldir)
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which no package installs (its headers
# are under /usr/include/x86_64-linux-gnu/sphinxbase); CMake refuses a target naming a missing
# folder, so only the folders that exist are kept
get_target_property(ps_includes PkgConfig::POCKETSPHINX INTERFACE_INCLUDE_DIRECTORIES)
set(ps_existing "")
foreach(dir ${ps_includes})
  if(EXISTS ${dir})
    list(APPEND ps_existing ${dir})
  endif()
endforeach()
set_target_properties(PkgConfig::POCKETSPHINX PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                      "${ps_existing}")
i2a_module(speech DEPS i2a_core PkgConfig::POCKETSPHINX PkgConfig::SOXR)
target_compile_definitions(i2a_speech PRIVATE
                           I2A_POCKETSPHINX_MODELDIR="${POCKETSPHINX_MODELDIR}")
