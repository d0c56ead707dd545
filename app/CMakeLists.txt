add_executable(caliber main.cpp commands.cpp import_command.cpp motors_command.cpp mpi_support.cpp)
# Optional MPI (Debian's OpenMPI): `mpirun -np K caliber mc` splits the samples across ranks.
# MPI is linked first: Ipopt's sequential MUMPS brings a serial stand-in MPI library (libmpiseq) whose
# MPI_Comm_rank always answers 0, and the first library to define a symbol wins.
if(CALIBER_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(caliber PRIVATE MPI::MPI_CXX)
    target_compile_definitions(caliber PRIVATE CALIBER_HAVE_MPI)
  else()
    message(STATUS "MPI not found: caliber mc runs in one process (install libopenmpi-dev)")
  endif()
endif()
target_link_libraries(caliber PRIVATE caliber_studies CLI11::CLI11)
# The executable lands at the top of the build tree: build/caliber.
set_target_properties(caliber PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
include(GNUInstallDirs)
install(TARGETS caliber RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
