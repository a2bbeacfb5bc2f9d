find_package(LAPACK REQUIRED)

ct_add_module(optcon
  src/Instantiations.cpp
  src/common/ConfigFile.cpp
  src/constraint/Instantiations.cpp
  src/lq/RiccatiIPMSettings.cpp
  src/lq/SmallMatrixKernels.cpp
  src/lqr/OrderedSchur.cpp
  src/mpc/MpcSettings.cpp
  src/mpc/MpcTimings.cpp
  src/nloc/IterationLog.cpp
  src/nloc/NLOptConSettings.cpp
  src/nloc/SolverStatus.cpp)
target_link_libraries(ct_optcon PUBLIC ct_core PRIVATE ${LAPACK_LIBRARIES})
