/* The limits in JSON, and the plausibility warnings on a scenario's service envelope. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "wagonsim/analytic.h"
#include "wagonsim/json.h"
#include "wagonsim/limits.h"
#include "wagonsim/scenario.h"

void cli_limits_json(struct ws_json *j, const char *key, const ws_case_limits *l) {
    ws_json_obj_begin(j, key);
    ws_json_str(j, "standard", l->standard);
    ws_json_num(j, "radius", l->radius);
    ws_json_num(j, "speed", l->speed);
    ws_json_num(j, "axle_load", l->axle_load);
    ws_json_num(j, "QP", l->value[WS_LIM_QP]);
    ws_json_num(j, "dPP", l->value[WS_LIM_DPP]);
    ws_json_num(j, "H", l->value[WS_LIM_H]);
    ws_json_obj_end(j);
}

void cli_plausible_speed(const char *cmd, const ws_scenario *s, double v) {
    const ws_vehicle *w = &s->vehicle;
    if (w->max_speed > 0 && v > w->max_speed * (1 + 1e-9))
        fprintf(stderr, "wagonsim %s: warning: speed %g m/s = %.0f km/h, above the %s's %.0f km/h (vehicle.service.max_speed)%s\n", cmd,
                v, v * 3.6, w->name, w->max_speed * 3.6, v <= w->max_speed * 3.6 ? "; a bare number is m/s: write 80km/h for km/h" : "");
}

/* Compliant rails above 1 ms: a step the user gave (their default is 1 ms). At 2 ms the default
   curve's entry rings from step to step on them, at 1.5 ms less (wheel 2L's Q down to 0.97 and
   5.6 kN, against 6.6 kN at 1 ms: docs/track.md, "The step on compliant rails"). */
void cli_plausible_step(const char *cmd, const ws_scenario *s) {
    if (!isinf(s->rail_ky) && s->dt > 1e-3 * (1 + 1e-9))
        fprintf(stderr, "wagonsim %s: warning: run.dt = %g ms on compliant rails (track.rail_ky = %g MN/m): their default is 1 ms; "
                        "at 2 ms the default curve's contact rings from step to step (docs/track.md, \"The step on compliant rails\")\n",
                cmd, s->dt * 1e3, s->rail_ky / 1e6);
}

void cli_plausibility(const char *cmd, const ws_scenario *s) {
    const ws_vehicle *w = &s->vehicle;
    cli_plausible_speed(cmd, s, s->speed);
    if (w->kind != WS_VEHICLE_WAGON) return;
    if (w->capacity > 0 && s->load_mass > w->capacity * (1 + 1e-9))
        fprintf(stderr, "wagonsim %s: warning: load %g kg = %.1f t, above the %s's capacity of %.1f t (vehicle.service.capacity)\n", cmd,
                s->load_mass, s->load_mass / 1e3, w->name, w->capacity / 1e3);
    if (w->cg_height_limit > 0) {
        ws_qs_result q;
        ws_qs_from_scenario(s, &q);
        if (q.in.z > w->cg_height_limit * (1 + 1e-9))
            fprintf(stderr, "wagonsim %s: warning: the loaded wagon's gravity centre is %.3f m = %.0f mm above rail, above the loading rules' %.0f mm "
                            "(vehicle.service.cg_height_limit; cargo gravity centre at %g m)\n", cmd, q.in.z, q.in.z * 1e3,
                    w->cg_height_limit * 1e3, s->load_cg_z);
    }
}
