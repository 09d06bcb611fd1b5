// One model of the closed loop without the FMI layer: its hooks (model.c)
// and variable table (the generated model_vars.c) behind a prefix, so that
// the plant's and the controller's, each with its own ModelVariables, link
// into one program (floor.c). floor_plant.c and floor_controller.c are the
// two translation units; this header is all floor.c sees of them.
#ifndef FLOOR_MODEL_H
#define FLOOR_MODEL_H

#include <stddef.h>

typedef struct FloorInstance FloorInstance;

#define FLOOR_DECLARE(prefix)                                                                          \
    FloorInstance *prefix##_new(double startTime);                                                     \
    void prefix##_free(FloorInstance *m);                                                              \
    /* The value's address (NULL for an unknown vr); integer and real variables alike. */              \
    void *prefix##_address(FloorInstance *m, unsigned vr, int *isInteger);                             \
    /* After the value behind an input or a parameter changed. */                                      \
    void prefix##_written(FloorInstance *m, unsigned vr);                                              \
    int prefix##_exitInitialization(FloorInstance *m);                                                 \
    /* Outputs and locals current (computed once after each change, as fmi2GetReal does). */           \
    int prefix##_values(FloorInstance *m);                                                             \
    int prefix##_doStep(FloorInstance *m, double t, double h);

FLOOR_DECLARE(plant)
FLOOR_DECLARE(controller)

#endif
