# Every dependency comes from Debian packages (see scripts/install-deps); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# The NLP solvers (DMS, ct/optcon/nlp): Debian's coinor-libipopt-dev and libnlopt-cxx-dev.
if(CT_WITH_IPOPT)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
if(CT_WITH_NLOPT)
  # libnlopt-cxx-dev's config lives in cmake/nlopt_cxx/ (cmake/nlopt/ is the C library's).
  find_package(NLopt 2.7 REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
  if(NOT TARGET NLopt::nlopt_cxx)
    message(FATAL_ERROR "NLopt's C++ library (nlopt_cxx) not found: install libnlopt-cxx-dev")
  endif()
endif()
