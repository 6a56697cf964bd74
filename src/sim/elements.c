/* The three-piece bogie's elements, each with one small interface: built from the vehicle's
 * physical parameters (ws_elements_build), added to an ODE world (ws_elements_add), updated before
 * every step (ws_elements_update: spring forces applied, friction limits set from the current
 * normal forces). Coulomb friction sticks as well as slides: it is an ODE motor with target
 * velocity 0 and maximum force mu N, solved exactly inside the constraint solver. */
#include <math.h>
#include <string.h>

#include "model.h"
#include "wagonsim/analytic.h"

/* Damping for a spring k on mass m at damping ratio zeta: c = 2 zeta sqrt(k m). */
static double damp(double k, double m, double zeta) { return 2.0 * zeta * sqrt(k * m); }

/* Anchor of a vehicle-frame point in a body's frame (bodies start unrotated). */
static void anchor(const ws_model *m, int b, double x, double y, double z, double out[3]) {
    out[0] = x - m->body[b].pos[0];
    out[1] = y - m->body[b].pos[1];
    out[2] = z - m->body[b].pos[2];
}

static ws_element *add(ws_model *m, int kind, int a, int b) {
    ws_element *e = &m->el[m->nel++];
    memset(e, 0, sizeof *e);
    e->kind = kind;
    e->a = a;
    e->b = b;
    e->c = -1;
    for (int k = 0; k < 3; k++) e->clear[k] = INFINITY;
    return e;
}

/* Damping ratios. The wedges are the bogie's real damping; these small viscous terms (documented
 * in docs/model.md) only keep the stiff rubber pads and bearers from ringing at the step rate. */
#define ZETA_NEST 0.02
#define ZETA_PAD 0.10
#define ZETA_BEARER 0.10
#define STOP_FACTOR 10.0
#define LIFT_MAX 0.03 /* m: how far the carbody can lift off a centre plate before the centre pin would
                         leave its socket (a stop; the pin's length, about 100 mm, is not reached in
                         practice) [NS] */
#define PLATE_SEAT_TAU 0.02 /* s: time constant with which a tipped centre plate re-seats */
/* rigid mode: centre-plate roll stiffness per newton of static plate load, N m/rad per N; 150 m gives
   the loaded C70H 1.3e8 N m/rad in all: 0.5 mrad of carbody roll under a 70 t cargo 0.1 m off
   centre (its gravity centre then moves 1 mm, 1 % of UN), and h omega = 0.5 on the bolster at 1 ms */
#define RIGID_ROLL_PER_LOAD 150.0 /* stop stiffness = STOP_FACTOR x the element's own stiffness */

void ws_elements_build(ws_model *m) {
    const ws_vehicle *v = &m->scn.vehicle;
    const double g = WS_GRAVITY, l = 0.5 * v->centre_distance, sf = 0.5 * v->side_frame_spacing;
    const double sb = 0.5 * v->side_bearer_spacing, hcp = v->centre_plate_height, hn = v->spring_height;
    const ws_body_init *cb = &m->body[B_CARBODY];
    m->nel = 0;
    int plate[2];
    for (int q = 0; q < 2; q++) {
        const double xq = q == 0 ? l : -l;
        const int bol = B_BOLSTER + q;
        double share = q == 0 ? (l + cb->pos[0]) / (2 * l) : (l - cb->pos[0]) / (2 * l);
        double Wq = cb->mass * g * share;

        /* centre plate: carbody on the bolster */
        plate[q] = m->nel;
        ws_element *e = add(m, EL_CENTRE_PLATE, B_CARBODY, bol);
        anchor(m, B_CARBODY, xq, 0, hcp, e->pa);
        anchor(m, bol, xq, 0, hcp, e->pb);
        e->mu = v->centre_plate_mu;
        e->radius = v->centre_plate_radius;
        e->bearer_mu = v->side_bearer_mu;
        e->bearer_arm = sb;
        e->bearer_f0 = v->side_bearer_preload;
        e->f0[2] = Wq - 2 * v->side_bearer_preload; /* static plate load, N (first step) */

        e->rigid_roll = m->opt.rigid;
        if (m->opt.rigid) {
            /* the paper shares every force between the bogies as a beam on two supports (Eq. 5),
               the roll moment too; a rigid carbody on two rigid bogies leaves that split to
               whatever else acts (the creep forces). A stiff roll spring at each plate with a
               stiffness in proportion to the plate's static load makes the split Eq. 5's. */
            e->k[0] = RIGID_ROLL_PER_LOAD * Wq;
            e->d[0] = damp(e->k[0], v->bolster.inertia.x, 0.2);
        }
        /* side bearers: bolster (a) pushes the carbody (b) up (rigid mode: the plate carries roll) */
        for (int k = 0; k < 2 && !m->opt.rigid; k++) {
            double y = k == 0 ? sb : -sb;
            e = add(m, EL_BEARER, bol, B_CARBODY);
            anchor(m, bol, xq, y, hcp, e->pa);
            anchor(m, B_CARBODY, xq, y, hcp, e->pb);
            e->k[2] = v->side_bearer_k;
            e->d[2] = damp(v->side_bearer_k, v->bolster.mass, ZETA_BEARER);
            e->f0[2] = v->side_bearer_preload;
        }

        for (int k = 0; k < 2; k++) {
            const int sfb = B_SIDEFRAME + 2 * q + k;
            const double y = k == 0 ? sf : -sf;
            /* Preload: every nest is the same spring, so each gets the same force at the nominal
               position: the mean static load per side. How an offset load is shared between the
               sides and the bogies then follows from the mechanics (statically indeterminate when
               the cargo is offset both ways: by the bogies' roll stiffness), not from a lever rule
               built into the preloads. */
            double side = (cb->mass * g + 2 * v->bolster.mass * g) / 4;
            (void)Wq;
            if (m->opt.rigid) {
                /* rigid mode: the side frame pitches about its spring nest, nothing else */
                e = add(m, EL_HINGE, bol, sfb);
                anchor(m, bol, xq, y, hn, e->pa);
                e->axis[1] = 1;
                for (int j = 0; j < 2; j++) {
                    /* and rests on its two axle journals without play (ball joints on the axle axis:
                       a hinge there would lock the wheelsets to the frames twice over) */
                    e = add(m, EL_BALL, sfb, B_WHEELSET + 2 * q + j);
                    anchor(m, sfb, m->ws_x[2 * q + j], y, m->r0, e->pa);
                }
                continue;
            }
            /* spring nest: bolster (a) on the side frame (b); load springs and wedge springs */
            e = add(m, EL_SPRING, bol, sfb);
            anchor(m, bol, xq, y, hn, e->pa);
            anchor(m, sfb, xq, y, hn, e->pb);
            e->k[0] = v->spring_kx;
            e->k[1] = v->spring_ky;
            e->k[2] = v->spring_kz + 2 * v->wedge_kz;
            for (int a = 0; a < 3; a++) e->d[a] = damp(e->k[a], v->side_frame.mass, ZETA_NEST);
            e->f0[2] = -side; /* pushes the side frame down by the static side load */
            e->clear[1] = v->gib_clearance;
            e->kstop = STOP_FACTOR * v->spring_ky;
            /* its friction wedges */
            e = add(m, EL_WEDGE, bol, sfb);
            memcpy(e->pa, m->el[m->nel - 2].pa, sizeof e->pa);
            memcpy(e->pb, m->el[m->nel - 2].pb, sizeof e->pb);
            e->mu = v->wedge_mu;
            e->ratio = 1.0 / tan(v->wedge_angle);
            e->kw = 2 * v->wedge_kz;
            e->fw0 = 2 * v->wedge_preload;

            /* adapters: the side frame (a) on the two axle boxes of its wheelsets (b) */
            double box = (side + v->side_frame.mass * g) / 2;
            for (int j = 0; j < 2; j++) {
                const int ws = B_WHEELSET + 2 * q + j;
                for (int p = 0; p < 2; p++) {
                    double yp = y + (p == 0 ? 0.5 : -0.5) * v->pad_width;
                    e = add(m, EL_SPRING, sfb, ws);
                    anchor(m, sfb, m->ws_x[2 * q + j], yp, m->r0, e->pa);
                    anchor(m, ws, m->ws_x[2 * q + j], yp, m->r0, e->pb); /* on the axle axis */
                    e->k[0] = 0.5 * v->pad_kx;
                    e->k[1] = 0.5 * v->pad_ky;
                    e->k[2] = 0.5 * v->pad_kz;
                    for (int a = 0; a < 3; a++) e->d[a] = damp(e->k[a], v->side_frame.mass, ZETA_PAD);
                    e->f0[2] = -0.5 * box;
                    e->clear[0] = v->pad_clearance_x;
                    e->clear[1] = v->pad_clearance_y;
                    e->kstop = STOP_FACTOR * 0.5 * v->pad_ky;
                }
            }
        }
        if (m->opt.rigid) continue;
        /* cross-bracing: warp stiffness between the two side frames, measured in the bolster */
        ws_element *x = add(m, EL_CROSS_BRACE, B_SIDEFRAME + 2 * q, B_SIDEFRAME + 2 * q + 1);
        x->c = bol;
        x->k[0] = v->cross_brace_k;
        x->d[0] = damp(v->cross_brace_k, v->side_frame.mass, ZETA_NEST);
    }
    m->el[plate[0]].pair = plate[1];
    m->el[plate[1]].pair = plate[0];
}

int ws_elements_add(const ws_model *m, ws_data *d) {
    for (int i = 0; i < m->nel; i++) {
        const ws_element *e = &m->el[i];
        dBodyID A = d->body[e->a], B = d->body[e->b];
        if (e->kind == EL_CENTRE_PLATE) {
            dVector3 p;
            dBodyGetRelPointPos(A, e->pa[0], e->pa[1], e->pa[2], p);
            /* the plate: a universal joint (yaw on the carbody, roll on the bolster) on a vertical
               prismatic with a stop, so that the carbody bears on the bolster but can lift off it
               (up to the centre pin's engagement, LIFT_MAX) */
            dJointID u = dJointCreatePU(d->world, 0);
            dJointAttach(u, A, B);
            dJointSetPUAnchor(u, p[0], p[1], p[2]);
            dJointSetPUAxis2(u, 1, 0, 0); /* roll, bolster */
            dJointSetPUAxis1(u, 0, 0, 1); /* yaw, carbody */
            dJointSetPUAxisP(u, 0, 0, 1); /* lift, carbody */
            dJointSetPUParam(u, dParamLoStop3, 0);
            dJointSetPUParam(u, dParamHiStop3, LIFT_MAX);
            dJointSetPUParam(u, dParamBounce3, 0);
            dJointSetPUParam(u, dParamStopERP3, 0.2);
            dJointSetPUParam(u, dParamStopCFM3, 1e-9);
            dJointSetFeedback(u, &d->fb[i]);
            dJointID mo = dJointCreateAMotor(d->world, 0);
            dJointAttach(mo, A, B);
            dJointSetAMotorMode(mo, dAMotorUser);
            dJointSetAMotorNumAxes(mo, 2);
            dJointSetAMotorAxis(mo, 0, 1, 0, 0, 1);
            dJointSetAMotorAxis(mo, 1, 2, 1, 0, 0);
            dJointSetAMotorParam(mo, dParamVel, 0);
            dJointSetAMotorParam(mo, dParamVel2, 0);
            d->joint[i] = u;
            d->joint2[i] = mo;
        } else if (e->kind == EL_WEDGE) {
            dJointID mo = dJointCreateLMotor(d->world, 0);
            dJointAttach(mo, A, B);
            dJointSetLMotorNumAxes(mo, 2);
            dJointSetLMotorAxis(mo, 0, 1, 0, 0, 1); /* vertical, bolster frame */
            dJointSetLMotorAxis(mo, 1, 1, 0, 1, 0); /* lateral */
            dJointSetLMotorParam(mo, dParamVel, 0);
            dJointSetLMotorParam(mo, dParamVel2, 0);
            d->joint[i] = mo;
        } else if (e->kind == EL_BALL) {
            dVector3 p;
            dBodyGetRelPointPos(A, e->pa[0], e->pa[1], e->pa[2], p);
            dJointID bj = dJointCreateBall(d->world, 0);
            dJointAttach(bj, A, B);
            dJointSetBallAnchor(bj, p[0], p[1], p[2]);
            d->joint[i] = bj;
        } else if (e->kind == EL_HINGE) {
            dVector3 p, ax;
            dBodyGetRelPointPos(A, e->pa[0], e->pa[1], e->pa[2], p);
            dBodyVectorToWorld(A, e->axis[0], e->axis[1], e->axis[2], ax);
            dJointID h = dJointCreateHinge(d->world, 0);
            dJointAttach(h, A, B);
            dJointSetHingeAnchor(h, p[0], p[1], p[2]);
            dJointSetHingeAxis(h, ax[0], ax[1], ax[2]);
            d->joint[i] = h;
        }
    }
    return WS_OK;
}

/* Deflection and its rate of b's anchor relative to a's, in a's frame; world anchor points. */
static void relative(dBodyID A, dBodyID B, const double pa[3], const double pb[3], double dl[3],
                     double dv[3], dVector3 PA, dVector3 PB) {
    dVector3 VA, VB, dw, vw;
    dBodyGetRelPointPos(A, pa[0], pa[1], pa[2], PA);
    dBodyGetRelPointPos(B, pb[0], pb[1], pb[2], PB);
    dBodyGetRelPointVel(A, pa[0], pa[1], pa[2], VA);
    dBodyGetRelPointVel(B, pb[0], pb[1], pb[2], VB);
    for (int k = 0; k < 3; k++) { dw[k] = PB[k] - PA[k]; vw[k] = VB[k] - VA[k]; }
    dVector3 r;
    dBodyVectorFromWorld(A, dw[0], dw[1], dw[2], r);
    for (int k = 0; k < 3; k++) dl[k] = r[k];
    dBodyVectorFromWorld(A, vw[0], vw[1], vw[2], r);
    for (int k = 0; k < 3; k++) dv[k] = r[k];
}

static void apply_pair(dBodyID A, dBodyID B, const double Fa_frame[3], const dVector3 PA, const dVector3 PB) {
    dVector3 F;
    dBodyVectorToWorld(A, Fa_frame[0], Fa_frame[1], Fa_frame[2], F);
    dBodyAddForceAtPos(B, F[0], F[1], F[2], PB[0], PB[1], PB[2]);
    dBodyAddForceAtPos(A, -F[0], -F[1], -F[2], PA[0], PA[1], PA[2]);
}

static void spring_force(const ws_element *e, const double dl[3], const double dv[3], double F[3]) {
    for (int k = 0; k < 3; k++) {
        F[k] = e->f0[k] - e->k[k] * dl[k] - e->d[k] * dv[k];
        double over = fabs(dl[k]) - e->clear[k];
        if (over > 0) F[k] -= copysign(e->kstop * over, dl[k]);
    }
}

void ws_elements_update(const ws_model *m, ws_data *d) {
    double plate_roll[WS_MAX_ELEMENTS], plate_droll[WS_MAX_ELEMENTS]; /* rigid mode: track roll at each plate */
    int plates_done = 0;
    for (int i = 0; i < m->nel; i++) {
        const ws_element *e = &m->el[i];
        dBodyID A = d->body[e->a], B = d->body[e->b];
        double dl[3], dv[3], F[3];
        dVector3 PA, PB;
        switch (e->kind) {
        case EL_SPRING:
            relative(A, B, e->pa, e->pb, dl, dv, PA, PB);
            spring_force(e, dl, dv, F);
            apply_pair(A, B, F, PA, PB);
            break;
        case EL_BEARER:
            relative(A, B, e->pa, e->pb, dl, dv, PA, PB);
            F[0] = F[1] = 0;
            F[2] = e->f0[2] - e->k[2] * dl[2] - e->d[2] * dv[2];
            if (F[2] < 0) F[2] = 0; /* a side bearer pushes, never pulls */
            apply_pair(A, B, F, PA, PB);
            break;
        case EL_CENTRE_PLATE: {
            /* plate load from the last step's constraint force (first step: the static share) */
            double N = e->f0[2];
            if (d->steps > 0) {
                const dReal *z = dBodyGetRotation(B);
                const dJointFeedback *fb = &d->fb[i];
                N = fb->f1[0] * z[2] + fb->f1[1] * z[6] + fb->f1[2] * z[10]; /* along the bolster's z */
            }
            if (N < 0) N = 0;
            /* yaw: friction of a flat plate under uniform pressure, (2/3) mu N R, plus the side
               bearers' friction 2 mu F arm; roll: the plate tips on its rim beyond N R */
            double yaw = 2.0 / 3.0 * e->mu * N * e->radius + 2.0 * e->bearer_mu * e->bearer_f0 * e->bearer_arm;
            dJointSetAMotorParam(d->joint2[i], dParamFMax, yaw);
            /* roll: the plate seats flat (no relative roll) until the moment reaches N R, then it
               tips on its rim; tipping is not friction, it recovers when the moment falls, so the
               motor drives the relative roll back to zero (time constant PLATE_SEAT_TAU) instead of
               holding whatever roll it last had (which would lock in a transition's twist) */
            const dReal *Ra = dBodyGetRotation(A), *Rb = dBodyGetRotation(B);
            /* relative roll about the bolster's x axis: carbody y axis . bolster z axis */
            double th = Ra[1] * Rb[2] + Ra[5] * Rb[6] + Ra[9] * Rb[10];
            dJointSetAMotorParam(d->joint2[i], dParamVel2, -th / PLATE_SEAT_TAU);
            dJointSetAMotorParam(d->joint2[i], dParamFMax2, e->rigid_roll ? 0.0 : N * e->radius);
            if (e->rigid_roll) {
                /* the roll spring of rigid mode, about the bolster's x axis. Its zero follows the
                   track's twist: where the cant changes, the two bolsters sit at different track
                   roll, and the carbody, held by both springs, would take the mean and put the
                   difference on the plates as roll moments (0.7 MN m each on an 80 m ramp, where a
                   bogie's wheels can react 0.35 MN m: they lift). The carbody is taken as free in
                   torsion (an open wagon's body is soft in torsion; the paper's model has no twist),
                   so each spring holds the roll relative to the mean track roll at the plates. */
                if (!plates_done) { /* both plates at once, once per step */
                    const int pl[2] = {i, e->pair};
                    for (int q = 0; q < 2; q++) {
                        ws_track_point tq;
                        ws_track_at(&m->track, d->s_body + m->el[pl[q]].pa[0], &tq);
                        plate_roll[pl[q]] = tq.roll;
                        plate_droll[pl[q]] = tq.droll;
                    }
                    plates_done = 1;
                }
                /* carbody at the mean, bolster at its own */
                double th0 = 0.5 * (plate_roll[e->pair] - plate_roll[i]);
                double rate0 = m->scn.speed * 0.5 * (plate_droll[e->pair] - plate_droll[i]);
                const dReal *wa = dBodyGetAngularVel(A), *wb = dBodyGetAngularVel(B);
                double xb[3] = {Rb[0], Rb[4], Rb[8]};
                double rate = (wa[0] - wb[0]) * xb[0] + (wa[1] - wb[1]) * xb[1] + (wa[2] - wb[2]) * xb[2];
                double T = -(e->k[0] * (th - th0) + e->d[0] * (rate - rate0));
                dBodyAddTorque(A, T * xb[0], T * xb[1], T * xb[2]);
                dBodyAddTorque(B, -T * xb[0], -T * xb[1], -T * xb[2]);
            }
            break;
        }
        case EL_WEDGE: {
            relative(A, B, e->pa, e->pb, dl, dv, PA, PB);
            double Fs = e->fw0 + e->kw * dl[2]; /* wedge-spring force; dl[2] > 0: nest compressed */
            if (Fs < 0) Fs = 0;
            double fmax = e->mu * e->ratio * Fs; /* column normal force x mu */
            dJointSetLMotorParam(d->joint[i], dParamFMax, fmax);
            dJointSetLMotorParam(d->joint[i], dParamFMax2, fmax);
            break;
        }
        case EL_CROSS_BRACE: {
            dBodyID C = d->body[e->c];
            const dReal *pl = dBodyGetPosition(A), *pr = dBodyGetPosition(B);
            const dReal *vl = dBodyGetLinearVel(A), *vr = dBodyGetLinearVel(B);
            dVector3 dx, dvv;
            dBodyVectorFromWorld(C, pl[0] - pr[0], pl[1] - pr[1], pl[2] - pr[2], dx);
            dBodyVectorFromWorld(C, vl[0] - vr[0], vl[1] - vr[1], vl[2] - vr[2], dvv);
            double f = -(e->k[0] * dx[0] + e->d[0] * dvv[0]); /* on the left frame, bolster x */
            dVector3 Fw;
            dBodyVectorToWorld(C, f, 0, 0, Fw);
            dBodyAddForce(A, Fw[0], Fw[1], Fw[2]);
            dBodyAddForce(B, -Fw[0], -Fw[1], -Fw[2]);
            break;
        }
        default:
            break;
        }
    }
}
