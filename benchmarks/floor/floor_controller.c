// RiseController's own sources (fmu/controller/model.c, the generated model_vars.c) behind the prefix controller_.
#define FLOOR_PREFIX controller
#include "floor_rename.h"
#include "model_vars.c"
#include "model.c"
#include "floor_model.c"
