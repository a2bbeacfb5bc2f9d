// The quadrotor's solver size, compiled once (see SolverInstantiations.cpp).
#include "TestProblems.h"

template class ct::optcon::NLOptConSolver<12, 4>;
