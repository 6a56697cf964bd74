/* Private to src/sim: the model (immutable) and data (one run) of the multibody wagon. */
#ifndef WS_SIM_MODEL_H
#define WS_SIM_MODEL_H

#include <ode/ode.h>
#include <ode/threading_impl.h>

#include "wagonsim/contact_geom.h"
#include "wagonsim/profile.h"
#include "wagonsim/sim.h"
#include "wagonsim/track.h"
#include "wagonsim/wheelset_contact.h"

/* Bodies. */
enum {
    B_CARBODY = 0,
    B_BOLSTER = 1,  /* + q, q = 0 (bogie 1), 1 (bogie 2) */
    B_SIDEFRAME = 3, /* + 2q + side, side 0 left, 1 right */
    B_WHEELSET = 7, /* + i, i = 0..3, wheelset 1 leading */
    WS_NBODIES = 11
};

typedef struct ws_body_init {
    double mass;       /* kg */
    double I[6];       /* inertia about the gravity centre in the vehicle frame: xx, yy, zz, xy, xz, yz, kg m^2 */
    double pos[3];     /* gravity centre in the vehicle frame (x forward from the carbody's geometric
                          centre, y left, z up from the top of rail), m */
} ws_body_init;

/* Suspension element kinds: one uniform interface (sim/elements.c): build from parameters,
 * add to the world, update before each step, report its force. */
typedef enum ws_element_kind {
    EL_SPRING,       /* 3-axis spring-damper between two points, axes of body a; clearance stops */
    EL_BEARER,       /* constant-contact side bearer: preloaded vertical spring, compression only */
    EL_CENTRE_PLATE, /* universal joint (yaw, roll) + motor: yaw friction, roll moment capacity */
    EL_WEDGE,        /* friction wedges of one spring nest: Coulomb stick-slip, vertical and lateral */
    EL_CROSS_BRACE,  /* warp stiffness between the two side frames of a bogie */
    EL_HINGE,        /* rigid mode: a hinge about body a's axis `axis` at the anchor, in place of springs */
    EL_BALL          /* rigid mode: a ball joint at the anchor (a side frame on an axle journal) */
} ws_element_kind;

typedef struct ws_element {
    int kind;           /* ws_element_kind */
    int a, b;           /* bodies (indices above); EL_CROSS_BRACE: a = left, b = right frame, c = bolster */
    int c;              /* third body where needed, else -1 */
    double pa[3], pb[3];/* anchors in the body frames of a and b, m */
    double k[3];        /* stiffness along body a's axes, N/m */
    double d[3];        /* damping along body a's axes, N s/m */
    double f0[3];       /* force on b at zero deflection (preload), body a's axes, N */
    double clear[3];    /* free play before a stop along each axis, m (INFINITY: no stop) */
    double kstop;       /* stop stiffness, N/m */
    double mu;          /* friction coefficient (wedge, centre plate), 1 */
    double radius;      /* centre plate radius, m */
    double ratio;       /* wedge: column normal force per unit wedge-spring force (1/tan angle), 1 */
    double kw, fw0;     /* wedge: spring stiffness (both wedges), N/m, and preload (both), N */
    double bearer_mu, bearer_arm, bearer_f0; /* centre plate: side bearer friction, half spacing m, preload N */
    double axis[3];     /* EL_HINGE: axis in body a's frame */
    int rigid_roll;     /* centre plate: no rocking (rigid mode) */
    int pair;           /* centre plate: the element of the other bogie's plate */
} ws_element;

#define WS_MAX_ELEMENTS 64

struct ws_contact_set {
    ws_profile *wheel, *rail;
    ws_geom_def geom;
    ws_wsc_params par;
    ws_wsc_model *wsc;
    char wheel_name[WS_NAME_MAX], rail_name[WS_NAME_MAX];
};

struct ws_model {
    ws_scenario scn;           /* the scenario it was built from (copy) */
    ws_sim_options opt;
    ws_track track;
    const ws_profile *wheel, *rail; /* from the contact set */
    const ws_wsc_model *wsc;        /* from the contact set */
    ws_contact_set *own_contact;    /* the model's own set when none was shared, else NULL */
    double h;                  /* time step, s */
    double r0;                 /* nominal rolling radius, m */
    double s0;                 /* arc length of the carbody centre at the start, m */
    double s_end;              /* arc length where the run ends, m */
    double mass_total;         /* whole wagon, kg */
    double settle_time;        /* time held at the start before the clock starts, s */
    ws_body_init body[WS_NBODIES];
    int used[WS_NBODIES];      /* bodies of this vehicle (a single-wheelset asset uses one) */
    int nws;                   /* wheelsets: 4 for the wagon, 1 for a single wheelset */
    int lead;                  /* the body that is towed and whose arc length is the run's distance */
    double axle_load;          /* single wheelset: constant vertical load on the axle, N */
    double ws_x[4];            /* wheelset positions in the vehicle frame, m */
    double P_static[4][2];     /* static wheel loads from the lever rule (initial guesses), N */
    int nel;
    ws_element el[WS_MAX_ELEMENTS];
};

#define WS_MAX_CONTACT_JOINTS 16

struct ws_data {
    dWorldID world;
    dThreadingImplementationID threading; /* the world's own (self-threaded) step scheduler */
    dJointGroupID contacts;
    dBodyID body[WS_NBODIES];
    dJointID joint[WS_MAX_ELEMENTS];    /* the ODE joint of an element (centre plate, wedge, fixed), or 0 */
    dJointID joint2[WS_MAX_ELEMENTS];   /* a second joint (the centre plate's motor) */
    dJointFeedback fb[WS_MAX_ELEMENTS]; /* feedback of joint[] */
    dJointFeedback cfb[4][2][WS_WSC_MAX_POINTS]; /* wheel-rail contact joint feedback */
    int ncj[4][2];                      /* contact joints made this step per wheel */
    double cpos[4][2][WS_WSC_MAX_POINTS][3]; /* their contact points relative to the axle centre, track frame, m */
    double cext[4][2][WS_WSC_MAX_POINTS][3]; /* the creep force applied explicitly at each (the part FDS does not
                                                 give: the spin's lateral force f23 phi and any coupling), world, N */
    ws_wsc_result wr[4];                /* last contact evaluation per wheelset */
    double s_ws[4];                     /* arc length of each wheelset (projection), m */
    double s_body;                      /* arc length of the carbody centre, m */
    double t;                           /* simulated time since the clock started, s */
    long steps;
    double tow_int;                     /* integral of the speed error, m */
    int timing;
    ws_step_cost cost;
    char err[512];
};

/* sim/ode_terms.c: physical parameters to ODE terms, in one place. */
void ws_ode_soft(double h, double k, double c, double *erp, double *cfm);

/* sim/elements.c */
void ws_elements_build(ws_model *m);
int ws_elements_add(const ws_model *m, ws_data *d);
void ws_elements_update(const ws_model *m, ws_data *d);

/* sim/contact.c: the wheel-rail callback for one wheelset. */
int ws_wheel_rail(const ws_model *m, ws_data *d, int i);

#endif
