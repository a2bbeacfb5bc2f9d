#pragma once

// Umbrella header of ct_optcon: cost functions, problems, LQR, LQ solvers and the Gauss-Newton
// shooting solvers, and MPC around them.

#include <ct/core/core.h>

#include "costfunction/CostFunctionAD.h"
#include "costfunction/CostFunctionAnalytical.h"
#include "costfunction/activation/BarrierActivation.h"
#include "costfunction/activation/LinearActivation.h"
#include "costfunction/activation/PeriodicActivation.h"
#include "costfunction/activation/RBFGaussActivation.h"
#include "costfunction/activation/SingleActivation.h"
#include "costfunction/term/TermLinear.h"
#include "costfunction/term/TermMixed.h"
#include "costfunction/term/TermQuadMult.h"
#include "costfunction/term/TermQuadTracking.h"
#include "costfunction/term/TermQuadratic.h"
#include "costfunction/term/TermSmoothAbs.h"
#include "costfunction/term/TermStateBarrier.h"
#include "lq/GNRiccatiSolver.h"
#include "lqr/CARE.h"
#include "lqr/DARE.h"
#include "lqr/FHDTLQR.h"
#include "lqr/LQR.h"
#include "mpc/MPC.h"
#include "nloc/NLOptConSolver.h"
#include "problem/ContinuousOptConProblem.h"
#include "problem/DiscreteOptConProblem.h"
#include "problem/LQOCProblem.h"
