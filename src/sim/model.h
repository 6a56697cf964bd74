/* Private to src/sim: the model (immutable) and data (one run) of the multibody wagon. */
#ifndef WS_SIM_MODEL_H
#define WS_SIM_MODEL_H

#include <ode/ode.h>
#include <ode/threading_impl.h>

#include "wagonsim/contact_geom.h"
#include "wagonsim/irregularity.h"
#include "wagonsim/profile.h"
#include "wagonsim/sim.h"
#include "wagonsim/table_cache.h"
#include "wagonsim/track.h"
#include "wagonsim/vehicle.h"
#include "wagonsim/wheelset_contact.h"

struct ws_contact_set {
    ws_profile *wheel, *rail;
    ws_geom_def geom;
    ws_wsc_params par;
    ws_wsc_model *wsc;
    char wheel_name[WS_NAME_MAX], rail_name[WS_NAME_MAX];
    ws_cache_info cache;       /* how the tables were had (table_cache.h) */
};

struct ws_model {
    ws_sim_options opt;
    ws_wagon wagon;            /* the vehicle as plain data (bodies, elements) */
    ws_track track;
    ws_irregularity *irr;      /* the track irregularity, or NULL (design track) */
    double irr_base;           /* the base of a cross-level, as of a cant (track.cant_base), m */
    const ws_profile *wheel, *rail; /* from the contact set */
    const ws_wsc_model *wsc;        /* from the contact set */
    ws_contact_set *own_contact;    /* the model's own set when none was shared, else NULL */
    double h;                  /* time step, s */
    double speed;              /* running speed, m/s */
    double y0;                 /* initial lateral offset of the wheelsets, m, + left */
    double mu;                 /* wheel-rail friction coefficient, 1 */
    double rail_ky;            /* lateral stiffness of each rail under one wheel, N/m (0: rigid rails) */
    double rail_cy;            /* its lateral damping, N s/m */
    double rail_cmp;           /* its compliance over a step, 1 / (rail_ky + rail_cy / h), m/N (0: rigid rails) */
    double rate;               /* output sample rate, Hz */
    double duration;           /* simulated time, s; 0: the whole track */
    int steady_outer;          /* the outer wheel of the steady curve: 0 left, 1 right */
    double s0;                 /* arc length of the carbody centre at the start, m */
    double s_end;              /* arc length where the run ends, m */
    long settle_steps;         /* most steps the wagon settles before the clock starts (sim/settle.c; it stops
                                  earlier at rest); 0: none */
    double settle_c;           /* the settling damper at each spring nest, N s/m */
    double roll_reach;         /* carbody roll relative to the track that the stops allow: side bearer
                                  and nest travel to solid over their arms, rad (INFINITY: unchecked) */
};

/* A carbody rolled this far beyond its stops' reach has rolled over them. */
#define WS_ROLL_MARGIN 0.05 /* rad */

/* What an element did in the last step (for its neighbours' friction and for output). */
typedef struct ws_element_state {
    double F;       /* its main force: a nest's or bearer's vertical force (elastic + stop), a plate's
                       load, a wedge's friction bound, N */
    double travel;  /* compression from the static (nest) or set-up (bearer) position; a plate's roll
                       relative to its bolster (rad), m */
    double gap;     /* distance to its stop, m (<= 0: on it; INFINITY: none) */
    double M;       /* a centre plate's friction moment bound, N m */
    int engaged;    /* 1 when its stop (a plate: a lifted rim) acted in the step */
    double lat;     /* a nest: lateral deflection (bolster gib travel), m */
} ws_element_state;

#define WS_MAX_CONTACT_JOINTS 16

/* A wheel-rail contact point's constraint rows, for the wheelset's own solve (sim/wheel_lcp.c):
 * what its ODE contact joint would hold. */
typedef struct ws_wheel_row {
    double p[3], n[3], t1[3]; /* the point (world, m), its normal into the wheelset, the rolling direction */
    double c;                 /* the normal row's correcting speed, erp depth / h + the normal motion, m/s */
    double cfm;               /* the normal row's CFM, m/(N s) */
    double slip1, slip2;      /* the creep rows' force-dependent slip along t1 and n x t1, m/(N s) */
    dJointFeedback *fb;       /* where its force on the wheelset goes (the wheel's cfb) */
} ws_wheel_row;

struct ws_data {
    dWorldID world;
    dThreadingImplementationID threading; /* the world's own (self-threaded) step scheduler */
    dJointGroupID contacts;
    dBodyID body[WS_NBODIES];
    dJointID joint[WS_MAX_ELEMENTS];    /* the ODE joint of an element (centre plate, wedge, fixed), or 0 */
    dJointID joint2[WS_MAX_ELEMENTS];   /* a second joint (the centre plate's motor) */
    dJointFeedback fb[WS_MAX_ELEMENTS]; /* feedback of joint[] */
    dJointFeedback fb2[WS_MAX_ELEMENTS]; /* feedback of joint2[] */
    dJointFeedback sfb[WS_MAX_ELEMENTS][2]; /* an element's stop rows this step: [0] its solid stop
                                               (a centre plate: its left rim point), [1] a plate's right rim */
    int srow[WS_MAX_ELEMENTS][2];       /* 1 where that row was made this step */
    ws_element_state es[WS_MAX_ELEMENTS]; /* each element's state after the last step */
    dJointFeedback cfb[4][2][WS_WSC_MAX_POINTS]; /* wheel-rail contact joint feedback */
    int ncj[4][2];                      /* contact joints made this step per wheel */
    double cnw[4][2][WS_WSC_MAX_POINTS][3]; /* their contact normals (into the wheel), world (compliant rails only) */
    double cpos[4][2][WS_WSC_MAX_POINTS][3]; /* their contact points relative to the axle centre, track frame, m */
    double cext[4][2][WS_WSC_MAX_POINTS][3]; /* the creep force applied explicitly at each (the part FDS does not
                                                 give: the spin's lateral force f23 phi and any coupling), world, N */
    ws_wsc_result wr[4];                /* last contact evaluation per wheelset */
    int wheel_lcp;                      /* 1: the wheelsets carry no joints (each its own ODE island), so their
                                           contact rows are solved per wheelset (sim/wheel_lcp.c), not as ODE joints */
    ws_wheel_row wrow[4][2 * WS_WSC_MAX_POINTS]; /* this step's contact rows per wheelset (wheel_lcp) */
    int nwrow[4];
    double ws_mass[4], ws_invmass[4];   /* each wheelset's mass (kg) and its inverse, as ODE holds them */
    dMatrix3 ws_I[4], ws_invI[4];       /* its inertia in its body frame, kg m^2, and the inverse (as dBodySetMass) */
    double s_ws[4];                     /* arc length of each wheelset (projection), m */
    double s_body;                      /* arc length of the carbody centre, m */
    ws_track_point tp_ws[4], tp_body;   /* the design track's points at s_ws and s_body (the next
                                           projection's first Newton point: ws_track_project_from) */
    double t;                           /* simulated time since the clock started, s */
    int settling;                       /* 1 while the wagon settles before the clock starts */
    double settle;                      /* how long it settled, s */
    long steps;
    double tow_int;                     /* integral of the speed error, m */
    int timing;
    ws_step_cost cost;
    long joint_rows;                    /* the suspension joints' constraint rows per step (ws_step_cost) */
    double lift_s[4][2];                /* distance each wheel has run without load, m */
    double lift_len[4][2], lift_end[4][2]; /* its last lift: length and where it ended, m */
    double last_delta[4][2];            /* each wheel's largest contact angle under load in the last step, rad */
    double rail_dy[4][2];               /* each rail's lateral yield under each wheelset, outwards, m (compliant
                                           rails: track.rail_ky; 0 on rigid ones) */
    double rail_dy_last[4][2];          /* the same a step earlier, m (rail_solve's predictor) */
    double flange_s[4][2];              /* arc length where each wheel was last on its flange (-inf: never), m */
    double flange_delta[4][2];          /* its contact angle there, rad */
    double flange_qp[4][2];             /* its largest Q/P while on the flange within WS_FLANGE_MEMORY, 1 */
    char cause[32];                     /* why the run failed, in a word or two ("flange climb", ...) */
    int fail_ws, fail_side;             /* the failure's wheelset 0..3 and wheel 0 left / 1 right (-1: none or both) */
    char err[512];
};

/* A wheel that carries no load over this distance has lifted off its rail for good: a failed run.
 * Four wheel revolutions (2.64 m each for 840 mm wheels), about 0.4 s at 90 km/h [NS]: shorter lifts
 * ride through and show as dP/P = 1 in the run's indices (a body near its unloading limit lifts its
 * inner wheel for 4.6 m where the transition ends: 150 mm, 2.4 m, 97 km/h, R 300 m). */
#define WS_LIFT_DISTANCE 10.0
/* A wheelset that leaves the rail after its other wheel has been unloaded over this distance was
 * lifted off by the wagon tipping, not climbing [NS]. */
#define WS_LIFT_TIPPED 1.0

/* sim/ode_terms.c: physical parameters to ODE terms, in one place. */
void ws_ode_soft(double h, double k, double c, double *erp, double *cfm);
/* A joint's travel stop between lo and hi (m or rad) on the given parameter slots: inelastic, at the
 * world's stop ERP and a near-rigid CFM. */
void ws_ode_pu_stop(dJointID j, int lo_p, int hi_p, int bounce_p, int erp_p, int cfm_p, double lo, double hi);
/* Sets a contact's depth from its gap g (m; <= 0: overlapping by -g), or, for an open gap, the normal
 * motion by which the bodies may approach in the step before the row pushes. */
void ws_ode_gap(dContact *ct, double g, double erp, double h);
/* Creep slip of ODE's force-dependent slip: slip velocity = slip x force, so slip = V / f for a
 * creep coefficient f (N) at rolling speed V (m/s); f bounded below by 1 N. */
double ws_ode_creep_slip(double V, double f);

/* sim/stops.c: a unilateral stop row between body A (pushed along +n) and body B at world point p,
 * at gap g (m, <= 0: overlapping) with stiffness k (N/m) and damping c (N s/m); made only within
 * WS_STOP_MARGIN of contact (then speculatively: it takes load once the step would close the
 * fraction erp of the gap, sim/stops.c).
 * Returns 1 when a row was made. */
#define WS_STOP_MARGIN 2e-3 /* m */
int ws_stop_row(const ws_model *m, ws_data *d, dBodyID A, dBodyID B, const double p[3], const double n[3], double g,
                double k, double c, dJointFeedback *fb);
/* The force the row carried in the last step, along n on A, N (0 when none was made). */
double ws_stop_force(const dJointFeedback *fb, const double n[3], int made);

/* sim/settle.c: the settling phase before the clock starts, until at rest or m->settle_steps steps;
 * then t = 0. *settled: 1 when it came to rest. */
int ws_data_settle(const ws_model *m, ws_data *d, int *settled);
/* sim/step.c: a sample's fields from the step that ended at it are evaluated at that step's start
 * (contact geometry and forces, the elements' laws and travels; the constraint forces over it),
 * the rest at its own time (the bodies' pose and speed, the track there). This keeps x's fields
 * of the first kind and takes the others from `at`, a sample taken one step earlier: x's step's
 * forces with the state they were evaluated in (sim/run.c, the first sample after settling). */
void ws_sample_forces_at_start(ws_sample *x, const ws_sample *at);

/* sim/friction.c: Coulomb friction between bodies A and B at world point p, bounded by fmax (N)
 * along t1 and along n x t1 (n, t1 orthonormal; no force along n); slip > 0 (m/(N s)): a damper of
 * 1/slip (N s/m) instead, bounded by fmax (dInfinity: unbounded). */
void ws_friction_row(ws_data *d, dBodyID A, dBodyID B, const double p[3], const double n[3], const double t1[3],
                     double fmax, double slip, dJointFeedback *fb);

/* sim/elements.c; ws_elements_sample fills the sample's element fields */
void ws_elements_sample(const ws_model *m, const ws_data *d, ws_sample *o);
int ws_elements_add(const ws_model *m, ws_data *d);
void ws_elements_update(const ws_model *m, ws_data *d);

/* sim/contact.c: the wheel-rail callback for one wheelset. */
int ws_wheel_rail(const ws_model *m, ws_data *d, int i);
/* sim/wheel_lcp.c: solves wheelset i's contact rows (d->wrow) with the forces applied to it so far
 * and steps the wheelset with their constraint force (it is disabled in ODE); after every other
 * force of the step, just before dWorldStep. WS_OK, or WS_ERUN (d->err says why). */
int ws_wheel_lcp(const ws_model *m, ws_data *d, int i);

#endif
