// QuadrotorPlant's own sources (fmu/plant/model.c, the generated model_vars.c) behind the prefix plant_.
#define FLOOR_PREFIX plant
#include "floor_rename.h"
#include "model_vars.c"
#include "model.c"
#include "floor_model.c"
