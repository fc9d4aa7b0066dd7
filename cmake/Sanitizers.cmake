# Sanitizer builds, for the CI job scripts/test-sanitizers.sh (never the default build).
#
#   -DARCO_SANITIZE=address,undefined,float-cast-overflow
#
# Every target is compiled and linked with -fsanitize=<list>, and -fno-sanitize-recover=all makes
# the first report fatal, so a finding fails the test that caused it instead of scrolling past.
# float-cast-overflow is named on its own because GCC's "undefined" does not include it: a NaN or an
# out-of-range double converted to an integer is exactly what a corrupt file or option could cause.
#
# Such a build is compiled at -O1 with line tables only (-g1), including the engine layers whose own
# -O3 is rewritten once every target exists. UndefinedBehaviorSanitizer makes GCC's -O3 take minutes
# per Eigen-heavy file (the models); -O1 is what the sanitizers' documentation recommends, and it
# keeps the whole job within a few minutes. Results do not change with the level: no fast-math,
# and -ffp-contract=off leaves no fused operation to the optimiser's choice.
set(ARCO_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: no sanitizers)")
if(ARCO_SANITIZE)
  add_compile_options(-fsanitize=${ARCO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${ARCO_SANITIZE})
  message(STATUS "Arco: sanitizers ${ARCO_SANITIZE}, at -O1")

  function(arco_sanitizer_optimisation directory)
    get_property(targets DIRECTORY "${directory}" PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "INTERFACE_LIBRARY")
        continue()
      endif()
      get_target_property(options ${target} COMPILE_OPTIONS)
      if(options)
        list(TRANSFORM options REPLACE "^-O[0-9s]$" "-O1")
        set_target_properties(${target} PROPERTIES COMPILE_OPTIONS "${options}")
      endif()
    endforeach()
    get_property(subdirectories DIRECTORY "${directory}" PROPERTY SUBDIRECTORIES)
    foreach(subdirectory IN LISTS subdirectories)
      arco_sanitizer_optimisation("${subdirectory}")
    endforeach()
  endfunction()
  cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL arco_sanitizer_optimisation "${CMAKE_SOURCE_DIR}")
endif()
