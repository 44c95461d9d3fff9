# Included after find_package(xsimd), by the build and by the installed
# quadtuneConfig.cmake alike.
#
# Debian's xsimd 8.1 (libxsimd-dev) exports its `xsimd` target with
# INTERFACE_LINK_LIBRARIES "xtl" but never looks for xtl, which it needs only
# for xtl::xcomplex batches (XSIMD_ENABLE_XTL_COMPLEX, which quadtune never
# defines). With no target of that name, CMake passes -lxtl to the linker and
# every link that reaches xsimd fails. Where xtl is installed its own target
# is used; otherwise an empty stand-in keeps the name from becoming -lxtl.
if(TARGET xsimd AND NOT TARGET xtl)
  find_package(xtl CONFIG QUIET)
  if(NOT TARGET xtl)
    add_library(xtl INTERFACE IMPORTED)
  endif()
endif()
