# Tests: one GoogleTest executable per module (tests/<module>/*.cpp), discovered by ctest.
# Benchmarks (tests/bench/*.cpp) are programs built here but never run by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(module core hydro ice vessel gear tools)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(test_sources AND (NOT module STREQUAL "tools" OR TARGET icesim))
    add_executable(${module}_tests ${test_sources})
    target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${module}_tests PRIVATE GTest::gtest GTest::gtest_main)
    target_compile_definitions(${module}_tests PRIVATE ICESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(module STREQUAL "tools")
      # End-to-end tests run the real program.
      target_link_libraries(${module}_tests PRIVATE icesim_all)
      target_compile_definitions(${module}_tests PRIVATE ICESIM_BINARY="$<TARGET_FILE:icesim>")
      add_dependencies(${module}_tests icesim)
      if(ICESIM_MPI_ENABLED)
        target_compile_definitions(${module}_tests PRIVATE ICESIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
      endif()
    else()
      target_link_libraries(${module}_tests PRIVATE
        icesim_core icesim_hydro icesim_ice icesim_vessel icesim_gear)
    endif()
    gtest_discover_tests(${module}_tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS ${module})
  endif()
endforeach()

if(ICESIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(bench_name ${src} NAME_WE)
    add_executable(${bench_name} ${src})
    target_link_libraries(${bench_name} PRIVATE
      icesim_core icesim_hydro icesim_ice icesim_vessel icesim_gear benchmark::benchmark)
  endforeach()
endif()
