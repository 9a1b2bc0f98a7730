# The hydro module: one static library, icesim_hydro (see docs/architecture.md for what lives here).
file(GLOB ICESIM_HYDRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(hydro SOURCES ${ICESIM_HYDRO_SOURCES} DEPENDS icesim_core PkgConfig::FFTW3)
