/* Per-time-step wheel-rail contact of one wheelset: geometry from precomputed tables, elastic
 * (penetration-based) Hertz normal contact, Kalker creepages from the motion, creep forces by the
 * chosen law (creep.h). What the multibody model calls every step for every wheelset.
 *
 * Frames and signs.
 *   Track frame (at the wheelset's arc length): x along the track tangent (direction of travel),
 *   y to the LEFT in the track plane, z normal to the track plane, up; origin on the track centre
 *   line in the top-of-rail plane. The rails are fixed in it (the multibody model moves it).
 *   Side index 0 = left wheel, 1 = right wheel; sig = +1 (left), -1 (right).
 *   Wheelset pose: lateral shift y (+ left), height z of the axle centre above its nominal height r0
 *   over the top-of-rail plane, roll (+ raises the left wheel: rotation about +x), yaw (+ nose to the
 *   left: rotation about +z). Axle axis a = (-sin yaw, cos yaw cos roll, cos yaw sin roll).
 *
 * Contact frame of each point (as creep.h): t1 = x (the rail is a prism along x, so its normal has no
 *   x component), n = (0, -sig sin delta, cos delta) from the rail into the wheel, t2 = n x t1 =
 *   (0, cos delta, sig sin delta); (t1, t2, n) is right-handed. delta is the contact angle of
 *   contact_geom.h (positive: the rail pushes the wheel towards the track centre; ~70 deg on a flange).
 *
 * Contact point. The wheel is a body of revolution: the contact circle (radius r, the rolling radius)
 *   has its centre C = sig (s0 + yw) a on the axle (s0 = back_to_back/2 + tape_offset). Yawed by psi,
 *   the point of the circle that touches the straight rail lies at the angle theta from the lowest
 *   point with sin(theta) = sig tan(delta) tan(psi) (ws_geom_contact_lead), so
 *   pos = C + r sin(theta) f - r cos(theta) u, f = (cos psi, sin psi, 0) the wheel's forward
 *   direction, u = f x a (up). This is the yaw-induced lead of a flange contact (~ r tan(delta) psi).
 *
 * Creepages (Kalker: rigid slip of the WHEEL relative to the RAIL over the rolling speed V):
 *   v_c = (vx, vy, vz) + w x pos,  w = spin a + wroll x + wyaw z (angular velocity of the wheelset),
 *   xi = v_c . t1 / V,  eta = v_c . t2 / V,  phi = w . n / V  (1/m),  V = max(|vx|, vmin).
 *   Hand cases (tests/test_wheelset_contact.c): pure yaw psi at spin = vx/r gives eta = -psi/cos(delta)
 *   on both wheels; a lateral shift on a cone (spin = vx/r0) gives xi = (r0 - r)/r0 (opposite on the
 *   two wheels); spin phi = -sig sin(delta) spin/vx (= -sig sin(delta)/r when rolling freely).
 *
 * Normal contact. gap(y, roll) is tabulated at z = 0; a vertical translation shifts every vertical
 *   gap by z, so the penetration along the normal is pen = -(gap + z) cos(delta) (secondary
 *   minima: the ridge rule below). Hertz with the
 *   precomputed shape of the point (A, B from the table): N = (pen/cd)^(3/2), kn = dN/dpen = 1.5 N/pen,
 *   a, b = ca, cb N^(1/3). No damping (the multibody model may add its own on kn).
 *
 * Table (built by ws_wsc_create): nodes over the wheel's OUTWARD lateral shift u = sig y in
 *   [-ymax, ymax] (step dy) and its outward roll rho = sig roll in R(u) + [-rollmax, rollmax] (step
 *   droll), R(u) the rigid-contact roll at shift u (ws_geom_rigid; linear between the u nodes). The
 *   table follows the rigid roll because the S1002 tread contact moves up to 2.5 mm along the wheel
 *   per mrad of roll: a table over absolute roll in 1 mrad steps had 350 um gap errors;
 *   the right wheel is the mirror image of the left, so one table serves both and the results are
 *   exactly mirror-symmetric. Each node stores every gap minimum of ws_geom_wheel (up to
 *   WS_GEOM_MAX_CONTACTS: tread, gauge corner, flange...) with its gap, delta, r, yw, yr, A, B, the
 *   Hertz shape and Kalker's coefficients, and the ridges to its adjacent minima. A query takes the
 *   union of the cell's four corners' minima, grouped into branches by the matches along the
 *   cell's edges (precomputed per edge: the minimum nearest in yw within match_dist, mutually
 *   nearest), so on an edge everything depends on its two nodes only and the two cells sharing it
 *   agree. A branch's fields are the bilinear average over the corners that have it and its weight
 *   W the sum of their bilinear weights; its forces are scaled by W, so a branch that appears or
 *   vanishes inside a cell (a fold of the gap function) fades in or out continuously, and where one
 *   contact takes over from another (S1002/UIC60: at y ~ 0, ~ 4.8 mm and ~ 6.3 mm) both branches
 *   exist side by side and share the load elastically: forces
 *   stay continuous. Gauge-corner and flange branches (contact angle above 15-25 deg, gap + z below
 *   1 mm) are then refined exactly: a projected Newton search of the gap minimum on the profile
 *   splines inside a +-3 mm window around the interpolated position (ws_geom_refine), which cuts
 *   the flange-region error from p99 73 um / max 348 um to p99 0.1 um / max 99 um.
 *   One overlap region = one contact (ridge rule): a secondary minimum counts only by its depth
 *   d = ridge - gap below its ridge, the highest gap between it and the deeper minimum:
 *   pen = min(p, d) cos(delta), p = -(gap + z), so a minimum born inside a penetrating region starts
 *   at zero force. It is applied to the interpolated branches (ridges interpolated per adjacent
 *   pair), and the deepest role passes smoothly over 20 um of gap difference: pen = min(p, d) +
 *   w max(0, p - d), w the smoothstep share of the deepest role (the two points together carry p + d
 *   as in the exact rule, and the forces and their lines of action stay continuous).
 *   Resolution and measured error: ws_wsc_params defaults and docs/contact-validation.md. */
#ifndef WAGONSIM_WHEELSET_CONTACT_H
#define WAGONSIM_WHEELSET_CONTACT_H

#include "wagonsim/contact_geom.h"
#include "wagonsim/error.h"
#include "wagonsim/profile.h"

typedef struct ws_wsc_params {
    double G, nu, mu;         /* shear modulus Pa, Poisson's ratio, friction coefficient */
    double E;                 /* Young's modulus Pa (2G(1+nu)) */
    int creep;                /* ws_creep_method */
    double ymax, dy;          /* table range and step over the lateral shift, m (12 mm, 0.1 mm) */
    double rollmax, droll;    /* table range and step over the roll angle RELATIVE to the rigid-contact
                                 roll at that shift, rad (2 mrad, 0.1 mrad; elastic deflections are
                                 ~0.1 mrad, 2 mrad lifts a wheel ~1.5 mm) */
    double match_dist;        /* largest yw distance at which minima of neighbouring nodes are one
                                 branch (and they must be each other's nearest), m (5 mm: on the
                                 S1002 tread a minimum moves up to 2.5 mm per mrad of roll) */
    double vmin;              /* smallest rolling speed used in the creepages, m/s (0.01) */
} ws_wsc_params;

/* Defaults: G 82 GPa, nu 0.28, E = 2G(1+nu), mu 0.3, FASTSIM, and the table resolution above. */
ws_wsc_params ws_wsc_default(void);

typedef struct ws_wsc_model ws_wsc_model; /* immutable after creation; shared by threads */

/* Builds the tables (about 0.8 s of work for the defaults, one ws_geom_wheel per node, shared out
 * over the online cores: 0.45 s on 2; the tables are the same bits whatever the thread count). The
 * profiles and geometry definition are copied/borrowed only during the call: the model keeps its
 * own ws_geom (profiles must outlive the model). Returns WS_OK, WS_EINPUT (bad parameter, message
 * names it) or WS_EINTERNAL. */
int ws_wsc_create(const ws_profile *wheel, const ws_profile *rail, const ws_geom_def *geom,
                  const ws_wsc_params *p, ws_wsc_model **out, ws_error *err);
void ws_wsc_free(ws_wsc_model *m);

/* The model's parameters and geometry (for the caller's bookkeeping). */
const ws_wsc_params *ws_wsc_get_params(const ws_wsc_model *m);
const ws_geom *ws_wsc_get_geom(const ws_wsc_model *m);

/* wheelset pose and velocity relative to the track frame at its arc length (track frame: x along
   the track tangent, y to the left in the track plane, z normal to the track plane, up) */
typedef struct ws_wsc_state {
    double y, z;        /* lateral shift (+ left) and height of the axle centre above its nominal
                           height r0 over the top-of-rail plane, m */
    double roll, yaw;   /* roll (+ raises the left wheel) and yaw (+ nose to the left) relative to the track frame, rad */
    double vx;          /* forward speed of the axle centre along the track, m/s */
    double vy, vz;      /* lateral and normal velocity in the track frame, m/s */
    double wroll, wyaw; /* roll and yaw rates relative to the track frame, rad/s */
    double spin;        /* rotation rate about the axle, rad/s (+ rolling forward: about vx/r0) */
    double spec_gap;    /* also return the branches not in contact whose gap along the normal is below
                           this, as speculative points (pen <= 0, N = 0), m (0: none) */
    double gauge_dev;   /* the rails' gauge deviation (track irregularity): the left rail lies gauge_dev/2
                           further left, the right one gauge_dev/2 further right, m; each wheel meets
                           its own rail at the outward shift sig y - gauge_dev/2 (0: design gauge) */
    double rail_dy[2];  /* each rail's lateral yield under this wheelset, outwards (away from the track
                           centre), m, for compliant rails (the multibody model's: the wheel meets its
                           rail where it stands); it adds to gauge_dev/2 (0: rigid rails) */
    double spec_N;      /* the normal force at which a speculative point's ellipse, kn and creep
                           coefficients are given (the load it would take on landing), N; speculative
                           points need spec_N > 0 */
} ws_wsc_state;

#define WS_WSC_MAX_POINTS 2

typedef struct ws_wsc_point {
    double pos[3];      /* contact point relative to the axle centre, track frame, m */
    double n[3];        /* unit contact normal, from the rail into the wheel, track frame */
    double t1[3], t2[3];/* unit tangents of the contact frame (t1 rolling direction, t2 = n x t1), track frame */
    double pen;         /* penetration along the normal, m (> 0 in contact; <= 0: a speculative point,
                           -pen its gap) */
    double N;           /* normal force, N (0 at a speculative point) */
    double kn;          /* tangent normal stiffness dN/dpen, N/m (for the solver's linearisation; at a
                           speculative point: at the load spec_N) */
    double pen_ref;     /* a speculative point: its penetration under spec_N (unfaded), m; else pen */
    double a, b;        /* contact ellipse semi-axes, m */
    double r;           /* rolling radius, m */
    double delta;       /* contact angle, rad */
    double yw, yr;      /* lateral positions on the wheel and on the rail profile, m */
    double xi, eta, phi;/* longitudinal, lateral creepage (1), spin (1/m) */
    double f11, f22;    /* Kalker linear coefficients G a b C11, G a b C22, N (so ODE's force-dependent slip can use 1/f) */
    double f23;         /* Kalker's lateral spin coefficient G (a b)^1.5 C23, N m */
    double Fx, Fy, Mz;  /* creep forces/moment of the rail on the wheel in the contact frame, N, N m */
    double F[3];        /* total force (normal + tangential) of the rail on the wheel, track frame, N */
} ws_wsc_point;

typedef struct ws_wsc_result {
    int n[2];                                   /* points on the left (0) and right (1) wheel: in contact, then speculative */
    ws_wsc_point p[2][WS_WSC_MAX_POINTS];
    double F[3], M[3];  /* resultant force of the rails on the wheelset and its moment about the axle centre, track frame, N, N m */
} ws_wsc_result;

/* ws_wsc_eval's return values besides WS_OK. */
#define WS_WSC_CLAMPED 1 /* |y| > ymax or |roll| > rollmax: the table's edge was used (results approximate) */

/* Evaluates both wheels: geometry from the precomputed tables, elastic (penetration-based) normal
   contact with Hertz, creepages from the motion, creep forces by the model's law. No allocation,
   thread-safe, target <= 2 us per call with linear/SHE/Polach. Points are sorted by normal force
   (largest first; a faded branch's force is scaled by its weight); when more than
   WS_WSC_MAX_POINTS branches penetrate, the largest are kept.
   Returns WS_OK, or WS_WSC_CLAMPED (results still filled). */
int ws_wsc_eval(const ws_wsc_model *m, const ws_wsc_state *s, ws_wsc_result *out);

/* ws_wsc_eval with another creep law than the model's (ws_creep_method; unknown values: FASTSIM),
   e.g. to compare laws on one table (wagonsim bench contact). */
int ws_wsc_eval_law(const ws_wsc_model *m, int creep, const ws_wsc_state *s, ws_wsc_result *out);

/* ws_wsc_eval of one wheel (side 0 the left, 1 the right) of a result out that holds both: that
   wheel's points afresh, the other's kept, the resultant F, M of both. For an iteration that moves
   one wheel's rail only (compliant rails); the same bits as ws_wsc_eval of the whole state.
   Returns WS_OK, or WS_WSC_CLAMPED where that wheel's lookup used the table's edge. */
int ws_wsc_eval_wheel(const ws_wsc_model *m, const ws_wsc_state *s, int side, ws_wsc_result *out);

/* The interpolated geometry of one wheel at (y, roll) with z = 0 (for tests and the error
   measurement): the cell's branches (the union of its corners' minima), largest weight first, at
   most WS_GEOM_MAX_CONTACTS, as ws_contact (gap, delta, r, yw, yr, A, B; yt/zt/curvatures not
   filled); weight (NULL or WS_GEOM_MAX_CONTACTS values): each branch's weight, 1 where all four
   corners have it, falling to 0 towards a corner without it (its forces are scaled by it).
   Returns the number of branches. */
int ws_wsc_geometry(const ws_wsc_model *m, int side, double y, double roll, ws_wheel_contacts *out, double *weight);

#endif
