# The installable CMake package: `cmake --install build --prefix P`
# puts
#
#   P/lib/libquadtune_{core,optim,problems,config,jobs}.a    (lib: CMAKE_INSTALL_LIBDIR)
#   P/include/quadtune/{core,optim,problems,config,jobs}/*.h (the public ones)
#   P/lib/cmake/quadtune/quadtuneConfig.cmake, quadtuneConfigVersion.cmake,
#                        quadtuneTargets.cmake, quadtuneTargets-<config>.cmake,
#                        quadtuneXtlShim.cmake
#
# beside P/bin/quadtune (cli/CMakeLists.txt), and a consumer writes
#
#   find_package(quadtune 0.1 CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE quadtune::config)   # or ::core, ::optim, ::problems
#
# and includes the headers under the project's name, as the tree does:
# #include <quadtune/core/vehicle.h>, with P/include on its path
# (INSTALL_INTERFACE include). Only that folder is added, so no generic
# top-level name (core/, config/) reaches a consumer's include path.
#
# The libraries stay static, as in the build: one self-contained engine per
# executable, no RPATH or soname to manage, and nothing on a consumer's
# compile line that the public headers do not name (see quadtuneConfig.cmake.in
# for how their private dependencies reach the link line).
include(CMakePackageConfigHelpers)

set(QUADTUNE_PACKAGE_LIBRARIES quadtune_core quadtune_optim quadtune_problems quadtune_config
                                quadtune_jobs)
set(QUADTUNE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadtune)

# What an installed consumer must compile with, because it is part of the
# libraries' ABI and numbers: the instruction set decides the alignment Eigen
# gives its fixed-size members (AVX aligns a Vector4d to 32 bytes, SSE to
# 16) and the heap blocks it assumes aligned, and the lane widths of
# core/simd.h; no contraction into FMAs keeps the header templates a
# consumer instantiates (simulator, controllers, cost) rounding as they do
# in the libraries. Every library carries them, optim included, which knows
# no core: an optim-only consumer built without -march=native hands the
# library VectorXd storage that Eigen aligned for SSE, and crashes (seen
# with an AVX-512 build: tests/package catches it). The build
# tree sets them on every target already (the top-level add_compile_options),
# hence INSTALL_INTERFACE only.
foreach(library ${QUADTUNE_PACKAGE_LIBRARIES})
  target_compile_options(${library} INTERFACE $<INSTALL_INTERFACE:-ffp-contract=off>)
  if(QUADTUNE_NATIVE)
    # The consumer's "native" is the libraries' when it builds on the machine
    # that built them, the only one -march=native libraries are sure to run on.
    target_compile_options(${library} INTERFACE $<INSTALL_INTERFACE:-march=native>)
  endif()
  if(QUADTUNE_SANITIZE)
    # Sanitized libraries need the sanitizer runtimes on the consumer's link line.
    target_link_options(${library} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  endif()
endforeach()

install(TARGETS ${QUADTUNE_PACKAGE_LIBRARIES}
        EXPORT quadtuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The modules' headers are public but for a module's internal/ folder
# (config/internal/): helpers only its own sources include, one of which
# names yaml-cpp's node. No public header includes one, and none names a
# private dependency's type (docs/architecture.md).
foreach(module ${QUADTUNE_LIBRARY_MODULES})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadtune/${module}
          FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
endforeach()
install(EXPORT quadtuneTargets
        NAMESPACE quadtune::
        DESTINATION ${QUADTUNE_CMAKE_INSTALL_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/quadtuneConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/quadtuneConfig.cmake
                              INSTALL_DESTINATION ${QUADTUNE_CMAKE_INSTALL_DIR})
# A request for 0.1 is met by any installed 0.y, y >= 1, and never by a 1.x.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/quadtuneConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/quadtuneConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/quadtuneConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/quadtuneXtlShim.cmake
        DESTINATION ${QUADTUNE_CMAKE_INSTALL_DIR})
