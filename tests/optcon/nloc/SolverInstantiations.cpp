// The pendulum's solver size, compiled once (TestProblems.h declares it extern) so that each
// test file stays light to compile.
#include "TestProblems.h"

template class ct::optcon::NLOptConSolver<2, 1>;
