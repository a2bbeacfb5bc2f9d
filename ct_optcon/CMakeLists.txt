find_package(LAPACK REQUIRED)

ct_add_module(optcon
  src/Instantiations.cpp
  src/common/ConfigFile.cpp
  src/common/MatrixChecks.cpp
  src/constraint/Instantiations.cpp
  src/costfunction/QuadraticWeights.cpp
  src/lq/RiccatiIPMSettings.cpp
  src/lq/SmallMatrixKernels.cpp
  src/lq/kernels/Portable.cpp
  src/lq/kernels/Avx2.cpp
  src/lq/kernels/Avx512.cpp
  src/lqr/OrderedSchur.cpp
  src/mpc/MpcSettings.cpp
  src/mpc/MpcTimings.cpp
  src/nloc/IterationLog.cpp
  src/nloc/NLOptConSettings.cpp
  src/nloc/SolverStatus.cpp
  src/nlp/Nlp.cpp
  src/nlp/NlpSolver.cpp
  src/nlp/NlpSolverSettings.cpp
  src/nlp/IpoptSolver.cpp
  src/nlp/NloptSolver.cpp
  src/dms/DmsSettings.cpp
  src/dms/Instantiations.cpp)
target_link_libraries(ct_optcon PUBLIC ct_core PRIVATE ${LAPACK_LIBRARIES})

# The NLP solvers are linked privately: their headers stay inside libct_optcon.
if(CT_WITH_IPOPT)
  target_compile_definitions(ct_optcon PRIVATE CT_WITH_IPOPT)
  target_link_libraries(ct_optcon PRIVATE PkgConfig::IPOPT)
endif()
if(CT_WITH_NLOPT)
  target_compile_definitions(ct_optcon PRIVATE CT_WITH_NLOPT)
  target_link_libraries(ct_optcon PRIVATE NLopt::nlopt_cxx)
endif()
