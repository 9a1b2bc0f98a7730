# The ice module: one static library, icesim_ice (see docs/architecture.md for what lives here).
file(GLOB ICESIM_ICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(ice SOURCES ${ICESIM_ICE_SOURCES} DEPENDS icesim_core icesim_hydro fcl PkgConfig::CCD)
