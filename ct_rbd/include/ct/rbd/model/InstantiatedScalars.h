#pragma once

// The scalars libct_rbd compiles its templates for: double, the automatic-differentiation scalar
// and the code-generation tracing scalar. Every header of an instantiated template ends with
// CT_RBD_FOR_EACH_SCALAR(ITS_INSTANCES, extern template), which declares the instances so that
// including files link against libct_rbd instead of compiling them again;
// ct_rbd/src/Instantiations.cpp writes CT_RBD_FOR_EACH_SCALAR(ITS_INSTANCES, template), which
// defines them. ITS_INSTANCES(T, S) lists the header's templates for the scalar S, each prefixed
// by T, next to their declarations.
#include <ct/core/derivatives/ADScalar.h>
#include <ct/core/derivatives/codegen/ADCGScalar.h>

#define CT_RBD_FOR_EACH_SCALAR(INSTANCES, T) \
    INSTANCES(T, double)                     \
    INSTANCES(T, ::ct::core::ADScalar)       \
    INSTANCES(T, ::ct::core::ADCGScalar)
