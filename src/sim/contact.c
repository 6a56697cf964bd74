/* The wheel-rail callback: ODE's generic collision is not used for wheels and rails. For each
 * wheelset, its pose relative to the track frame at its arc length goes to the contact layer
 * (ws_wsc_eval), and every contact point in contact becomes an ODE contact joint:
 * - normal: a soft constraint with the Hertz secant stiffness N/pen at the current penetration and
 *   a contact damper (ERP/CFM from ws_ode_soft), so the stiff contact is integrated implicitly;
 * - creep: ODE's force-dependent slip along the rolling direction t1 and the lateral tangent t2,
 *   slip = V / f with f = Kalker's f11, f22 scaled by the law's saturation (its force over the
 *   linear theory's), which makes slip velocity = slip x force, i.e. F = f xi, implicitly and
 *   exactly; the friction bound mu N is ODE's friction pyramid (dContactApprox1: |F_i| <= mu N per
 *   direction);
 * - the rest of the law's force (chiefly the spin's lateral force f23 phi) and its spin moment are
 *   applied explicitly at the contact point;
 * - the point and its frame are turned about the axle to follow the rail's slope where the track
 *   twists (below), and a wheel within SPEC_GAP of the rail keeps a speculative joint that takes
 *   load only if the step (nearly) closes its gap (docs/model.md). */
#include <math.h>
#include <string.h>

#include "model.h"

#define CONTACT_ZETA 0.2 /* contact damping ratio on half the wheelset mass (numerical, documented) */
#define SPEC_GAP 1e-3    /* m: a wheel this close to the rail keeps a (speculative) contact joint */

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Nadal's limit of Q/P for flange climb at contact angle delta and friction mu (EN 14363; the
 * shared physics-references, 3.8). */
static double nadal(double delta, double mu) { return (tan(delta) - mu) / (1.0 + mu * tan(delta)); }

/* Names why wheelset i left the rail: flange climb (the wheel on the side it moved to was on its
 * flange; its Q/P from the last step is given against Nadal's limit at its contact angle), a wheel
 * lift (it rose off both rails), or a wheelset pushed off sideways without flange contact. */
static void left_rail(const ws_model *m, ws_data *d, int i, double s, const ws_wsc_state *st, const ws_track_frame *f,
                      const ws_wsc_result *r) {
    d->fail_ws = i;
    if (st->z > 0.05 && fabs(st->y) <= 0.03) {
        snprintf(d->cause, sizeof d->cause, "wheel lift"); /* both wheels: fail_side stays -1 */
        snprintf(d->err, sizeof d->err, "t = %.3f s, s = %.2f m: wheel lift: wheelset %d rose %.1f mm off the rails (y = %.1f mm)",
                 d->t, s, i + 1, st->z * 1e3, st->y * 1e3);
        return;
    }
    const int side = st->y > 0 ? 0 : 1; /* the flanging wheel: on the side the wheelset moved to */
    double F[3] = {0, 0, 0}, dmax = 0;
    for (int j = 0; j < d->ncj[i][side]; j++)
        for (int a = 0; a < 3; a++) F[a] += d->cfb[i][side][j].f1[a] + d->cext[i][side][j][a];
    (void)r;
    dmax = d->last_delta[i][side]; /* the last step's: this one is past the contact table's edge */
    const double since = s - d->flange_s[i][side]; /* how far back that wheel was last on its flange */
    const int o = 1 - side;
    const double lifted = fmax(d->lift_s[i][o], s - d->lift_end[i][o] < WS_FLANGE_MEMORY ? d->lift_len[i][o] : 0.0);
    if (lifted > WS_LIFT_TIPPED) {
        /* its other wheel had lifted (the wagon tipping towards this side), then it went off */
        d->fail_side = o;
        snprintf(d->cause, sizeof d->cause, "wheel lift");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: wheel lift: wheel %d%c had carried no load over %.1f m (the wagon tipping), then "
                 "wheelset %d went off the rail (y = %.1f mm, z = %.1f mm)",
                 d->t, s, i + 1, side == 0 ? 'R' : 'L', lifted, i + 1, st->y * 1e3, st->z * 1e3);
        return;
    }
    if (dmax <= WS_FLANGE_ANGLE && since < WS_FLANGE_MEMORY) {
        /* it was on its flange just before and jumped off it (its load gone): a flange climb */
        d->fail_side = side;
        snprintf(d->cause, sizeof d->cause, "flange climb");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: flange climb: wheel %d%c climbed its rail (y = %.1f mm, z = %.1f mm) %.1f m after its "
                 "flange contact at %.0f deg with Q/P up to %.2f (Nadal's limit there %.2f, mu %.2f)",
                 d->t, s, i + 1, side == 0 ? 'L' : 'R', st->y * 1e3, st->z * 1e3, since, d->flange_delta[i][side] * 180 / M_PI,
                 d->flange_qp[i][side], nadal(d->flange_delta[i][side], m->mu), m->mu);
        return;
    }
    const double P = dot3(F, f->n), Fl = dot3(F, f->l), Q = side == 0 ? -Fl : Fl;
    const double qp = P > 0 ? Q / P : INFINITY, lim = nadal(dmax, m->mu);
    const char w = side == 0 ? 'L' : 'R';
    char qps[64];
    d->fail_side = side;
    if (P > 0) snprintf(qps, sizeof qps, "Q/P %.2f against Nadal's limit %.2f", qp, lim);
    else snprintf(qps, sizeof qps, "no wheel load left");
    if (!(P > 0) && dmax <= WS_FLANGE_ANGLE) { /* no load on the wheel it moved towards: the wheelset had lifted */
        snprintf(d->cause, sizeof d->cause, "wheel lift");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: wheel lift: wheelset %d had lifted (no load on wheel %d%c) and moved off the rails "
                 "(y = %.1f mm, z = %.1f mm)",
                 d->t, s, i + 1, i + 1, w, st->y * 1e3, st->z * 1e3);
    } else if (dmax > WS_FLANGE_ANGLE) { /* it was on its flange */
        snprintf(d->cause, sizeof d->cause, "flange climb");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: flange climb: wheel %d%c climbed its rail (y = %.1f mm, z = %.1f mm); %s at its "
                 "contact angle %.0f deg (mu %.2f)",
                 d->t, s, i + 1, w, st->y * 1e3, st->z * 1e3, qps, dmax * 180 / M_PI, m->mu);
    } else {
        snprintf(d->cause, sizeof d->cause, "left the rail");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: wheelset %d left the rail sideways (y = %.1f mm, z = %.1f mm) without flange contact "
                 "(wheel %d%c's largest contact angle %.0f deg): pushed off the rail head",
                 d->t, s, i + 1, st->y * 1e3, st->z * 1e3, i + 1, w, dmax * 180 / M_PI);
    }
}

/* Compliant rails (track.rail_ky, rail_cy): under each wheel the rail is a massless lateral
 * spring k with a damper c beside it, moved by the wheel's outward push on it: its normal forces'
 * N sin(delta) and its creep forces' lateral part q. Over a step (implicit Euler)
 *     g(dr) = c (dr - dr0) / h + k dr - sum(N(dr) sin delta) - q = 0,
 * dr0 the last step's yield, N(dr) the contact's normal forces with the wheel where it is now and
 * the rail at dr (the lookup's outward offset). They fall as dr grows (g's slope at least
 * k + c/h) except where the contact lookup jumps between two minima of the gap (a gauge corner's
 * secondary point: Sum N sin delta can step by 30 kN within 0.02 um of dr, and rise between the
 * steps). Newton, then the secant, inside a bracket; one evaluation of the wheel per iteration; done
 * when |g| <= RAIL_FTOL, or when the bracket has closed on such a step (no root: counted as a jump,
 * ws_step_cost). q is ODE's from the last step (its implicit creep forces; the law's start-of-step
 * prediction differs). The contact joints then have the series stiffness of Hertz and the rail
 * along their normals, the rail's over a step being k + c/h (rail_cmp), so that within a step the
 * wheel meets as soft a rail as it will move (docs/track.md, "Lateral rail compliance"). */
#define RAIL_FTOL 300.0 /* N: the rail's force balance, 0.25 % of a wheel load */
#define RAIL_ITER 24

static int rail_solve(const ws_model *m, ws_data *d, int i, ws_wsc_state *st, const ws_track_frame *f, ws_wsc_result *r) {
    double q[2] = {0, 0};
    for (int side = 0; side < 2; side++)
        for (int j = 0; j < d->ncj[i][side]; j++) {
            double F[3], Fn = 0, Fl = 0;
            for (int a = 0; a < 3; a++) {
                F[a] = d->cfb[i][side][j].f1[a] + d->cext[i][side][j][a];
                Fn += F[a] * d->cnw[i][side][j][a];
            }
            for (int a = 0; a < 3; a++) Fl += (F[a] - Fn * d->cnw[i][side][j][a]) * f->l[a];
            q[side] -= (side == 0 ? 1.0 : -1.0) * Fl; /* the creep forces' push on the rail, outwards */
        }
    const double kc = m->rail_ky + m->rail_cy / m->h;
    double *dr = d->rail_dy[i], dr0[2] = {dr[0], dr[1]}; /* from where the last step left it */
    /* the first iterate extrapolates the last two steps' yields: on FRA-5 it puts 79 % of the first
       evaluations within RAIL_FTOL, against 39 % from the last yield (seed 1, 1 ms) */
    for (int side = 0; side < 2; side++) {
        dr[side] = 2.0 * dr0[side] - d->rail_dy_last[i][side];
        d->rail_dy_last[i][side] = dr0[side];
    }
    double lo[2] = {-INFINITY, -INFINITY}, hi[2] = {INFINITY, INFINITY}; /* g < 0 below lo, > 0 above hi */
    double xp[2] = {NAN, NAN}, gp[2] = {NAN, NAN}; /* the last iterate and its g */
    int rcs[2] = {WS_OK, WS_OK}, it = 0, jump[2] = {0, 0}, done[2] = {0, 0};
    for (;; it++) {
        /* a wheel whose rail has its balance keeps its evaluation: its rail stays, so a new one
           would give the same bits (ws_wsc_eval_wheel: the other wheel's points are kept) */
        for (int side = 0; side < 2; side++) st->rail_dy[side] = dr[side];
        if (it == 0) rcs[0] = rcs[1] = ws_wsc_eval(m->wsc, st, r);
        else
            for (int side = 0; side < 2; side++)
                if (!done[side]) rcs[side] = ws_wsc_eval_wheel(m->wsc, st, side, r);
        for (int side = 0; side < 2; side++) {
            if (done[side]) continue;
            if (d->timing) d->cost.contact_evals++;
            if (rcs[side] != WS_OK && rcs[side] != WS_WSC_CLAMPED) return rcs[side];
        }
        double nx[2] = {dr[0], dr[1]};
        for (int side = 0; side < 2; side++) {
            if (done[side]) continue;
            double push = 0, kl = 0, kn = 0;
            for (int k = 0; k < r->n[side]; k++) {
                const ws_wsc_point *c = &r->p[side][k];
                if (!(c->N > 0)) continue;
                const double sd = sin(c->delta);
                push += c->N * sd;
                kl += c->kn * sd * sd;
                kn += c->kn * fabs(sd);
            }
            const double g = m->rail_cy / m->h * (dr[side] - dr0[side]) + m->rail_ky * dr[side] - push - q[side];
            if (!isfinite(g)) {
                snprintf(d->err, sizeof d->err, "t = %.3f s: the rail's yield under wheelset %d (%s) is not finite",
                         d->t, i + 1, side == 0 ? "left" : "right");
                return WS_ERUN;
            }
            if (fabs(g) <= RAIL_FTOL) { done[side] = 1; continue; }
            if (g < 0) lo[side] = dr[side]; else hi[side] = dr[side];
            /* a bracket closed to what moves the forces by less than RAIL_FTOL, with no root in it:
               the lookup's jump between two minima; the rail stays at the bracket's end it has */
            if (isfinite(lo[side]) && isfinite(hi[side]) && (hi[side] - lo[side]) * (kn + kc) <= RAIL_FTOL) {
                done[side] = jump[side] = 1;
                continue;
            }
            /* Newton on the first iterate, then the secant (where the load passes between a wheel's
               two points, g is steeper than its points' stiffness says, and Newton's steps
               alternate about the root), never flatter than kc, and inside the bracket */
            double dg = kc + kl;
            if (isfinite(gp[side]) && dr[side] != xp[side]) {
                const double sc = (g - gp[side]) / (dr[side] - xp[side]);
                if (isfinite(sc)) dg = fmax(sc, kc);
            }
            xp[side] = dr[side];
            gp[side] = g;
            nx[side] = dr[side] - g / dg;
            if (!(nx[side] > lo[side] && nx[side] < hi[side]) && isfinite(lo[side]) && isfinite(hi[side]))
                nx[side] = 0.5 * (lo[side] + hi[side]);
        }
        if ((done[0] && done[1]) || it + 1 >= RAIL_ITER) break; /* the evaluation at dr stands: r, the joints and dr agree */
        dr[0] = nx[0];
        dr[1] = nx[1];
    }
    const int rc = rcs[0] != WS_OK ? rcs[0] : rcs[1];
    if (d->timing) {
        d->cost.rail_jumps += jump[0] || jump[1];
        d->cost.rail_unsolved += !(done[0] && done[1]);
    }
    return rc;
}

int ws_wheel_rail(const ws_model *m, ws_data *d, int i) {
    dBodyID w = d->body[WS_B_WHEELSET + i];
    const dReal *p = dBodyGetPosition(w), *R = dBodyGetRotation(w);
    const dReal *v = dBodyGetLinearVel(w), *om = dBodyGetAngularVel(w);
    double s, lat;
    ws_track_point tp;
    if (ws_track_project_from(&m->track, p[0], p[1], &d->tp_ws[i], &s, &lat, &tp) != WS_OK) {
        snprintf(d->err, sizeof d->err, "t = %.3f s: wheelset %d lost the track (projection failed)", d->t, i + 1);
        return WS_ERUN;
    }
    d->s_ws[i] = s;
    d->tp_ws[i] = tp; /* the design track's (before the irregularity below) */
    ws_track_frame f;
    ws_track_frame_of(&tp, &f);
    /* on irregular track the wheelset meets the rails' frame (moved, rolled and turned by the
       irregularity: ws_irr_apply) and each wheel its own rail's lateral position (the gauge) */
    double gauge_dev = 0.0;
    if (m->irr) {
        ws_irr_sample q;
        ws_irr_at(m->irr, s, &q);
        ws_irr_apply(&q, m->irr_base, &tp, &f);
        gauge_dev = q.v[WS_IRR_GAUGE];
    }
    double rel[3] = {p[0] - f.origin[0], p[1] - f.origin[1], p[2] - f.origin[2]};
    double axle[3] = {R[1], R[5], R[9]}; /* body y axis in the world */
    double vw[3] = {v[0], v[1], v[2]}, ww[3] = {om[0], om[1], om[2]};
    ws_wsc_state st = {
        .y = dot3(rel, f.l),
        .z = dot3(rel, f.n) - m->wagon.r0,
        .roll = asin(fmax(-1.0, fmin(1.0, dot3(axle, f.n)))),
        .yaw = atan2(-dot3(axle, f.t), dot3(axle, f.l)),
        .vx = dot3(vw, f.t),
        .vy = dot3(vw, f.l),
        .vz = dot3(vw, f.n),
        /* rates relative to the track frame, which turns at vx kappa and rolls at vx droll/ds */
        .wroll = dot3(ww, f.t) - dot3(vw, f.t) * tp.droll,
        .wyaw = dot3(ww, f.n) - dot3(vw, f.t) * tp.curvature,
        .spin = dot3(ww, axle),
        .gauge_dev = gauge_dev,
        .rail_dy = {0, 0},
        /* speculative points: a wheel lifted from the rail keeps its contact joint while within
           SPEC_GAP, so that a step in which it lands is resolved inside that step */
        .spec_gap = SPEC_GAP,
        .spec_N = 0.5 * (m->wagon.P_static[i][0] + m->wagon.P_static[i][1]),
    };
    ws_wsc_result *r = &d->wr[i];
    d->nwrow[i] = 0;
    int wrc;
    if (m->rail_ky > 0) wrc = rail_solve(m, d, i, &st, &f, r);
    else {
        wrc = ws_wsc_eval(m->wsc, &st, r);
        if (d->timing) d->cost.contact_evals += 2;
    } /* WS_WSC_CLAMPED: past the table's edge, approximate */
    if ((wrc != WS_OK && wrc != WS_WSC_CLAMPED) || fabs(st.y) > 0.03 || st.z > 0.05) {
        left_rail(m, d, i, s, &st, &f, r);
        return WS_ERUN;
    }
    /* a wheel without load: how far it has run unloaded; its largest contact angle under load */
    for (int side = 0; side < 2; side++) {
        int loaded = 0;
        double dl = 0;
        for (int k = 0; k < r->n[side]; k++)
            if (r->p[side][k].pen > 0 && r->p[side][k].N > 0) {
                loaded = 1;
                dl = fmax(dl, fabs(r->p[side][k].delta));
            }
        d->last_delta[i][side] = dl;
        if (dl > WS_FLANGE_ANGLE) { /* on its flange: remember where, its angle and its Q/P (last step's forces) */
            double F[3] = {0, 0, 0};
            for (int j = 0; j < d->ncj[i][side]; j++)
                for (int a = 0; a < 3; a++) F[a] += d->cfb[i][side][j].f1[a] + d->cext[i][side][j][a];
            const double P = dot3(F, f.n), Q = side == 0 ? -dot3(F, f.l) : dot3(F, f.l);
            if (s - d->flange_s[i][side] > WS_FLANGE_MEMORY) d->flange_qp[i][side] = 0;
            d->flange_s[i][side] = s;
            d->flange_delta[i][side] = dl;
            if (P > 0 && Q / P > d->flange_qp[i][side]) d->flange_qp[i][side] = Q / P;
        }
        if (loaded && d->lift_s[i][side] > 0) { /* a lift ended: remember it for the failure's cause */
            d->lift_len[i][side] = d->lift_s[i][side];
            d->lift_end[i][side] = s;
        }
        d->lift_s[i][side] = loaded ? 0.0 : d->lift_s[i][side] + fabs(st.vx) * m->h;
        if (d->lift_s[i][side] > WS_LIFT_DISTANCE) {
            d->fail_ws = i;
            d->fail_side = side;
            snprintf(d->cause, sizeof d->cause, "wheel lift");
            snprintf(d->err, sizeof d->err, "t = %.3f s, s = %.2f m: wheel lift: wheel %d%c carried no load over %.1f m (from s = %.1f m)",
                     d->t, s, i + 1, side == 0 ? 'L' : 'R', WS_LIFT_DISTANCE, s - WS_LIFT_DISTANCE);
            return WS_ERUN;
        }
    }
    /* both wheels on their flanges at once: the wheelset is wedged between the rails, where the
       gauge has closed to less than it needs (on design gauge its free play keeps one flange off).
       Compliant rails (track.rail_ky) spread under it; rigid ones cannot, so the contact forces
       grow without bound: the model's range ends there, and the run says so. */
    if (m->rail_ky == 0 && d->last_delta[i][0] > WS_FLANGE_ANGLE && d->last_delta[i][1] > WS_FLANGE_ANGLE) {
        d->fail_ws = i;
        d->fail_side = -1;
        snprintf(d->cause, sizeof d->cause, "gauge pinch");
        snprintf(d->err, sizeof d->err,
                 "t = %.3f s, s = %.2f m: gauge pinch: wheelset %d is on both flanges at once (%.0f and %.0f deg), the gauge "
                 "there %.1f mm from design: the wheelset does not fit between rigid rails (track.rail_ky = inf; give "
                 "it a stiffness, e.g. 32MN/m, for rails that spread: docs/track.md)",
                 d->t, s, i + 1, d->last_delta[i][0] * 180 / M_PI, d->last_delta[i][1] * 180 / M_PI, gauge_dev * 1e3);
        return WS_ERUN;
    }
    const double V = fmax(fabs(st.vx), 0.5);
    /* the axle's direction in the track frame (wheelset_contact.h), for the slope turn below: only
       where the track twists */
    double ax_t[3] = {0, 1, 0}, ctr = 1, str = 0; /* and the track's roll's cos and sin there */
    if (tp.droll != 0) {
        ax_t[0] = -sin(st.yaw);
        ax_t[1] = cos(st.yaw) * cos(st.roll);
        ax_t[2] = cos(st.yaw) * sin(st.roll);
        ctr = cos(tp.roll);
        str = sin(tp.roll);
    }
    const double mass = m->wagon.body[WS_B_WHEELSET + i].mass;
    for (int side = 0; side < 2; side++) {
        d->ncj[i][side] = 0;
        for (int k = 0; k < r->n[side]; k++) {
            const ws_wsc_point *c = &r->p[side][k];
            const int spec = !(c->pen > 0);
            if (!spec && !(c->N > 0)) continue;
            /* The contact point follows the rail's slope. A rail is a prism along its own
               direction, which is the track tangent only where the track does not twist: in a
               transition the cross-section point (yc, zc) moves along
               t (1 - kappa (yc cos roll - zc sin roll)) + roll' (yc n - zc l) per metre of track, so
               the outer rail climbs and the inner one falls (slope roll' yc: 4 mrad on a 20 m ramp
               of 156 mm). The rail normal is then tilted back by that slope, and on a wheel (a body
               of revolution) the point with that normal lies ahead of (or behind) the one the
               tables give, turned about the axle by theta (1.6 mm on the tread at 4 mrad). Without
               it, the wheel's material point there moves along the normal at vx roll' yc (0.08 m/s
               at 20 m/s) and ODE's velocity-level contact takes that for the wheel rising off the
               rail: its step h times that speed biases the penetration (80 um at 1 ms, as much as
               the static Hertz penetration) and the loads in the transition. */
            double cpos_[3], cn_[3], ct_[3], c2_[3];
            {
                double th = 0.0;
                if (tp.droll != 0) {
                    double yc = st.y + c->pos[1], zc = st.z + m->wagon.r0 + c->pos[2];
                    double kr = tp.droll / (1.0 - tp.curvature * (yc * ctr - zc * str));
                    double tr[3] = {1.0, -kr * zc, kr * yc}; /* the rail's direction (unnormalised) */
                    double an[3] = {ax_t[1] * c->n[2] - ax_t[2] * c->n[1], ax_t[2] * c->n[0] - ax_t[0] * c->n[2],
                                    ax_t[0] * c->n[1] - ax_t[1] * c->n[0]};
                        /* (a x n) . tr ~ cos(delta): near-vertical flanks (delta > 84 deg) are left
                       unturned, and the turn is at most 20 mrad (the steepest ramps give ~8) */
                    double den = dot3(an, tr);
                    if (fabs(den) > 0.1) th = fmax(-0.02, fmin(0.02, -dot3(c->n, tr) / den));
                }
                /* Rodrigues: v cos th + (a x v) sin th + a (a . v)(1 - cos th) */
                double cth = th == 0 ? 1.0 : cos(th), sth = th == 0 ? 0.0 : sin(th);
                const double *src[4] = {c->pos, c->n, c->t1, c->t2};
                double *dst[4] = {cpos_, cn_, ct_, c2_};
                for (int q = 0; q < 4; q++) {
                    const double *u = src[q];
                    if (th == 0) { memcpy(dst[q], u, 3 * sizeof *u); continue; }
                    double axv[3] = {ax_t[1] * u[2] - ax_t[2] * u[1], ax_t[2] * u[0] - ax_t[0] * u[2], ax_t[0] * u[1] - ax_t[1] * u[0]};
                    double av = dot3(ax_t, u);
                    for (int a = 0; a < 3; a++) dst[q][a] = u[a] * cth + axv[a] * sth + ax_t[a] * av * (1 - cth);
                }
            }
            /* track frame -> world: columns t, l, n */
            double pw[3], nw[3], t1[3], t2[3];
            for (int a = 0; a < 3; a++) {
                pw[a] = p[a] + f.t[a] * cpos_[0] + f.l[a] * cpos_[1] + f.n[a] * cpos_[2];
                nw[a] = f.t[a] * cn_[0] + f.l[a] * cn_[1] + f.n[a] * cn_[2];
                t1[a] = f.t[a] * ct_[0] + f.l[a] * ct_[1] + f.n[a] * ct_[2];
                t2[a] = f.t[a] * c2_[0] + f.l[a] * c2_[1] + f.n[a] * c2_[2];
            }
            /* Normal: ODE's soft contact gives the spring-damper F = kp (depth + h vn_end) +
               kd vn_end at the end of the step (vn the approach speed); with the Hertz secant
               kp = N/pen and depth = pen the force follows N + kp (pen_end - pen) (the secant, not
               the tangent 1.5 N/pen: a chord from the tangent to the predicted penetration was
               tried and makes flange impacts at 2 ms overshoot). A speculative point (a gap of
               -pen) takes F = kp (pen + h vn_end) + kd vn_end once it lands, kp the Hertz secant at
               the penetration predicted from its approach speed, at least that at a quarter of the
               reference load's penetration; ODE clamps a negative depth to zero, so it goes in as ODE's normal
               motion instead. Without these points a wheel that lifts for one step falls freely
               through the next (an unloaded wheel drops 0.4 mm in 2 ms, four times its static
               penetration) and bounces: seen as a period-2 oscillation of 0 / 230 kN at 2 ms. */
            dVector3 vp;
            dBodyGetPointVel(w, pw[0], pw[1], pw[2], vp);
            const double vn = -(vp[0] * nw[0] + vp[1] * nw[1] + vp[2] * nw[2]); /* approach speed, m/s */
            double kc, depth;
            /* compliant rails: the rail's spring along the normal in series with Hertz; the joint
               takes the pair's secant and their whole approach (its force N now) */
            /* sin(delta), exactly: the normal is (0, -sig sin delta, cos delta) (wheelset_contact.h) */
            const double sd = side == 0 ? -c->n[1] : c->n[1], crn = m->rail_cmp * sd * sd;
            const double kt = crn > 0 ? 1.0 / (1.0 / c->kn + crn) : c->kn; /* tangent (speculative: at the reference load) */
            if (!spec) {
                kc = crn > 0 ? c->N / (c->pen + crn * c->N) : c->N / c->pen;
                depth = crn > 0 ? c->pen + crn * c->N : c->pen;
            } else {
                /* the secant at the predicted penetration, not below a quarter of the reference
                   one (the prediction has the start-of-step speed only: an unloaded wheel gains
                   0.4 mm in a 2 ms step, and a near-zero stiffness would let it sink) */
                double pp = c->pen + m->h * vn, pref = c->pen_ref;
                kc = c->kn / 1.5 * sqrt(fmax(pp, 0.25 * pref) / pref);
                if (crn > 0) kc = 1.0 / (1.0 / kc + crn); /* landing, it yields the rail too */
                depth = c->pen;
            }
            /* damping on the tangent stiffness (a speculative point: at its own stiffness; its
               damper makes it take load when the step would close all but kd / (h kp + kd) of
               the gap, about 12 % at 2 ms; undamped, a 25 m/s run on 20 m transitions climbed out) */
            double cd = 2.0 * CONTACT_ZETA * sqrt((spec ? 1.5 * kc : fmax(kt, kc)) * 0.5 * mass);
            double erp, cfm;
            ws_ode_soft(m->h, kc, cd, &erp, &cfm);
            /* secant creep coefficients of the chosen law: Kalker's scaled by the law's saturation,
               the ratio of its force to the linear theory's (1 at small creepage; a speculative
               point: Kalker's at the reference load, bounded by mu times whatever load it takes) */
            double lx = c->f11 * c->xi, ly = c->f22 * c->eta + c->f23 * c->phi;
            double flin = sqrt(lx * lx + ly * ly), fl = sqrt(c->Fx * c->Fx + c->Fy * c->Fy);
            double sat = !spec && flin > 1e-9 * c->N ? fmin(1.0, fl / flin) : 1.0;
            double f1 = sat * c->f11, f2 = sat * c->f22;
            dContact ct;
            if (d->wheel_lcp) { /* its rows take mode, depth, motionN and the slips only (below) */
                ct.geom.depth = 0;
                ct.surface.motionN = 0;
            } else memset(&ct, 0, sizeof ct);
            ct.surface.mode = dContactFDir1 | dContactSlip1 | dContactSlip2 | dContactSoftERP | dContactSoftCFM | dContactApprox1;
            ct.surface.mu = m->mu;
            ct.surface.soft_erp = erp;
            ct.surface.soft_cfm = cfm;
            ct.surface.slip1 = ws_ode_creep_slip(V, f1);
            ct.surface.slip2 = ws_ode_creep_slip(V, f2);
            for (int a = 0; a < 3; a++) {
                ct.geom.pos[a] = pw[a];
                ct.geom.normal[a] = nw[a]; /* into the wheelset (body 1) */
                ct.fdir1[a] = t1[a];
            }
            ws_ode_gap(&ct, -depth, erp, m->h); /* a speculative point's gap as ODE's normal motion */
            if (d->wheel_lcp) { /* the joint's rows, for the wheelset's own solve (sim/wheel_lcp.c) */
                ws_wheel_row *wr = &d->wrow[i][d->nwrow[i]++];
                memcpy(wr->p, pw, sizeof pw);
                memcpy(wr->n, nw, sizeof nw);
                memcpy(wr->t1, t1, sizeof t1);
                /* as ODE's contact joint: erp/h times the depth, plus the normal motion */
                wr->c = 1.0 / m->h * erp * ct.geom.depth + ((ct.surface.mode & dContactMotionN) ? ct.surface.motionN : 0.0);
                wr->cfm = cfm;
                wr->slip1 = ct.surface.slip1;
                wr->slip2 = ct.surface.slip2;
                wr->fb = &d->cfb[i][side][d->ncj[i][side]];
            } else {
                dJointID j = dJointCreateContact(d->world, d->contacts, &ct);
                dJointAttach(j, w, 0);
                dJointSetFeedback(j, &d->cfb[i][side][d->ncj[i][side]]);
            }
            if (m->rail_ky > 0) memcpy(d->cnw[i][side][d->ncj[i][side]], nw, sizeof nw); /* for rail_solve's q */
            /* FDS gives -f1 xi and -f2 eta (implicitly); the law's force beyond that, chiefly the
               spin's lateral force (-f23 phi in linear theory), is applied explicitly at the point
               (none at a speculative point: it carries no load yet) */
            double ex = spec ? 0 : c->Fx + f1 * c->xi, ey = spec ? 0 : c->Fy + f2 * c->eta;
            double *ext = d->cext[i][side][d->ncj[i][side]];
            for (int a = 0; a < 3; a++) {
                d->cpos[i][side][d->ncj[i][side]][a] = cpos_[a];
                ext[a] = ex * t1[a] + ey * t2[a];
            }
            if (!spec) dBodyAddForceAtPos(w, ext[0], ext[1], ext[2], pw[0], pw[1], pw[2]);
            d->ncj[i][side]++;
            /* spin moment about the contact normal (explicit) */
            if (!spec) dBodyAddTorque(w, c->Mz * nw[0], c->Mz * nw[1], c->Mz * nw[2]);
            if (d->ncj[i][side] >= WS_WSC_MAX_POINTS) break;
        }
    }
    return WS_OK;
}
