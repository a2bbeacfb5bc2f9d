#pragma once

// The NLP interface and its solvers.
#include "DiscreteConstraintBase.h"
#include "DiscreteConstraintContainerBase.h"
#include "DiscreteCostEvaluatorBase.h"
#include "IpoptSolver.h"
#include "NloptSolver.h"
#include "Nlp.h"
#include "NlpSolver.h"
#include "NlpSolverSettings.h"
#include "OptVector.h"
