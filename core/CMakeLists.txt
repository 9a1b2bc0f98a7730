# The core module: one static library, icesim_core (see docs/architecture.md for what lives here).
file(GLOB ICESIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
icesim_add_module(core SOURCES ${ICESIM_CORE_SOURCES} DEPENDS Eigen3::Eigen SUNDIALS::arkode SUNDIALS::cvode SUNDIALS::nvecserial hdf5::hdf5 yaml-cpp Threads::Threads)
