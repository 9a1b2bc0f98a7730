# The vessel module: one static library, icesim_vessel (see docs/architecture.md for what lives here).
file(GLOB ICESIM_VESSEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(vessel SOURCES ${ICESIM_VESSEL_SOURCES} DEPENDS icesim_core icesim_hydro)
