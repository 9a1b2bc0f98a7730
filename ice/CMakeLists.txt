# The ice module: one static library, icesim_ice (see docs/architecture.md for what lives here).
file(GLOB ICESIM_ICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(ice SOURCES ${ICESIM_ICE_SOURCES} DEPENDS icesim_core icesim_hydro fcl PkgConfig::CCD)
# The contact kernels' speed depended on where the linker happened to place them: two builds of
# the same source differed by 4 % on the contact benchmark (docs/contact.md, The tenth round).
# Functions aligned to cache lines take that lottery out of the measurements.
target_compile_options(icesim_ice PRIVATE -falign-functions=64)
