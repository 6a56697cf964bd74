/* The design track: sections, clothoid transitions, cant; the centre line at arc length s and its
 * inverse. Conventions and the expansion of the shorthand: include/wagonsim/track.h. */
#include <math.h>
#include <string.h>

#include "wagonsim/track.h"

/* 6-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun Table 25.4): nodes +-X, weights W. Exact
 * for polynomials up to degree 11; tests/test_track.c checks the nodes and weights. */
static const double GL_X[3] = {0.2386191860831969086305017, 0.6612093864662645136613996,
                               0.9324695142031520278123016};
static const double GL_W[3] = {0.4679139345726910473898703, 0.3607615730481386075698335,
                               0.1713244923791703450402961};

const char *ws_track_kind_name(int kind) {
    switch (kind) {
    case WS_SEC_TANGENT: return "tangent";
    case WS_SEC_TRANSITION: return "transition";
    case WS_SEC_CURVE: return "curve";
    default: return "?";
    }
}

/* sin(x)/x, accurate near 0. */
static double sinc(double x) {
    if (fabs(x) < 1e-4) return 1.0 - x * x / 6.0 * (1.0 - x * x / 20.0);
    return sin(x) / x;
}

/* Position and heading at local arc length u in a piece (0 <= u <= length; a little beyond is fine). */
static void piece_eval(const ws_track_piece *pc, double u, double *x, double *y, double *h) {
    *h = pc->h0 + u * (pc->k0 + 0.5 * pc->dk * u);
    if (pc->dk == 0.0) {
        /* Line or circle: the chord of length u * sinc(k u / 2) at the mean heading (exact). */
        double half = 0.5 * pc->k0 * u;
        double chord = u * sinc(half);
        double hm = pc->h0 + half;
        *x = pc->x0 + chord * cos(hm);
        *y = pc->y0 + chord * sin(hm);
        return;
    }
    /* Clothoid piece: integral of (cos, sin)(h0 + k0 v + dk v^2 / 2) dv over [0, u], a generalised
     * Fresnel integral, by 6-point Gauss-Legendre (the piece turns at most WS_TRACK_PIECE_TURN). */
    double hu = 0.5 * u, sx = 0.0, sy = 0.0;
    for (int j = 0; j < 3; j++) {
        for (int sg = -1; sg <= 1; sg += 2) {
            double v = hu * (1.0 + sg * GL_X[j]);
            double ph = pc->h0 + v * (pc->k0 + 0.5 * pc->dk * v);
            sx += GL_W[j] * cos(ph);
            sy += GL_W[j] * sin(ph);
        }
    }
    *x = pc->x0 + hu * sx;
    *y = pc->y0 + hu * sy;
}

static int sgn(double v) { return (v > 0) - (v < 0); }

int ws_track_build_sections(const ws_section_def *defs, int n, ws_track *out, ws_error *err) {
    memset(out, 0, sizeof *out);
    if (n <= 0) return ws_error_set(err, WS_EINPUT, "track: no sections (the total length is 0)");
    if (n > WS_TRACK_MAX_SECTIONS)
        return ws_error_set(err, WS_EINPUT, "track: %d sections, at most %d", n, WS_TRACK_MAX_SECTIONS);
    double prev_k = 0.0, prev_roll = 0.0; /* the track starts straight, without cant */
    double s0 = 0.0;
    for (int i = 0; i < n; i++) {
        const ws_section_def *d = &defs[i];
        ws_track_section *sec = &out->sections[i];
        const char *kn = ws_track_kind_name(d->kind);
        if (d->kind != WS_SEC_TANGENT && d->kind != WS_SEC_TRANSITION && d->kind != WS_SEC_CURVE)
            return ws_error_set(err, WS_EINPUT, "track.sections.%d: unknown section type %d", i, d->kind);
        if (!(isfinite(d->length) && d->length > 0))
            return ws_error_set(err, WS_EINPUT, "track.sections.%d (%s): length %g m must be finite and > 0", i, kn, d->length);
        if (!(d->radius > 0) || isnan(d->radius))
            return ws_error_set(err, WS_EINPUT, "track.sections.%d (%s): radius %g m must be > 0 (inf for straight)", i, kn, d->radius);
        if (!isfinite(d->cant) || fabs(d->cant) >= 0.5 * M_PI)
            return ws_error_set(err, WS_EINPUT, "track.sections.%d (%s): cant %g rad is not a plausible angle", i, kn, d->cant);
        if (d->direction != WS_DIR_LEFT && d->direction != WS_DIR_RIGHT)
            return ws_error_set(err, WS_EINPUT, "track.sections.%d (%s): direction must be left (+1) or right (-1), got %d", i, kn, d->direction);
        double k_end = isinf(d->radius) ? 0.0 : d->direction / d->radius;
        sec->kind = d->kind;
        sec->s0 = s0;
        sec->length = d->length;
        switch (d->kind) {
        case WS_SEC_TANGENT:
        case WS_SEC_CURVE:
            if (d->kind == WS_SEC_TANGENT && !isinf(d->radius))
                return ws_error_set(err, WS_EINPUT, "track.sections.%d (tangent): radius %g m; a tangent is straight (radius inf); use a curve", i, d->radius);
            if (d->kind == WS_SEC_CURVE && isinf(d->radius))
                return ws_error_set(err, WS_EINPUT, "track.sections.%d (curve): radius inf; a curve needs a finite radius (use a tangent)", i);
            sec->direction = d->direction;
            sec->k0 = sec->k1 = k_end;
            sec->cant0 = sec->cant1 = d->cant;
            sec->roll0 = sec->roll1 = -d->direction * d->cant + 0.0; /* + 0.0: no negative zero */
            if (fabs(sec->roll0 - prev_roll) > 1e-12)
                return ws_error_set(err, WS_EINPUT,
                                    "track.sections.%d (%s): cant %g rad (track roll %g rad) differs from %g rad at the end of the section before: "
                                    "cant cannot jump, put a transition between", i, kn, d->cant, sec->roll0, prev_roll);
            break;
        default: /* transition */
            if (prev_k * k_end < 0)
                return ws_error_set(err, WS_EINPUT,
                                    "track.sections.%d (transition): goes from a %s-hand curvature (R = %g m) straight to a %s-hand one (R = %g m); "
                                    "ramp to radius inf first (two transitions)", i, prev_k > 0 ? "left" : "right", 1 / fabs(prev_k),
                                    k_end > 0 ? "left" : "right", d->radius);
            sec->direction = k_end != 0 ? sgn(k_end) : (prev_k != 0 ? sgn(prev_k) : d->direction);
            sec->k0 = prev_k;
            sec->k1 = k_end;
            sec->roll0 = prev_roll;
            sec->roll1 = -sec->direction * d->cant + 0.0;
            sec->cant0 = -sec->direction * sec->roll0 + 0.0;
            sec->cant1 = d->cant;
            break;
        }
        /* Pieces: transitions are cut so that each turns at most WS_TRACK_PIECE_TURN. */
        int m = 1;
        if (d->kind == WS_SEC_TRANSITION) {
            double kmax = fmax(fabs(sec->k0), fabs(sec->k1));
            double turns = d->length * kmax / WS_TRACK_PIECE_TURN;
            if (turns > WS_TRACK_MAX_PIECES)
                return ws_error_set(err, WS_EINPUT, "track.sections.%d (transition): turns too far (%g rad) for the piece table", i, d->length * kmax);
            m = turns > 1 ? (int)ceil(turns) : 1;
        }
        if (out->npieces + m > WS_TRACK_MAX_PIECES)
            return ws_error_set(err, WS_EINPUT, "track.sections.%d: the transitions turn through too much in total (more than %d pieces of %g rad)",
                                i, WS_TRACK_MAX_PIECES, WS_TRACK_PIECE_TURN);
        sec->piece0 = out->npieces;
        sec->npieces = m;
        double dk = d->kind == WS_SEC_TRANSITION ? (sec->k1 - sec->k0) / d->length : 0.0;
        for (int j = 0; j < m; j++) {
            ws_track_piece *pc = &out->pieces[out->npieces++];
            /* Piece j starts at j L / m (no accumulated drift in s). */
            double a = d->length * j / m, b = d->length * (j + 1) / m;
            pc->s0 = s0 + a;
            pc->length = b - a;
            pc->k0 = sec->k0 + dk * a;
            pc->dk = dk;
            pc->kind = d->kind;
            pc->section = i;
        }
        prev_k = sec->k1;
        prev_roll = sec->roll1;
        s0 += d->length;
    }
    out->nsections = n;
    out->length = s0;
    /* Start poses: each piece starts where the one before ends (C0 and C1 by construction). */
    double x = 0, y = 0, h = 0;
    for (int j = 0; j < out->npieces; j++) {
        ws_track_piece *pc = &out->pieces[j];
        pc->x0 = x;
        pc->y0 = y;
        pc->h0 = h;
        piece_eval(pc, pc->length, &x, &y, &h);
    }
    for (int i = 0; i < n; i++) {
        ws_track_section *sec = &out->sections[i];
        const ws_track_piece *pc = &out->pieces[sec->piece0];
        sec->x0 = pc->x0;
        sec->y0 = pc->y0;
        sec->h0 = pc->h0;
    }
    out->x1 = x;
    out->y1 = y;
    out->h1 = h;
    return WS_OK;
}

void ws_track_def_of_scenario(const ws_scenario *s, ws_track_def *out) {
    memset(out, 0, sizeof *out);
    out->radius = s->radius;
    out->cant = s->cant;
    out->direction = s->direction;
    out->tangent_length = s->tangent_length;
    out->transition_length = s->transition_length;
    out->curve_length = s->curve_length;
    out->nsections = s->nsections;
    memcpy(out->sections, s->sections, sizeof out->sections);
}

int ws_track_build(const ws_track_def *s, ws_track *out, ws_error *err) {
    if (s->nsections > 0) return ws_track_build_sections(s->sections, s->nsections, out, err);
    ws_section_def d[5];
    int n = 0;
    double total = 2 * s->tangent_length + 2 * s->transition_length + s->curve_length;
    if (!isfinite(total) || s->tangent_length < 0 || s->transition_length < 0 || s->curve_length < 0)
        return ws_error_set(err, WS_EINPUT, "track: track.tangent, track.transition and track.curve must be finite and >= 0");
    if (!(total > 0))
        return ws_error_set(err, WS_EINPUT, "track: total length 0 (track.tangent, track.transition and track.curve are all 0)");
    int dir = s->direction;
    if (isinf(s->radius)) {
        if (s->cant != 0.0) return ws_error_set(err, WS_EINPUT, "track.cant: must be 0 on tangent track (radius inf)");
        d[n++] = (ws_section_def){WS_SEC_TANGENT, total, INFINITY, 0.0, dir};
        return ws_track_build_sections(d, n, out, err);
    }
    if (s->transition_length == 0 && s->cant != 0.0)
        return ws_error_set(err, WS_EINPUT, "track.transition: 0 m with track.cant = %g rad: the cant would jump; give a transition length", s->cant);
    if (s->curve_length == 0 && s->transition_length == 0)
        return ws_error_set(err, WS_EINPUT, "track.curve: 0 m with no transition: the curve of radius %g m has no length", s->radius);
    if (s->tangent_length > 0) d[n++] = (ws_section_def){WS_SEC_TANGENT, s->tangent_length, INFINITY, 0.0, dir};
    if (s->transition_length > 0) d[n++] = (ws_section_def){WS_SEC_TRANSITION, s->transition_length, s->radius, s->cant, dir};
    if (s->curve_length > 0) d[n++] = (ws_section_def){WS_SEC_CURVE, s->curve_length, s->radius, s->cant, dir};
    if (s->transition_length > 0) d[n++] = (ws_section_def){WS_SEC_TRANSITION, s->transition_length, INFINITY, 0.0, dir};
    if (s->tangent_length > 0) d[n++] = (ws_section_def){WS_SEC_TANGENT, s->tangent_length, INFINITY, 0.0, dir};
    return ws_track_build_sections(d, n, out, err);
}

void ws_track_at(const ws_track *t, double s, ws_track_point *p) {
    p->s = s;
    p->length = t->length;
    p->dcurvature = 0.0;
    p->droll = 0.0;
    if (!(s >= 0.0) || s > t->length) {
        /* Straight extension along the end tangent (NaN goes to the start side). */
        int before = !(s >= 0.0);
        const ws_track_section *sec = &t->sections[before ? 0 : t->nsections - 1];
        double h = before ? 0.0 : t->h1, u = before ? s : s - t->length;
        p->x = (before ? 0.0 : t->x1) + u * cos(h);
        p->y = (before ? 0.0 : t->y1) + u * sin(h);
        p->heading = h;
        p->curvature = 0.0;
        p->roll = before ? sec->roll0 : sec->roll1;
        p->cant = -sec->direction * p->roll + 0.0;
        p->dcant = 0.0;
        p->section = before ? 0 : t->nsections - 1;
        p->kind = WS_SEC_TANGENT;
        p->outside = before ? -1 : 1;
        return;
    }
    /* The last piece starting at or before s (binary search). */
    int lo = 0, hi = t->npieces - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (t->pieces[mid].s0 <= s) lo = mid;
        else hi = mid - 1;
    }
    const ws_track_piece *pc = &t->pieces[lo];
    const ws_track_section *sec = &t->sections[pc->section];
    double u = s - pc->s0;
    piece_eval(pc, u, &p->x, &p->y, &p->heading);
    p->curvature = pc->k0 + pc->dk * u;
    p->dcurvature = pc->dk;
    if (sec->kind == WS_SEC_TRANSITION) {
        p->droll = (sec->roll1 - sec->roll0) / sec->length;
        p->roll = sec->roll0 + p->droll * (s - sec->s0);
    } else {
        p->roll = sec->roll0;
    }
    p->cant = -sec->direction * p->roll + 0.0;
    p->dcant = -sec->direction * p->droll + 0.0;
    p->section = pc->section;
    p->kind = sec->kind;
    p->outside = 0;
}

void ws_track_frame_of(const ws_track_point *p, ws_track_frame *f) {
    double ch = cos(p->heading), sh = sin(p->heading), cr = cos(p->roll), sr = sin(p->roll);
    f->origin[0] = p->x;
    f->origin[1] = p->y;
    f->origin[2] = 0.0;
    f->t[0] = ch;
    f->t[1] = sh;
    f->t[2] = 0.0;
    f->l[0] = -sh * cr;
    f->l[1] = ch * cr;
    f->l[2] = sr;
    f->n[0] = sh * sr;
    f->n[1] = -ch * sr;
    f->n[2] = cr;
}

void ws_track_frame_at(const ws_track *t, double s, ws_track_frame *f) {
    ws_track_point p;
    ws_track_at(t, s, &p);
    ws_track_frame_of(&p, f);
}

int ws_track_project(const ws_track *t, double x, double y, double s_guess, double *s,
                     double *lateral) {
    return ws_track_project_at(t, x, y, s_guess, s, lateral, NULL);
}

/* Newton from s_guess; from (NULL or the point at s_guess) saves the first evaluation. */
static int project(const ws_track *t, double x, double y, double s_guess, const ws_track_point *from, double *s,
                   double *lateral, ws_track_point *tp) {
    if (!isfinite(x) || !isfinite(y) || !isfinite(s_guess)) return WS_EINPUT;
    double si = s_guess;
    ws_track_point p;
    /* Newton on f(s) = (P - C(s)) . T(s): f' = -(1 - k lat), so ds = along / (1 - k lat). */
    for (int it = 0; it < 60; it++) {
        if (it == 0 && from) p = *from;
        else ws_track_at(t, si, &p);
        double ch = cos(p.heading), sh = sin(p.heading);
        double dx = x - p.x, dy = y - p.y;
        double along = dx * ch + dy * sh, lat = -dx * sh + dy * ch;
        double den = 1.0 - p.curvature * lat;
        if (den < 0.1) den = 0.1; /* beyond 0.9 R towards the centre: damped, may not converge */
        double ds = along / den;
        if (p.curvature != 0.0) {
            double cap = 0.5 / fabs(p.curvature); /* at most half a radian of arc per step */
            if (ds > cap) ds = cap;
            if (ds < -cap) ds = -cap;
        }
        const double s0 = si;
        si += ds;
        if (fabs(ds) <= 1e-11 * (1.0 + fabs(si))) {
            /* the point at the converged si; where the step was below si's rounding (a tangent:
               Newton is exact there) it is the one just evaluated, bit for bit */
            if (si != s0 || (it == 0 && from)) {
                ws_track_at(t, si, &p);
                ch = cos(p.heading);
                sh = sin(p.heading);
            }
            *s = si;
            *lateral = -(x - p.x) * sh + (y - p.y) * ch;
            if (tp) *tp = p;
            return WS_OK;
        }
    }
    *s = si;
    *lateral = NAN;
    return WS_ERUN;
}

int ws_track_project_at(const ws_track *t, double x, double y, double s_guess, double *s, double *lateral,
                        ws_track_point *tp) {
    return project(t, x, y, s_guess, NULL, s, lateral, tp);
}

int ws_track_project_from(const ws_track *t, double x, double y, const ws_track_point *from, double *s, double *lateral,
                          ws_track_point *tp) {
    return project(t, x, y, from->s, from, s, lateral, tp);
}
