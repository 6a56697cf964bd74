/* A scenario: the vehicle, the load, the track and the run settings, fully resolved into SI.
 *
 * Read from a YAML file (libfyaml) with optional `--set key=value` overrides. Every key has a
 * dotted path (e.g. `load.cg.y`, `track.radius`, `vehicle.bogie.wheelbase`), a dimension, an
 * allowed range and (except for vehicle asset data) a default. The vehicle asset named by
 * `vehicle` (e.g. assets/vehicles/c70h.yaml) is read with the same schema under `vehicle.`, so a
 * scenario or a --set can override any asset value. */
#ifndef WAGONSIM_SCENARIO_H
#define WAGONSIM_SCENARIO_H

#include <stdio.h>

#include "wagonsim/error.h"

#define WS_NAME_MAX 256     /* bytes for names and paths */
#define WS_MAX_SECTIONS 32  /* track sections in an explicit list */
#define WS_MAX_FIELDS 192   /* schema entries (origins are kept per entry) */
/* track.rail_ky's default on irregular track, N/m: a point load on a 60 kg/m rail on its fasteners'
   elastic foundation (docs/track.md, "Lateral rail compliance": [NS] as a whole, derived) */
#define WS_RAIL_KY_IRREGULAR 32e6

/* Inertia about a body's own gravity centre, principal axes along the body axes. */
typedef struct ws_inertia {
    double x, y, z; /* roll, pitch, yaw moments of inertia, kg m^2 */
} ws_inertia;

/* A rigid part of the vehicle. */
typedef struct ws_body_def {
    double mass;        /* kg */
    ws_inertia inertia; /* kg m^2, about the part's gravity centre */
    double cg_height;   /* height of the gravity centre above top of rail, m */
} ws_body_def;

/* The vehicle asset: every parameter of the wagon (see assets/vehicles/c70h.yaml for sources). */
enum { WS_VEHICLE_WAGON = 0, WS_VEHICLE_WHEELSET = 1 };

typedef struct ws_vehicle {
    char name[WS_NAME_MAX];   /* asset name, e.g. "c70h" */
    int kind;                 /* WS_VEHICLE_WAGON, or WS_VEHICLE_WHEELSET (one wheelset, for validation) */
    double axle_load;         /* single wheelset: vertical load on the axle, N */
    char file[WS_NAME_MAX];   /* the asset file it was read from */

    ws_body_def carbody;      /* tare carbody without bogies; gravity centre on the centre line, midway
                                 between the bogie pivots */
    double body_length;       /* inside length of the body (cargo space), m */
    double body_width;        /* inside width, m */
    double body_height;       /* inside height (floor to top of side wall), m */
    double floor_height;      /* height of the floor above top of rail, m */
    double torsion_k;         /* carbody torsional stiffness about its longitudinal axis, between the
                                 body bolsters, N m/rad (INFINITY: a rigid body) */

    double centre_distance;   /* distance between bogie pivot centres, 2l, m */
    double wheelbase;         /* bogie wheelbase, m */
    ws_body_def bolster;      /* one bolster */
    ws_body_def side_frame;   /* one side frame */
    double side_frame_spacing;/* lateral distance between the side frames' centres, m */
    ws_body_def wheelset;     /* one wheelset; inertia.y is about the axle */
    double wheel_radius;      /* nominal rolling radius r0, m */
    double contact_distance;  /* distance between the nominal contact points 2d, m */
    double back_to_back;      /* wheel back-to-back distance, m */
    char wheel_profile[WS_NAME_MAX]; /* wheel profile name or file */

    /* Suspension elements (three-piece bogie); per bogie side unless stated. */
    double spring_kz;         /* spring nest vertical stiffness per side, N/m */
    double spring_ky;         /* spring nest lateral (shear) stiffness per side, N/m */
    double spring_kx;         /* spring nest longitudinal stiffness per side, N/m */
    double spring_height;     /* height of the spring nest's mid-point above top of rail, m */
    double spring_travel;     /* load springs' compression from their free height to solid, m */
    double bolster_travel;    /* bolster travel from the load springs' free height until it bottoms on
                                 the side frame, m */
    double wedge_angle;       /* friction wedge angle to the vertical, rad */
    double wedge_mu;          /* wedge friction coefficient */
    double wedge_kz;          /* wedge (control) spring vertical stiffness, per wedge, N/m */
    double wedge_preload;     /* wedge spring force in the tare static position, per wedge, N */
    double wedge_head_start;  /* how much taller the wedge springs stand than the load springs, m */
    double wedge_travel;      /* wedge springs' compression from their free height to solid, m */
    double centre_plate_radius; /* lower centre plate radius, m */
    double centre_plate_mu;   /* centre plate friction coefficient */
    double centre_plate_height; /* height of the centre plate surface above top of rail, m */
    double centre_plate_k;    /* vertical contact stiffness of the plate on its liner, N/m */
    double side_bearer_spacing; /* lateral distance between the side bearers, m */
    double side_bearer_k;     /* constant-contact side bearer vertical stiffness, each, N/m */
    double side_bearer_preload; /* side bearer preload, each, N */
    double side_bearer_mu;    /* side bearer friction coefficient */
    double side_bearer_travel;/* side bearer's elastic travel from its set-up height to solid, m */
    double pad_kx;            /* adapter rubber pad longitudinal stiffness, per axle box, N/m */
    double pad_ky;            /* adapter rubber pad lateral stiffness, per axle box, N/m */
    double pad_kz;            /* adapter rubber pad vertical stiffness, per axle box, N/m */
    double pad_width;         /* lateral width of the adapter seat on the bearing, m */
    double pad_clearance_x;   /* adapter longitudinal clearance to the pedestal stop, m */
    double pad_clearance_y;   /* adapter lateral clearance to the pedestal stop, m */
    double gib_clearance;     /* bolster-side frame lateral gib clearance, m */
    double cross_brace_k;     /* cross-bracing (warp) shear stiffness between side frames, N/m */

    /* Service envelope (plausibility warnings only; 0 = not given). */
    double max_speed;         /* largest service speed, m/s */
    double capacity;          /* load capacity, kg */
    double cg_height_limit;   /* the loading rules' limit on the loaded wagon's gravity-centre height above rail, m */
} ws_vehicle;

/* Track section kinds for an explicit section list. */
typedef enum ws_section_kind { WS_SEC_TANGENT, WS_SEC_TRANSITION, WS_SEC_CURVE } ws_section_kind;

/* One section of the design track. A transition ramps curvature and cant linearly from the end of
 * the section before it to its own end values. */
typedef struct ws_section_def {
    int kind;           /* ws_section_kind */
    double length;      /* section length along the track, m */
    double radius;      /* radius at the section's end, m (INFINITY for straight) */
    double cant;        /* cant angle at the section's end, rad */
    int direction;      /* +1 curve turns left, -1 right (WS_DIR_*) */
} ws_section_def;

enum { WS_DIR_RIGHT = -1, WS_DIR_LEFT = 1 };

typedef struct ws_scenario {
    char file[WS_NAME_MAX];   /* the scenario file */
    ws_vehicle vehicle;       /* resolved vehicle asset (with scenario overrides) */

    double speed;             /* running speed, m/s */

    double load_mass;         /* cargo mass, kg */
    double load_cg_x;         /* cargo gravity centre: longitudinal offset from the carbody's
                                 geometric centre, positive towards bogie 1 (leading), m */
    double load_cg_y;         /* lateral offset, positive to the LEFT in the direction of travel, m */
    double load_cg_z;         /* height above the top of rail, m */
    double load_length;       /* cargo block length (for its inertia), m */
    double load_width;        /* cargo block width, m */
    double load_height;       /* cargo block height, m */

    double radius;            /* circular curve radius, m; INFINITY for tangent track */
    double cant;              /* cant (superelevation) angle of the track plane, rad */
    double cant_base;         /* base over which a cant height is measured (sin = h/base), m */
    int direction;            /* WS_DIR_LEFT or WS_DIR_RIGHT: the way the curve turns */
    double gauge;             /* track gauge, m */
    char rail_profile[WS_NAME_MAX]; /* rail profile name or file */
    double rail_ky;           /* lateral stiffness of each rail under one wheel, N/m (inf: rigid; the
                                 default: inf on design track, WS_RAIL_KY_IRREGULAR on irregular) */
    double rail_cy;           /* lateral damping of each rail under one wheel, N s/m (with a finite rail_ky) */
    double inclination;       /* rail inclination (cant of the rail towards the track centre), rad */
    double tangent_length;    /* shorthand track: tangent before the transition, m */
    double transition_length; /* shorthand track: transition (clothoid) length, m */
    double curve_length;      /* shorthand track: circular curve length, m */
    int nsections;            /* explicit section list length; 0 = use the shorthand */
    ws_section_def sections[WS_MAX_SECTIONS];
    /* track irregularity (include/wagonsim/irregularity.h): a spectrum or a measured file */
    int irr_spectrum;         /* WS_SPEC_* of include/wagonsim/spectrum.h; WS_SPEC_NONE = design track */
    double irr_seed;          /* realisation of the synthesis (an integer, 0 .. 2^53) */
    double irr_lmin, irr_lmax;/* wavelength band of the synthesis, m */
    double irr_scale;         /* multiplies the amplitudes (spectrum or file) */
    char irr_file[WS_NAME_MAX]; /* measured geometry CSV (relative to the scenario file), "" = none */

    int creep;                /* creep law, ws_creep_method of creep.h (contact.creep: linear|she|fastsim|polach in that order) */
    double mu;                /* wheel-rail friction coefficient */
    double shear_modulus;     /* wheel and rail steel shear modulus G, Pa */
    double poisson;           /* Poisson's ratio of wheel and rail steel */
    double youngs_modulus;    /* Young's modulus E, Pa (E = 2G(1+nu) by default) */

    double dt;                /* integration time step, s */
    double duration;          /* simulated time, s; 0 = run the whole track at speed */
    double rate;              /* output sample rate, Hz */
    double y0;                /* initial lateral offset of the wheelsets, m, positive left */
    double settle;            /* settling time before the clock starts (sim/settle.c), s */

    /* Where each schema entry got its value: "file:line:col", "--set k=v" or "default". */
    char origin[WS_MAX_FIELDS][128];
} ws_scenario;

/* Loads a scenario file and applies nsets "key=value" overrides (in order). Returns WS_OK or
 * WS_EINPUT with err->msg naming file:line:col (or the --set). */
int ws_scenario_load(const char *path, const char *const *sets, int nsets, ws_scenario *out,
                     ws_error *err);

/* Like ws_scenario_load, from len bytes of YAML text in memory; name is used in messages and to
 * resolve a vehicle asset path relative to it. */
int ws_scenario_load_buffer(const char *name, const char *text, size_t len, const char *const *sets,
                            int nsets, ws_scenario *out, ws_error *err);

/* Sets one key (dotted path) from text, as a --set would; origin describes where it came from
 * (used in messages and `show`). Validates the whole scenario again afterwards. */
int ws_scenario_set(ws_scenario *s, const char *key, const char *value, const char *origin,
                    ws_error *err);

/* Reads the SI value of a numeric key (e.g. "load.cg.y") into *out. Returns WS_OK or WS_EINPUT. */
int ws_scenario_get(const ws_scenario *s, const char *key, double *out, ws_error *err);

/* The way the steady curve turns: WS_DIR_LEFT or WS_DIR_RIGHT, 0 on tangent track. The steady curve
 * is the circular curve the steady means are taken in (ws_run_steady_window): track.radius's with
 * the shorthand, the longest curve section (the first of equal ones) of track.sections. Its outer
 * rail is the one the outputs call outer (the left one on tangent track, by convention). */
int ws_scenario_steady_turn(const ws_scenario *s);

/* Prints every key with its resolved value in SI units and its origin (wagonsim show). */
void ws_scenario_print(const ws_scenario *s, FILE *fp);

/* Directory holding vehicles/ and profiles/: $WAGONSIM_ASSETS if set, else the build's asset dir. */
const char *ws_asset_dir(void);

#endif
