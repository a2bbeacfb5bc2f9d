#pragma once

// Direct multiple shooting.
#include "DmsNlp.h"
#include "DmsSettings.h"
#include "DmsSolver.h"
#include "ShotIntegrator.h"
