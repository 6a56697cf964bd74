/* Contact geometry: rails placed on the track, the per-wheel gap minima, the rigid solution.
 * Frames and conventions: include/wagonsim/contact_geom.h. */
#include "wagonsim/contact_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "contact/cspline.h"
#include "contact/geom_internal.h"
#include "contact/profile_internal.h"

struct ws_geom_rail {
    ws_cspline s;   /* height h(s) of the inclined rail head, track frame, m */
    double ci, si;  /* cos and sin of the inclination (rail_coord) */
};

ws_geom_def ws_geom_default(void) {
    ws_geom_def d;
    d.gauge = 1.435;            /* standard gauge, m */
    d.gauge_depth = 0.014;      /* EN 13848-1: 14 mm below the running surface */
    d.inclination = atan(1.0 / 40);
    d.back_to_back = 1.360;     /* UIC 510-2 nominal, m */
    d.tape_offset = 0.070;      /* EN 13715: tape circle 70 mm from the flange back */
    d.r0 = 0.42;                /* 840 mm wheel */
    d.scan_step = 1e-4;
    d.merge_dist = 1e-3;
    d.two_point_tol = 1e-5;
    d.level = 0;
    return d;
}

void ws_geom_free(ws_geom *g) {
    if (!g) return;
    if (g->rp) {
        ws_cspline_free(&g->rp->s);
        free(g->rp);
    }
    free(g);
}

int ws_geom_create(const ws_profile *wheel, const ws_profile *rail, const ws_geom_def *def,
                   ws_geom **out, ws_error *err) {
    *out = NULL;
    if (!wheel || wheel->kind != WS_PROFILE_WHEEL) return ws_error_set(err, WS_EINPUT, "contact geometry: '%s' is not a wheel profile", wheel ? wheel->name : "(null)");
    if (!rail || rail->kind != WS_PROFILE_RAIL) return ws_error_set(err, WS_EINPUT, "contact geometry: '%s' is not a rail profile", rail ? rail->name : "(null)");
    if (!(def->gauge > 0.5 && def->gauge < 2.5)) return ws_error_set(err, WS_EINPUT, "contact geometry: gauge %g m out of range 0.5..2.5 m", def->gauge);
    if (!(fabs(def->inclination) < 0.2)) return ws_error_set(err, WS_EINPUT, "contact geometry: inclination %g rad out of range (|.| < 0.2)", def->inclination);
    if (!(def->back_to_back > 0.3 && def->back_to_back < def->gauge)) return ws_error_set(err, WS_EINPUT, "contact geometry: back-to-back %g m must be between 0.3 m and the gauge", def->back_to_back);
    if (!(def->r0 > 0.1 && def->r0 < 1.0)) return ws_error_set(err, WS_EINPUT, "contact geometry: wheel radius %g m out of range 0.1..1 m", def->r0);
    if (!(def->scan_step > 1e-6 && def->scan_step <= 1e-3)) return ws_error_set(err, WS_EINPUT, "contact geometry: scan step %g m out of range 1e-6..1e-3", def->scan_step);
    if (!(def->gauge_depth >= 0 && def->gauge_depth < 0.03) || !(def->tape_offset >= 0 && def->tape_offset < 0.2) ||
        !(def->merge_dist >= 0) || !(def->two_point_tol >= 0))
        return ws_error_set(err, WS_EINPUT, "contact geometry: gauge depth, tape offset, merge distance or tolerance out of range");
    ws_geom *g = calloc(1, sizeof *g);
    if (!g) return ws_error_set(err, WS_EINTERNAL, "out of memory");
    g->def = *def;
    g->wheel = wheel;
    g->rail = rail;
    g->wheel_s0 = def->back_to_back / 2 + def->tape_offset;
    g->knife_s = NAN;
    if (rail->shape == WS_SHAPE_KNIFE) {
        g->knife_s = def->gauge / 2;
        g->rail_smin = g->rail_smax = g->knife_s;
        *out = g;
        return WS_OK;
    }
    /* Incline the rail: rotate (y, h = -z) counter-clockwise by the inclination about the profile
     * origin, so that the crown rises outward; top of rail at h = 0; gauge point (innermost point at
     * gauge_depth below the top) at s = gauge/2. */
    int n = rail->n;
    double ca = cos(def->inclination), sa = sin(def->inclination);
    double *s = malloc((size_t)n * sizeof *s), *h = malloc((size_t)n * sizeof *h);
    g->rp = calloc(1, sizeof *g->rp);
    if (!s || !h || !g->rp) { free(s); free(h); ws_geom_free(g); return ws_error_set(err, WS_EINTERNAL, "out of memory"); }
    double htop = -INFINITY;
    int itop = 0;
    for (int i = 0; i < n; i++) {
        s[i] = rail->y[i] * ca + rail->z[i] * sa;
        h[i] = rail->y[i] * sa - rail->z[i] * ca;
        if (h[i] > htop) { htop = h[i]; itop = i; }
    }
    /* Keep the part that stays a function of s after the rotation: from the top outward while s
     * keeps increasing (a 1:20 flank inclined by 1:20 becomes vertical deep below the gauge point,
     * where no wheel reaches). */
    int i0 = itop, i1 = itop;
    while (i0 > 0 && s[i0 - 1] < s[i0]) i0--;
    while (i1 < n - 1 && s[i1 + 1] > s[i1]) i1++;
    n = i1 - i0 + 1;
    memmove(s, s + i0, (size_t)n * sizeof *s);
    memmove(h, h + i0, (size_t)n * sizeof *h);
    if (n < WS_PROFILE_MIN_POINTS) {
        free(s); free(h); ws_geom_free(g);
        return ws_error_set(err, WS_EINPUT, "%s: the inclined rail is not a function of the lateral coordinate", rail->name);
    }
    /* innermost crossing of h = htop - gauge_depth, by linear interpolation of the points */
    double hg = htop - def->gauge_depth, sg = NAN;
    for (int i = 1; i < n; i++)
        if ((h[i - 1] - hg) * (h[i] - hg) <= 0 && h[i] != h[i - 1]) {
            sg = s[i - 1] + (hg - h[i - 1]) * (s[i] - s[i - 1]) / (h[i] - h[i - 1]);
            break;
        }
    if (isnan(sg)) {
        free(s); free(h); ws_geom_free(g);
        return ws_error_set(err, WS_EINPUT, "%s: the rail head does not reach %g mm below its top (needed for the gauge)", rail->name, def->gauge_depth * 1e3);
    }
    g->rail_s0 = def->gauge / 2 - sg;
    g->rail_h0 = -htop;
    for (int i = 0; i < n; i++) {
        s[i] += g->rail_s0;
        h[i] += g->rail_h0;
    }
    g->rail_smin = s[0];
    g->rail_smax = s[n - 1];
    g->rp->ci = ca;
    g->rp->si = sa;
    int bad = ws_cspline_init(&g->rp->s, s, h, n);
    free(s);
    free(h);
    if (bad) { ws_geom_free(g); return ws_error_set(err, WS_EINTERNAL, "rail spline construction failed"); }
    *out = g;
    return WS_OK;
}

/* Rail height, slope and second derivative at outward position s (track frame); linear outside. */
static void rail_eval(const ws_geom *g, double s, double *h, double *dh, double *d2h) {
    const ws_cspline *sp = &g->rp->s;
    if (s < g->rail_smin || s > g->rail_smax) {
        double se = s < g->rail_smin ? g->rail_smin : g->rail_smax, he, d;
        ws_cspline_eval(sp, se, &he, &d, NULL);
        *h = he + d * (s - se);
        if (dh) *dh = d;
        if (d2h) *d2h = 0;
        return;
    }
    ws_cspline_eval(sp, s, h, dh, d2h);
}

/* Wheel profile point S of wheel `side` in the track frame: outward s, height z. */
typedef struct wpose { double sig, y, cphi, sphi, zc; } wpose;

/* ws_profile_eval, its table branch inline (the same spline and formulas: the same bits). */
static inline void wheel_profile(const ws_profile *p, double S, double *f, double *df, double *d2f) {
    if (p->shape == WS_SHAPE_TABLE && S >= p->ymin && S <= p->ymax) ws_cspline_eval(&p->sp->s, S, f, df, d2f);
    else ws_profile_eval(p, S, f, df, d2f);
}

static void wheel_point(const ws_geom *g, const wpose *w, double S, double *s, double *z, double *F, double *dF, double *d2F) {
    double f;
    wheel_profile(g->wheel, S, &f, dF, d2F);
    double Y = w->sig * (g->wheel_s0 + S), Z = -(g->def.r0 + f);
    double yt = w->y + Y * w->cphi - Z * w->sphi;
    *s = w->sig * yt;
    *z = w->zc + Y * w->sphi + Z * w->cphi;
    if (F) *F = f;
}

static double gap_at(const ws_geom *g, const wpose *w, double S) {
    double s, z, h;
    wheel_point(g, w, S, &s, &z, NULL, NULL, NULL);
    rail_eval(g, s, &h, NULL, NULL);
    return z - h;
}

/* The rail profile's own lateral coordinate of the rail point at outward s, height h (track frame). */
static double rail_coord(const ws_geom *g, double s, double h) {
    return (s - g->rail_s0) * g->rp->ci + (h - g->rail_h0) * g->rp->si;
}

/* Fills every field of c at wheel coordinate S (gap given). */
static void fill_contact(const ws_geom *g, const wpose *w, double S, ws_contact *c) {
    double s, z, F, dF, d2F;
    wheel_point(g, w, S, &s, &z, &F, &dF, &d2F);
    /* wheel curve in (outward s, z): ds/dS = cos(phi) + sig F' sin(phi), dz/dS = sig sin(phi) - F' cos(phi) */
    double dsdS = w->cphi + w->sig * dF * w->sphi, dzdS = w->sig * w->sphi - dF * w->cphi;
    double h, dh = 0, d2h = 0;
    if (isnan(g->knife_s)) {
        rail_eval(g, s, &h, &dh, &d2h);
        c->delta = atan(dh); /* at a gap minimum the rail and wheel tangents are parallel */
        c->kry = -d2h / ((1 + dh * dh) * sqrt(1 + dh * dh));
    } else {
        h = 0;
        c->delta = atan2(dzdS, dsdS); /* knife: the wheel's own tangent */
        c->kry = INFINITY;
    }
    c->gap = z - h;
    c->gap_n = c->gap * cos(c->delta);
    c->r = g->def.r0 + F;
    c->yw = S;
    c->yt = w->sig * s;
    c->zt = h;
    c->yr = isnan(g->knife_s) ? rail_coord(g, s, h) : 0;
    c->kwy = -d2F / ((1 + dF * dF) * sqrt(1 + dF * dF));        /* wheel surface bulging towards the rail: F'' < 0 */
    c->kwx = 1.0 / (c->r * sqrt(1 + dF * dF));    /* cos(delta_w)/r, tan(delta_w) = -F' */
    c->krx = 0;
    c->A = 0.5 * (c->kwx + c->krx);
    c->B = 0.5 * (c->kwy + c->kry);
}

/* Golden-section refinement of a gap minimum bracketed by [a, b]. */
static double refine_min(const ws_geom *g, const wpose *w, double a, double b) {
    const double k = 0.5 * (sqrt(5.0) - 1);
    double x1 = b - k * (b - a), x2 = a + k * (b - a);
    double f1 = gap_at(g, w, x1), f2 = gap_at(g, w, x2);
    for (int i = 0; i < 80 && b - a > 1e-11; i++) {
        if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - k * (b - a); f1 = gap_at(g, w, x1); }
        else { a = x1; x1 = x2; f1 = f2; x2 = a + k * (b - a); f2 = gap_at(g, w, x2); }
    }
    return 0.5 * (a + b);
}

static void sort_insert(ws_wheel_contacts *out, const ws_contact *c, double merge) {
    for (int i = 0; i < out->n; i++)
        if (fabs(out->c[i].yw - c->yw) < merge) {
            if (c->gap < out->c[i].gap) out->c[i] = *c;
            goto sort;
        }
    if (out->n < WS_GEOM_MAX_CONTACTS) out->c[out->n++] = *c;
    else if (c->gap < out->c[out->n - 1].gap) out->c[out->n - 1] = *c;
sort:
    for (int i = 1; i < out->n; i++)
        for (int j = i; j > 0 && out->c[j].gap < out->c[j - 1].gap; j--) {
            ws_contact t = out->c[j]; out->c[j] = out->c[j - 1]; out->c[j - 1] = t;
        }
}

int ws_geom_wheel(const ws_geom *g, int side, double y, double phi, double zc, ws_wheel_contacts *out) {
    wpose w = {side == 0 ? 1.0 : -1.0, y, cos(phi), sin(phi), zc};
    out->n = 0;
    const ws_profile *wp = g->wheel;
    if (!isnan(g->knife_s)) {
        /* knife edge: the one wheel point above the edge; s(S) is increasing, bisect */
        double a = wp->ymin, b = wp->ymax, s, z;
        for (int i = 0; i < 200 && b - a > 1e-13; i++) {
            double m = 0.5 * (a + b);
            wheel_point(g, &w, m, &s, &z, NULL, NULL, NULL);
            if (s < g->knife_s) a = m; else b = m;
        }
        fill_contact(g, &w, 0.5 * (a + b), &out->c[0]);
        out->n = 1;
        return 1;
    }
    double step = g->def.scan_step;
    int n = (int)floor((wp->ymax - wp->ymin) / step);
    double gm2 = gap_at(g, &w, wp->ymin), gm1 = gap_at(g, &w, wp->ymin + step);
    for (int i = 2; i <= n; i++) {
        double S = wp->ymin + i * step, g0 = gap_at(g, &w, S);
        if (gm1 <= gm2 && gm1 < g0) {
            ws_contact c;
            fill_contact(g, &w, refine_min(g, &w, S - 2 * step, S), &c);
            sort_insert(out, &c, g->def.merge_dist);
        }
        gm2 = gm1;
        gm1 = g0;
    }
    /* a minimum at an end of the profile (e.g. a plain cone) */
    double e0 = gap_at(g, &w, wp->ymin), e1 = gap_at(g, &w, wp->ymax);
    if (out->n == 0 || e0 < out->c[0].gap || e1 < out->c[0].gap) {
        ws_contact c;
        fill_contact(g, &w, e0 < e1 ? wp->ymin : wp->ymax, &c);
        sort_insert(out, &c, g->def.merge_dist);
    }
    return out->n;
}

double ws_geom_gap(const ws_geom *g, int side, double y, double phi, double zc, double S) {
    wpose w = {side == 0 ? 1.0 : -1.0, y, cos(phi), sin(phi), zc};
    if (!isnan(g->knife_s)) return INFINITY;
    return gap_at(g, &w, S);
}

/* Kik & Piotrowski's virtual penetration: the patch is the interpenetration of the surfaces brought
 * together by this share of the deepest penetration only (Piotrowski & Kik, VSD 46, 2008: about
 * 0.55, so that the patch's size matches Hertz's ellipse). */
#define KP_EPS 0.55

/* Projected Newton on g'(S) = 0 from S within [lo, hi], g = z_wheel(S) - h(s(S)), with (wheel_point)
 *   s' = cos(phi) + sig F' sin(phi), s'' = sig F'' sin(phi), z' = sig sin(phi) - F' cos(phi),
 *   z'' = -F'' cos(phi); g' = z' - h' s', g'' = z'' - h'' s'^2 - h' s''.
 * A step that would leave [lo, hi] stops at the bound; where g is not convex the step is a descent
 * step of a tenth of the bracket. Returns the steps taken. */
static int newton_min(const ws_geom *g, const wpose *w, double lo, double hi, double *S) {
    int it;
    for (it = 0; it < 8; it++) {
        double s, z, F, dF, d2F, h, dh, d2h;
        wheel_point(g, w, *S, &s, &z, &F, &dF, &d2F);
        rail_eval(g, s, &h, &dh, &d2h);
        double ds = w->cphi + w->sig * dF * w->sphi, d2s = w->sig * d2F * w->sphi;
        double dz = w->sig * w->sphi - dF * w->cphi, d2z = -d2F * w->cphi;
        double g1 = dz - dh * ds, g2 = d2z - d2h * ds * ds - dh * d2s;
        double step = g2 > 0 ? -g1 / g2 : (g1 > 0 ? -0.1 : 0.1) * (hi - lo);
        double Sn = *S + step;
        Sn = Sn > lo ? Sn : lo; /* fmax, then fmin (a NaN goes to lo, as with them) */
        Sn = Sn < hi ? Sn : hi;
        const double d = fabs(Sn - *S);
        *S = Sn;
        if (d < 1e-10) break;
    }
    return it;
}

/* ws_geom_refine and ws_geom_refine_lean_: lean fills only what the per-step lookup takes (gap, yw,
 * delta, r, yr; yt, zt), and computes delta and yr once only, from the patch where there is one. */
static int refine_at(const ws_geom *g, const wpose *wp, double z, double lo, double hi, ws_contact *out, int lean) {
    if (!isnan(g->knife_s) || !(lo < hi)) return -1;
    const wpose w = *wp;
    /* the window sampled at points tied to its bounds (they move with it, so every sum below is
     * continuous in the pose); the lowest sample's bracket holds the lowest minimum */
    enum { NS = WS_GEOM_REFINE_SAMPLES };
    double S[NS], gp[NS], sp[NS], hp[NS], dh[NS], F[NS];
    int best = 0;
    for (int i = 0; i < NS; i++) {
        S[i] = lo + (hi - lo) * i / (NS - 1);
        double zw;
        wheel_point(g, &w, S[i], &sp[i], &zw, &F[i], NULL, NULL);
        rail_eval(g, sp[i], &hp[i], &dh[i], NULL);
        gp[i] = zw - hp[i];
        if (gp[i] < gp[best]) best = i;
    }
    double Sm = S[best];
    int it = newton_min(g, &w, S[best > 0 ? best - 1 : 0], S[best < NS - 1 ? best + 1 : NS - 1], &Sm);
    double ms = 0, mh = 0, mdh = 0; /* the minimum's rail point and slope (lean) */
    if (lean) { /* fill_contact's gap, yw, r, yt, zt (the same formulas) */
        double zm, Fm;
        wheel_point(g, &w, Sm, &ms, &zm, &Fm, NULL, NULL);
        rail_eval(g, ms, &mh, &mdh, NULL);
        out->gap = zm - mh;
        out->r = g->def.r0 + Fm;
        out->yw = Sm;
        out->yt = w.sig * ms;
        out->zt = mh;
    } else fill_contact(g, &w, Sm, out);
    int patch = !isnan(z) && out->gap + z < 0;
    /* Penetrating: where the surfaces are nearly conformal (the gauge corner against the flange
     * root: the gap varies by a few um over mm, with several shallow minima and the um-deep kinks
     * of S1002's section joints) the interpenetration spans many samples. The contact's position,
     * radius and rail point are then the load-weighted means over it, and its angle the direction
     * of the resultant, after Kik & Piotrowski (Proc. 2nd Mini Conf. Contact Mechanics, Budapest,
     * 1996; Piotrowski & Kik, VSD 46, 2008): a strip's load is linear in its interpenetration
     * (the semi-elliptic pressure integrated along the rolling direction), taken over the virtual
     * penetration, KP_EPS of the deepest. Each sample's weight is capped by the lowest one between
     * it and the lowest sample, so an interpenetration beyond a ridge joins as the ridge sinks, not
     * at once. The gap (the penetration for Hertz) stays the lowest minimum's. A patch too small to
     * hold a sample keeps the exact minimum. */
    double W = 0, sS = 0, sF = 0, ss = 0, sh = 0, sn = 0, sc = 0;
    if (patch) {
        const double pm = -(out->gap + z), cut = (1 - KP_EPS) * pm;
        double wt[NS];
        for (int dir = -1; dir <= 1; dir += 2) {
            double cap = INFINITY;
            for (int i = best; i >= 0 && i < NS; i += dir) {
                const double e = -(gp[i] + z) - cut;
                cap = e < cap ? e : cap; /* fmin and fmax (cap is never NaN; a NaN e is skipped) */
                wt[i] = cap > 0 ? cap : 0;
            }
        }
        for (int i = 0; i < NS; i++) {
            const double wi = wt[i];
            if (!(wi > 0)) continue;
            const double c = 1 / sqrt(1 + dh[i] * dh[i]);
            W += wi;
            sS += wi * S[i];
            sF += wi * F[i];
            ss += wi * sp[i];
            sh += wi * hp[i];
            sn += wi * dh[i] * c;
            sc += wi * c;
        }
    }
    if (!(W > 0)) {
        if (lean) {
            out->delta = atan(mdh);
            out->yr = rail_coord(g, ms, mh);
        }
        return it;
    }
    ms = ss / W;
    mh = sh / W;
    out->yw = sS / W;
    out->r = g->def.r0 + sF / W;
    out->yt = w.sig * ms;
    out->zt = mh;
    out->yr = rail_coord(g, ms, mh);
    out->delta = atan2(sn, sc);
    if (!lean) out->gap_n = out->gap * cos(out->delta);
    return it;
}

int ws_geom_refine(const ws_geom *g, int side, double y, double phi, double zc, double z, double lo, double hi,
                   ws_contact *out) {
    const wpose w = {side == 0 ? 1.0 : -1.0, y, cos(phi), sin(phi), zc};
    return refine_at(g, &w, z, lo, hi, out, 0);
}

int ws_geom_refine_lean_(const ws_geom *g, int side, double y, double cphi, double sphi, double zc, double z, double lo,
                         double hi, ws_contact *out) {
    const wpose w = {side == 0 ? 1.0 : -1.0, y, cphi, sphi, zc};
    return refine_at(g, &w, z, lo, hi, out, 1);
}

/* Lowest gap of each wheel at height zc = 0; the rigid solution makes them equal. */
static double gap_diff(const ws_geom *g, double y, double phi, ws_wheel_contacts *L, ws_wheel_contacts *R) {
    ws_geom_wheel(g, 0, y, phi, 0, L);
    ws_geom_wheel(g, 1, y, phi, 0, R);
    return L->c[0].gap - R->c[0].gap;
}

static int rigid_fill(const ws_geom *g, double y, double phi, double zc, ws_rigid *out);

int ws_geom_rigid(const ws_geom *g, double y, ws_rigid *out, ws_error *err) {
    /* Raising the axle moves every wheel point up by the same amount, so zc drops out: find the
     * roll phi at which both wheels' lowest gaps are equal (f increases with phi: rolling raises
     * the left wheel), then zc = -gap. Illinois false position on a bracket. */
    ws_wheel_contacts L, R;
    if (g->def.level) { /* held level: the lower wheel touches, the other keeps its gap */
        gap_diff(g, y, 0.0, &L, &R);
        return rigid_fill(g, y, 0.0, -fmin(L.c[0].gap, R.c[0].gap), out);
    }
    double a = -0.05, b = 0.05;
    double fa = gap_diff(g, y, a, &L, &R), fb = gap_diff(g, y, b, &L, &R);
    if (!(fa < 0 && fb > 0))
        return ws_error_set(err, WS_ERUN, "rigid contact at y = %.3f mm: no roll angle within +-0.05 rad brings both wheels onto the rails", y * 1e3);
    double phi = 0, f;
    int side = 0;
    for (int it = 0; it < 200; it++) {
        phi = (a * fb - b * fa) / (fb - fa);
        f = gap_diff(g, y, phi, &L, &R);
        if (fabs(f) < 1e-13 || b - a < 1e-14) break;
        if ((f < 0) == (fa < 0)) { a = phi; fa = f; if (side == -1) fb *= 0.5; side = -1; }
        else { b = phi; fb = f; if (side == 1) fa *= 0.5; side = 1; }
    }
    gap_diff(g, y, phi, &L, &R);
    return rigid_fill(g, y, phi, -L.c[0].gap, out);
}

/* The rigid solution's contacts at roll phi and axle height zc. */
static int rigid_fill(const ws_geom *g, double y, double phi, double zc, ws_rigid *out) {
    ws_wheel_contacts L, R;
    out->y = y;
    out->roll = phi;
    out->zc = zc;
    ws_wheel_contacts *W[2] = {&L, &R};
    for (int k = 0; k < 2; k++) {
        ws_geom_wheel(g, k, y, phi, out->zc, W[k]);
        out->s[k].c = W[k]->c[0];
        out->s[k].gap2 = W[k]->n > 1 ? W[k]->c[1].gap : INFINITY;
        out->s[k].yw2 = W[k]->n > 1 ? W[k]->c[1].yw : NAN;
        out->s[k].delta2 = W[k]->n > 1 ? W[k]->c[1].delta : NAN;
    }
    out->dr = out->s[0].c.r - out->s[1].c.r;
    return WS_OK;
}

/* Contact lead. A body of revolution touches a straight rail edge (along x) where its surface
 * normal is perpendicular to x. On the wheel circle of radius r at angle theta from the lowest
 * point, the normal has the axial component sin(delta) and the radial component cos(delta); after
 * a yaw psi its x component is cos(psi) sin(theta) cos(delta) - sin(psi) sin(delta) (sign of the
 * axial part for the left wheel, flange inward), zero for sin(theta) = tan(delta) tan(psi): the
 * point lies x = r sin(theta) = r tan(delta) tan(psi) ahead of the axle. This is the classical
 * flange-contact lead (e.g. Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, ch. 2; Iwnicki
 * (ed.), Handbook of Railway Vehicle Dynamics, 2006, ch. 4: x ~ r0 tan(delta) psi). Mirrored for
 * the right wheel. */
double ws_geom_contact_lead(int side, double r, double delta, double psi) {
    double sn = (side == 0 ? 1.0 : -1.0) * tan(delta) * tan(psi);
    if (sn > 1) sn = 1;
    if (sn < -1) sn = -1;
    return r * sn;
}
