# The icesim command-line program. Every subcommand lives in its own file; main.cpp dispatches.
file(GLOB ICESIM_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ICESIM_TOOLS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(NOT ICESIM_TOOLS_SOURCES)
  return()
endif()

# icesim_all: every module plus the command implementations, so tests can call them in-process.
add_library(icesim_all STATIC ${ICESIM_TOOLS_SOURCES})
target_include_directories(icesim_all PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icesim_all PUBLIC icesim_core icesim_hydro icesim_ice icesim_vessel icesim_gear)
target_compile_definitions(icesim_all PRIVATE
  ICESIM_VERSION="${PROJECT_VERSION}" ICESIM_GIT_HASH="${ICESIM_GIT_HASH}")
if(ICESIM_MPI_ENABLED)
  target_link_libraries(icesim_all PUBLIC MPI::MPI_CXX)
  target_compile_definitions(icesim_all PUBLIC ICESIM_WITH_MPI=1)
endif()

add_executable(icesim main.cpp)
target_link_libraries(icesim PRIVATE icesim_all)
set_target_properties(icesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
