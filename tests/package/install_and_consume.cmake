# cmake -P script behind the package.install_and_consume test
# (tests/package/CMakeLists.txt passes the -D variables). Steps, each
# failing the test with a message:
#
#  1. `cmake --install` the build tree into WORK_DIR/prefix (emptied first,
#     so a header or file that is no longer installed cannot linger).
#  2. The exported targets name no MPI and no OpenSSL (they live in the CLI).
#  3. Configure examples/cpp against the prefix alone (CMAKE_PREFIX_PATH),
#     with the build's compiler, generator and build type, and build it.
#  4. The consumer's compile lines: the prefix's headers (P/include alone:
#     the example writes <quadtune/...>) and Eigen's, and no other include
#     directory: not the source tree's, not a private dependency's (Ipopt's /usr/include/coin, MPI's, or NLopt's, SUNDIALS's
#     and yaml-cpp's wherever they live); and the libraries' -ffp-contract=off
#     and (NATIVE) -march=native.
#  5. custom_problem (a Problem of the example's own, quadtune::optim only)
#     reaches the known minimum x* = (1.5, -0.5), f = 0.
#  6. tune_config (quadtune::jobs, jobs::RunTuning) on
#     configs/roac_setpoint.yaml with a short horizon and budget prints a
#     finite J no worse than the config's own gains, equal bit for bit to
#     the installed `quadtune tune` on the same config and overrides.
#  7. (PYTHON set) the installed Python package imports from the prefix's
#     PYTHON_INSTALL_DIR, not the build tree, and its CostFunction gives the
#     installed CLI's best J of step 6 bit for bit.
cmake_minimum_required(VERSION 3.25)

foreach(var QUADTUNE_BUILD_DIR QUADTUNE_SOURCE_DIR WORK_DIR CXX_COMPILER GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install_and_consume.cmake: -D${var}=... is required")
  endif()
endforeach()
if("${BUILD_TYPE}" STREQUAL "")
  set(BUILD_TYPE Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/example)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# Runs a command; on failure prints its output and fails the test.
function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# 1. Install.
run_step("cmake --install" ${CMAKE_COMMAND} --install ${QUADTUNE_BUILD_DIR} --prefix ${prefix})
foreach(file bin/quadtune lib/cmake/quadtune/quadtuneConfig.cmake
             lib/cmake/quadtune/quadtuneConfigVersion.cmake
             lib/cmake/quadtune/quadtuneTargets.cmake include/quadtune/core/vehicle.h
             include/quadtune/optim/minimize.h include/quadtune/problems/tuning_problem.h
             include/quadtune/config/run_config.h include/quadtune/jobs/tune.h
             include/quadtune/jobs/tuning_setup.h)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install has no ${file} (under ${prefix})")
  endif()
endforeach()
# Internal headers stay out (cmake/quadtunePackage.cmake).
foreach(file include/quadtune/config/internal include/quadtune/config/internal/validate_at.h
             include/quadtune/config/validate_at.h)
  if(EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install has the internal header ${file}")
  endif()
endforeach()

# 2. No MPI or OpenSSL in the exported targets.
file(GLOB targets_files ${prefix}/lib/cmake/quadtune/quadtuneTargets*.cmake)
foreach(file ${targets_files})
  file(READ ${file} text)
  string(TOLOWER "${text}" text)
  # MPI::MPI_CXX, libmpi, OpenSSL::Crypto, libcrypto (not "mpi" alone: "compile").
  if(text MATCHES "(mpi::|libmpi|openmpi|mpi_cxx|openssl|crypto)")
    message(FATAL_ERROR "${file} mentions '${CMAKE_MATCH_1}': the CLI's dependencies leaked "
                        "into the package")
  endif()
endforeach()

# 3. Configure and build the example against the prefix.
set(configure_args -S ${QUADTUNE_SOURCE_DIR}/examples/cpp -B ${consumer} -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    "-DCMAKE_PREFIX_PATH=${prefix};${PREFIX_PATH}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
if(NOT "${CXX_COMPILER_LAUNCHER}" STREQUAL "")
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
endif()
run_step("configuring examples/cpp" ${CMAKE_COMMAND} ${configure_args})
file(STRINGS ${consumer}/CMakeCache.txt found REGEX "^quadtune_DIR:")
if(NOT found STREQUAL "quadtune_DIR:PATH=${prefix}/lib/cmake/quadtune")
  message(FATAL_ERROR "examples/cpp found quadtune elsewhere than the test's prefix: ${found}")
endif()
run_step("building examples/cpp" ${CMAKE_COMMAND} --build ${consumer})

# 4. The compile lines.
file(READ ${consumer}/compile_commands.json commands)
string(JSON count LENGTH "${commands}")
if(count LESS 2)
  message(FATAL_ERROR "compile_commands.json lists ${count} file(s), expected the example's 2")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON line GET "${commands}" ${i} command)
  string(REGEX MATCHALL "(-I|-isystem )[^ ]+" includes "${line}")
  foreach(include ${includes})
    string(REGEX REPLACE "^(-I|-isystem )" "" dir "${include}")
    if(NOT dir STREQUAL "${prefix}/include" AND NOT dir MATCHES "/eigen3$")
      message(FATAL_ERROR "the consumer's compile line has ${include}, neither the prefix's "
                          "headers nor Eigen's:\n${line}")
    endif()
  endforeach()
  string(FIND "${line}" "${prefix}/include" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer compiles without the prefix's headers:\n${line}")
  endif()
  if(NOT line MATCHES "-ffp-contract=off")
    message(FATAL_ERROR "the consumer compiles without the libraries' -ffp-contract=off:\n${line}")
  endif()
  if(NATIVE AND NOT line MATCHES "-march=native")
    message(FATAL_ERROR "the consumer compiles without the libraries' -march=native:\n${line}")
  endif()
endforeach()

# 5. The custom problem reaches its known minimum.
run_step("custom_problem" ${consumer}/custom_problem)
if(NOT step_output MATCHES "minimum: x = \\[([^,]+), ([^]]+)\\] f = ([^ ]+)")
  message(FATAL_ERROR "custom_problem printed no minimum:\n${step_output}")
endif()
set(x0 ${CMAKE_MATCH_1})
set(x1 ${CMAKE_MATCH_2})
set(f ${CMAKE_MATCH_3})
# if(... LESS/GREATER ...) compares as doubles.
if(NOT (x0 GREATER 1.4999 AND x0 LESS 1.5001 AND x1 GREATER -0.5001 AND x1 LESS -0.4999
        AND f GREATER_EQUAL 0 AND f LESS 1e-10))
  message(FATAL_ERROR "custom_problem missed x* = (1.5, -0.5), f = 0:\n${step_output}")
endif()

# 6. The config tuning, against the installed CLI.
set(config ${QUADTUNE_SOURCE_DIR}/configs/roac_setpoint.yaml)
set(overrides simulation.horizon=3 tuning.max_evaluations=60 tuning.pso.swarm_size=12
              tuning.threads=2)
run_step("tune_config" ${consumer}/tune_config ${config} ${overrides})
set(tune_output "${step_output}")
if(NOT tune_output MATCHES "initial J = ([^\n]+)\nbest J = ([^\n]+)")
  message(FATAL_ERROR "tune_config printed no J:\n${tune_output}")
endif()
set(initial_j ${CMAKE_MATCH_1})
set(best_j ${CMAKE_MATCH_2})
# A finite number (nan compares false, inf is not below 1e300), and the
# swarm, which starts from the config's gains, can only improve on them.
if(NOT (best_j GREATER 0 AND best_j LESS 1e300 AND NOT best_j GREATER initial_j))
  message(FATAL_ERROR "tune_config: best J ${best_j} is not finite or is worse than the "
                      "initial ${initial_j}:\n${tune_output}")
endif()
set(cli_args)
foreach(o ${overrides})
  list(APPEND cli_args --set ${o})
endforeach()
run_step("quadtune tune" ${prefix}/bin/quadtune tune ${config} ${cli_args} --quiet
         --out ${WORK_DIR}/cli_tune)
file(READ ${WORK_DIR}/cli_tune/result.json result)
string(JSON cli_best_j GET "${result}" best J)
string(JSON cli_initial_j GET "${result}" initial J)
# EQUAL compares the two decimal texts as doubles: both print 17 significant
# digits or the shortest round trip, so this is equality bit for bit.
if(NOT (best_j EQUAL cli_best_j AND initial_j EQUAL cli_initial_j))
  message(FATAL_ERROR "tune_config and `quadtune tune` differ: J ${initial_j} -> ${best_j} "
                      "against ${cli_initial_j} -> ${cli_best_j}")
endif()
message(STATUS "package: installed to ${prefix}; custom_problem f = ${f} at (${x0}, ${x1}); "
               "tune_config J ${initial_j} -> ${best_j}, equal to quadtune tune")

# 7. The Python package, as installed.
if(NOT "${PYTHON}" STREQUAL "")
  set(site ${prefix}/${PYTHON_INSTALL_DIR})
  set(script "import json, sys, quadtune\n\
assert quadtune.__file__.startswith(sys.argv[1]), quadtune.__file__\n\
r = json.load(open(sys.argv[2]))\n\
cost = quadtune.CostFunction(quadtune.load_config(sys.argv[3], dict(o.split('=', 1) for o in sys.argv[4:])))\n\
x = [[r['best']['gains'][n] for n in cost.names]]\n\
assert cost(x)[0] == r['best']['J'], (cost(x)[0], r['best']['J'])\n\
print('python: ok', quadtune.__file__)\n")
  run_step("the installed Python package" ${CMAKE_COMMAND} -E env PYTHONPATH=${site}
           ${PYTHON} -c "${script}" ${site} ${WORK_DIR}/cli_tune/result.json ${config} ${overrides})
  message(STATUS "package: ${step_output}")
endif()
