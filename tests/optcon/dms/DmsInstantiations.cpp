// The pendulum's DMS size, compiled once (TestProblems.h declares it extern), apart from the
// shooting solver's so that neither file needs more than about a gigabyte to compile.
#include "../nloc/TestProblems.h"

template class ct::optcon::DmsSolver<2, 1>;
