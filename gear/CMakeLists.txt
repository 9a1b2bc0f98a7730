# The gear module: one static library, icesim_gear (see docs/architecture.md for what lives here).
file(GLOB ICESIM_GEAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(gear SOURCES ${ICESIM_GEAR_SOURCES} DEPENDS icesim_core icesim_hydro)
