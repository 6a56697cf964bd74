/* Per-step wheelset contact: tables over (outward shift, outward roll), branch-matched bilinear
 * interpolation, Hertz from the precomputed shape, creepages, creep laws.
 * Conventions, table design and signs: include/wagonsim/wheelset_contact.h. */
#include "wagonsim/wheelset_contact.h"

#include <math.h>
#include <pthread.h>
#include <sys/mman.h>
#include <unistd.h>
#include <stdlib.h>
#include <string.h>

#include "contact/creep_internal.h"
#include "contact/geom_internal.h"
#include "contact/wsc_internal.h"
#include "wagonsim/creep.h"
#include "wagonsim/hertz.h"

/* Lateral crown radius given to a knife-edge rail so that Hertz has a finite contact (the knife is a
 * geometric idealisation; 0.3 m is the UIC60 crown). */
#define KNIFE_CROWN_RADIUS 0.3


/* F_HL, F_HR: the ridge (highest gap, m) between a minimum and the adjacent minimum in yw towards
 * the flange back (lower yw) and towards the field side; NaN where there is none. The ridge rule is
 * applied in eval from the interpolated branches (ridge_pen), so it needs no "infinite" value for
 * the deepest minimum that bilinear interpolation would ramp over a cell. RIDGE_EPS: the gap
 * difference over which two minima of one overlap region swap the deepest role (m). */
#define RIDGE_EPS 20e-6

/* Local exact refinement (ws_geom_refine) of the interpolated branches: it is blended in from a
 * contact angle of REFINE_D0 to REFINE_D1 (rad): below, on the tread, the table's error is
 * <= 0.2 um and the refinement would only cost time; above, on the gauge corner and the flange,
 * the table is 20-350 um off (docs/contact-validation.md). Only branches with an interpolated
 * gap + z below REFINE_MARGIN (m; above the largest measured table error) are refined, the others
 * cannot touch. The window is REFINE_HALF (m) either side of the interpolated position, cut at the
 * mid-points to the neighbouring branches so that two branches never converge on one minimum. */
#define REFINE_D0 (15.0 * M_PI / 180)
#define REFINE_D1 (25.0 * M_PI / 180)
#define REFINE_MARGIN 1e-3
#define REFINE_HALF 3e-3

/* A corner weight below which a branch's neighbours no longer cut its refinement window fully
 * (the cut moves out continuously as the neighbour fades: refine()). */
#define WCUT 0.25

/* Branches of one cell: the union of its four corners' minima (lookup). */
#define MAXB (4 * WS_GEOM_MAX_CONTACTS)


ws_wsc_params ws_wsc_default(void) {
    ws_wsc_params p;
    p.G = 82e9;
    p.nu = 0.28;
    p.E = 2 * p.G * (1 + p.nu);
    p.mu = 0.3;
    p.creep = WS_CREEP_FASTSIM;
    p.ymax = 0.012;
    p.dy = 1e-4;
    p.rollmax = 2e-3;
    p.droll = 1e-4;
    p.match_dist = 5e-3;
    p.vmin = 0.01;
    return p;
}

void ws_wsc_free(ws_wsc_model *m) {
    if (!m) return;
    ws_geom_free(m->g);
    free(m->t);
    free(m->R);
    free(m);
}

const ws_wsc_params *ws_wsc_get_params(const ws_wsc_model *m) { return &m->p; }
const ws_geom *ws_wsc_get_geom(const ws_wsc_model *m) { return m->g; }

/* The highest gap between wheel positions a < b (sampled at the geometry's scan step, the highest
 * sample refined by golden section): the ridge between two gap minima. */
static double ridge_between(const ws_geom *g, double u, double rho, double zc, double a, double b) {
    double step = g->def.scan_step;
    int n = (int)ceil((b - a) / step);
    if (n < 1) n = 1;
    double hmax = -INFINITY, smax = a;
    for (int i = 0; i <= n; i++) {
        double S = a + (b - a) * i / n, h = ws_geom_gap(g, 0, u, rho, zc, S);
        if (h > hmax) { hmax = h; smax = S; }
    }
    double lo = fmax(a, smax - step), hi = fmin(b, smax + step), kk = 0.5 * (sqrt(5.0) - 1);
    double x1 = hi - kk * (hi - lo), x2 = lo + kk * (hi - lo);
    double f1 = ws_geom_gap(g, 0, u, rho, zc, x1), f2 = ws_geom_gap(g, 0, u, rho, zc, x2);
    for (int it = 0; it < 40; it++) {
        if (f1 > f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - kk * (hi - lo); f1 = ws_geom_gap(g, 0, u, rho, zc, x1); }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + kk * (hi - lo); f2 = ws_geom_gap(g, 0, u, rho, zc, x2); }
    }
    return fmax(hmax, fmax(f1, f2));
}

/* The minimum of b that is minimum k of a (nearest in yw within match_dist, and k is its nearest
 * in a: mutual), or -1. Depends only on the two nodes, so both cells sharing the edge see it. */
static int match_edge(const node *a, int k, const node *b, double match_dist) {
    double yk = a->v[k][F_YW], dbest = match_dist;
    int l = -1;
    for (int t = 0; t < b->n; t++) {
        double dd = fabs(b->v[t][F_YW] - yk);
        if (dd <= dbest) { dbest = dd; l = t; }
    }
    if (l < 0) return -1;
    for (int t = 0; t < a->n; t++)
        if (t != k && fabs(a->v[t][F_YW] - b->v[l][F_YW]) < dbest) return -1;
    return l;
}

void *ws_big_calloc_(size_t n) {
    /* whole 2 MB pages, 2 MB aligned, let the kernel back the block with huge pages where it
       honours madvise (transparent_hugepage = madvise): one page fault per 2 MB instead of one per
       4 kB (a 5 MB table cost ~1300 faults, most of a cached load), and fewer TLB misses */
    const size_t huge = (size_t)2 << 20;
    if (n < huge / 2) return calloc(1, n ? n : 1);
    size_t whole = (n + huge - 1) / huge * huge;
    void *p = NULL;
    if (posix_memalign(&p, huge, whole)) return NULL;
#ifdef MADV_HUGEPAGE
    madvise(p, whole, MADV_HUGEPAGE);
#endif
    memset(p, 0, n);
    return p;
}

static int count_steps(double range, double step, int *n) {
    double k = range / step;
    if (!(fabs(k - floor(k + 0.5)) < 1e-6)) return -1;
    *n = 2 * (int)floor(k + 0.5) + 1;
    return 0;
}

/* Table building, shared out over threads: the rigid rolls R (every part takes every T-th shift),
 * then the nodes (every T-th roll row; a node needs R at its own shift only). Every value is computed
 * the same way whatever the thread count, so the tables are the same bits. */
typedef struct build_part {
    ws_wsc_model *m;
    int part, nparts, phase; /* phase 0: R, 1: nodes */
} build_part;

static void build_node(ws_wsc_model *m, int i, int j) {
    const ws_wsc_params *p = &m->p;
    double r0 = m->g->def.r0;
    double u = -p->ymax + i * p->dy, rho = m->R[i] - p->rollmax + j * p->droll;
    ws_wheel_contacts wc;
    ws_geom_wheel(m->g, 0, u, rho, r0, &wc);
    node *nd = &m->t[j * m->nu + i];
    nd->n = 0;
    for (int k = 0; k < wc.n; k++) {
        const ws_contact *c = &wc.c[k];
        double B = isfinite(c->kry) ? c->B : 0.5 * (c->kwy + 1.0 / KNIFE_CROWN_RADIUS);
        ws_hertz_shape_t sh;
        if (ws_hertz_shape(c->A, B, p->E, p->nu, &sh)) continue; /* concave: not a contact (A, B <= 0) */
        double *v = nd->v[nd->n++];
        v[F_GAP] = c->gap;
        v[F_DELTA] = c->delta;
        v[F_R] = c->r;
        v[F_YW] = c->yw;
        v[F_YR] = c->yr;
        v[F_A] = c->A;
        v[F_B] = B;
        v[F_CA] = sh.ca;
        v[F_CB] = sh.cb;
        v[F_CD] = sh.cd;
        ws_kalker_coeffs(sh.ca / sh.cb, p->nu, &v[F_C11]);
    }
    /* the ridges to the adjacent stored minima (in yw) */
    for (int k = 0; k < nd->n; k++) {
        double *v = nd->v[k];
        int lo = -1, hi = -1;
        for (int t = 0; t < nd->n; t++) {
            double yt = nd->v[t][F_YW];
            if (t == k) continue;
            if (yt < v[F_YW] && (lo < 0 || yt > nd->v[lo][F_YW])) lo = t;
            if (yt > v[F_YW] && (hi < 0 || yt < nd->v[hi][F_YW])) hi = t;
        }
        v[F_HL] = lo < 0 ? NAN : ridge_between(m->g, u, rho, r0, nd->v[lo][F_YW], v[F_YW]);
        v[F_HR] = hi < 0 ? NAN : ridge_between(m->g, u, rho, r0, v[F_YW], nd->v[hi][F_YW]);
    }
}

static void *build_run(void *arg) {
    const build_part *b = arg;
    ws_wsc_model *m = b->m;
    const ws_wsc_params *p = &m->p;
    if (b->phase == 0) {
        for (int i = b->part; i < m->nu; i += b->nparts) {
            ws_rigid rig;
            ws_error e2;
            m->R[i] = ws_geom_rigid(m->g, -p->ymax + i * p->dy, &rig, &e2) ? 0.0 : rig.roll;
        }
    } else {
        for (int j = b->part; j < m->nr; j += b->nparts)
            for (int i = 0; i < m->nu; i++) build_node(m, i, j);
    }
    return NULL;
}

#define BUILD_MAX_THREADS 8

static void build_parallel(ws_wsc_model *m) {
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    int T = ncpu < 1 ? 1 : ncpu > BUILD_MAX_THREADS ? BUILD_MAX_THREADS : (int)ncpu;
    for (int phase = 0; phase < 2; phase++) {
        build_part parts[BUILD_MAX_THREADS];
        pthread_t th[BUILD_MAX_THREADS];
        int started = 1;
        for (int k = 0; k < T; k++) parts[k] = (build_part){m, k, T, phase};
        for (int k = 1; k < T; k++) {
            if (pthread_create(&th[k], NULL, build_run, &parts[k])) break;
            started++;
        }
        build_run(&parts[0]);
        for (int k = 1; k < started; k++) pthread_join(th[k], NULL);
        for (int k = started; k < T; k++) build_run(&parts[k]); /* a thread that could not start: its share here */
    }
}

int ws_wsc_prepare_(const ws_profile *wheel, const ws_profile *rail, const ws_geom_def *geom,
                    const ws_wsc_params *p, ws_wsc_model **out, ws_error *err) {
    *out = NULL;
    const char *w = "wheelset contact";
    if (!(p->G > 0 && isfinite(p->G))) return ws_error_set(err, WS_EINPUT, "%s: G = %g Pa must be > 0", w, p->G);
    if (!(p->nu >= 0 && p->nu <= 0.5)) return ws_error_set(err, WS_EINPUT, "%s: nu = %g must be in 0 .. 0.5", w, p->nu);
    if (!(p->E > 0 && isfinite(p->E))) return ws_error_set(err, WS_EINPUT, "%s: E = %g Pa must be > 0", w, p->E);
    if (!(p->mu >= 0 && isfinite(p->mu))) return ws_error_set(err, WS_EINPUT, "%s: mu = %g must be >= 0", w, p->mu);
    if ((unsigned)p->creep > WS_CREEP_POLACH) return ws_error_set(err, WS_EINPUT, "%s: unknown creep method %d", w, p->creep);
    if (!(p->dy >= 1e-6 && p->dy <= 1e-3)) return ws_error_set(err, WS_EINPUT, "%s: dy = %g m must be 1e-6 .. 1e-3", w, p->dy);
    if (!(p->ymax >= p->dy && p->ymax <= 0.03)) return ws_error_set(err, WS_EINPUT, "%s: ymax = %g m must be dy .. 0.03", w, p->ymax);
    if (!(p->droll >= 1e-5 && p->droll <= 0.01)) return ws_error_set(err, WS_EINPUT, "%s: droll = %g rad must be 1e-5 .. 0.01", w, p->droll);
    if (!(p->rollmax >= p->droll && p->rollmax <= 0.1)) return ws_error_set(err, WS_EINPUT, "%s: rollmax = %g rad must be droll .. 0.1", w, p->rollmax);
    if (!(p->match_dist > 0 && p->match_dist < 0.02)) return ws_error_set(err, WS_EINPUT, "%s: match_dist = %g m must be in (0, 0.02)", w, p->match_dist);
    if (!(p->vmin > 0 && isfinite(p->vmin))) return ws_error_set(err, WS_EINPUT, "%s: vmin = %g m/s must be > 0", w, p->vmin);
    ws_wsc_model *m = calloc(1, sizeof *m);
    if (!m) return ws_error_set(err, WS_EINTERNAL, "out of memory");
    m->p = *p;
    if (count_steps(p->ymax, p->dy, &m->nu) || count_steps(p->rollmax, p->droll, &m->nr)) {
        free(m);
        return ws_error_set(err, WS_EINPUT, "%s: ymax/dy and rollmax/droll must be integers", w);
    }
    int rc = ws_geom_create(wheel, rail, geom, &m->g, err);
    if (rc) { free(m); return rc; }
    m->s0 = m->g->wheel_s0;
    m->t = ws_big_calloc_((size_t)m->nu * (size_t)m->nr * sizeof *m->t);
    m->R = calloc((size_t)m->nu, sizeof *m->R);
    if (!m->t || !m->R) { ws_wsc_free(m); return ws_error_set(err, WS_EINTERNAL, "out of memory"); }
    *out = m;
    return WS_OK;
}

void ws_wsc_fill_(ws_wsc_model *m) {
    const ws_wsc_params *p = &m->p;
    build_parallel(m);
    for (int j = 0; j < m->nr; j++)
        for (int i = 0; i < m->nu; i++) {
            node *nd = &m->t[j * m->nu + i];
            for (int k = 0; k < WS_GEOM_MAX_CONTACTS; k++) {
                nd->mu[k] = (signed char)(k < nd->n && i + 1 < m->nu ? match_edge(nd, k, nd + 1, p->match_dist) : -1);
                nd->mr[k] = (signed char)(k < nd->n && j + 1 < m->nr ? match_edge(nd, k, nd + m->nu, p->match_dist) : -1);
            }
        }
}

int ws_wsc_create(const ws_profile *wheel, const ws_profile *rail, const ws_geom_def *geom,
                  const ws_wsc_params *p, ws_wsc_model **out, ws_error *err) {
    int rc = ws_wsc_prepare_(wheel, rail, geom, p, out, err);
    if (!rc) ws_wsc_fill_(*out);
    return rc;
}

/* Interpolated branches of one wheel at outward shift u and outward roll rho: the union of the
 * cell's four corners' minima, grouped along the cell's edges by the precomputed matches (mu, mr;
 * a group never takes two minima of one node). A branch's fields are the bilinear weights' average
 * over the corners that have it, and its weight W (out) is the sum of those weights: its forces are
 * scaled by W, so a branch missing at a corner fades out towards it, and on a cell edge everything
 * depends on the edge's two nodes only (both cells sharing it agree: continuous in u and rho).
 * Returns the number of branches (W > 0) and sets *clamped when (u, rho) was outside the table. */
/* How far roll rho lies beyond the table's band at outward shift u (0 inside), rad. */
static double roll_excess(const ws_wsc_model *m, double u, double rho) {
    const ws_wsc_params *p = &m->p;
    double fu = fmin(fmax((u + p->ymax) / p->dy, 0.0), m->nu - 1.0);
    int i0 = (int)fu < m->nu - 1 ? (int)fu : m->nu - 2;
    double Ru = m->R[i0] + (fu - i0) * (m->R[i0 + 1] - m->R[i0]);
    double lo = Ru - p->rollmax, hi = lo + (m->nr - 1) * p->droll;
    return rho < lo ? rho - lo : rho > hi ? rho - hi : 0.0;
}

static int lookup(const ws_wsc_model *m, double u, double rho, double br[MAXB][NF], double W[MAXB], int *clamped) {
    const ws_wsc_params *p = &m->p;
    double fu = (u + p->ymax) / p->dy;
    if (fu < 0) { fu = 0; *clamped = 1; }
    if (fu > m->nu - 1) { fu = m->nu - 1; *clamped = 1; }
    int i0 = (int)fu < m->nu - 1 ? (int)fu : m->nu - 2;
    double Ru = m->R[i0] + (fu - i0) * (m->R[i0 + 1] - m->R[i0]); /* rigid roll, as the nodes see it */
    double fr = (rho - Ru + p->rollmax) / p->droll;
    if (fr < 0) { fr = 0; *clamped = 1; }
    if (fr > m->nr - 1) { fr = m->nr - 1; *clamped = 1; }
    int i = (int)fu, j = (int)fr;
    if (i > m->nu - 2) i = m->nu - 2;
    if (j > m->nr - 2) j = m->nr - 2;
    double tu = fu - i, tr = fr - j;
    const node *c[4] = {&m->t[j * m->nu + i], &m->t[j * m->nu + i + 1], &m->t[(j + 1) * m->nu + i],
                        &m->t[(j + 1) * m->nu + i + 1]};
    const double wt[4] = {(1 - tu) * (1 - tr), tu * (1 - tr), (1 - tu) * tr, tu * tr};
    /* union-find over the minima q * MAXC + t; mask: the corners a root's group has */
    enum { MC = WS_GEOM_MAX_CONTACTS };
    int par[MAXB], mask[MAXB];
    for (int q = 0; q < 4; q++)
        for (int t = 0; t < MC; t++) { par[q * MC + t] = q * MC + t; mask[q * MC + t] = 1 << q; }
    /* the cell's edges: (corner, its +u or +rho neighbour corner, which match) */
    static const int E[4][3] = {{0, 1, 0}, {2, 3, 0}, {0, 2, 1}, {1, 3, 1}};
    for (int e = 0; e < 4; e++) {
        const node *A = c[E[e][0]];
        for (int t = 0; t < A->n; t++) {
            int l = E[e][2] ? A->mr[t] : A->mu[t];
            if (l < 0) continue;
            int x = E[e][0] * MC + t, y = E[e][1] * MC + l;
            while (par[x] != x) x = par[x];
            while (par[y] != y) y = par[y];
            if (x == y || (mask[x] & mask[y])) continue;
            if (y < x) { int tmp = x; x = y; y = tmp; }
            par[y] = x;
            mask[x] |= mask[y];
        }
    }
    int nb = 0, slot[MAXB];
    double wh[MAXB][2]; /* weights of the corners with a ridge on each side */
    /* the weighted sums in a local array: it cannot alias the table, so the compiler vectorises
       the sums (br may, as far as it knows) */
    double sum[MAXB][NF];
    for (int q = 0; q < 4; q++)
        for (int t = 0; t < c[q]->n; t++) {
            int x = q * MC + t;
            while (par[x] != x) x = par[x];
            if (x == q * MC + t) {
                slot[x] = nb;
                W[nb] = wh[nb][0] = wh[nb][1] = 0;
                memset(sum[nb], 0, sizeof sum[nb]);
                nb++;
            }
            int k = slot[x];
            const double *v = c[q]->v[t];
            W[k] += wt[q];
            for (int f = 0; f < F_HL; f++) sum[k][f] += wt[q] * v[f];
            for (int sd = 0; sd < 2; sd++)
                if (!isnan(v[F_HL + sd])) { sum[k][F_HL + sd] += wt[q] * v[F_HL + sd]; wh[k][sd] += wt[q]; }
        }
    int n = 0;
    for (int k = 0; k < nb; k++) {
        if (!(W[k] > 1e-12)) continue;
        for (int f = 0; f < F_HL; f++) br[n][f] = sum[k][f] / W[k];
        for (int sd = 0; sd < 2; sd++) br[n][F_HL + sd] = wh[k][sd] > 0 ? sum[k][F_HL + sd] / wh[k][sd] : NAN;
        W[n++] = W[k];
    }
    return n;
}

/* The local exact refinement of the branches at outward shift u and roll rho (see REFINE_*): every
 * branch when z is NaN (the geometry at z = 0), else those whose interpolated gap + z is below
 * REFINE_MARGIN. Gap, position, contact angle, radius and rail position are blended from the
 * table's to ws_geom_refine's over the contact angle REFINE_D0..REFINE_D1: the exact lowest
 * minimum's, or where the surfaces interpenetrate the patch's means (ws_geom_refine); the shape
 * (A, B, Hertz and Kalker coefficients) and the ridge stay interpolated (they vary slowly). */
static void refine(const ws_wsc_model *m, double u, double rho, double z, double br[MAXB][NF], const double W[MAXB], int nb) {
    const ws_profile *wp = m->g->wheel;
    double yw[MAXB], cr = NAN, sr = NAN; /* cos, sin of the roll: once per wheel, when refined */
    for (int k = 0; k < nb; k++) yw[k] = br[k][F_YW];
    for (int k = 0; k < nb; k++) {
        double t = (fabs(br[k][F_DELTA]) - REFINE_D0) / (REFINE_D1 - REFINE_D0);
        if (!(t > 0)) continue;
        if (!isnan(z) && !(br[k][F_GAP] + z < REFINE_MARGIN)) continue;
        double w = t >= 1 ? 1 : t * t * (3 - 2 * t); /* smoothstep: the blend has a continuous slope */
        double lo = fmax(yw[k] - REFINE_HALF, wp->ymin), hi = fmin(yw[k] + REFINE_HALF, wp->ymax);
        for (int q = 0; q < nb; q++) {
            if (q == k) continue;
            /* a fading neighbour (W < WCUT) cuts the window less, down to not at all at W = 0 */
            double mid = 0.5 * (yw[q] + yw[k]), out = W[q] >= WCUT ? 0 : (1 - W[q] / WCUT) * 2 * REFINE_HALF;
            if (yw[q] < yw[k] && mid - out > lo) lo = mid - out;
            if (yw[q] > yw[k] && mid + out < hi) hi = mid + out;
        }
        ws_contact c;
        if (isnan(cr)) {
            cr = cos(rho);
            sr = sin(rho);
        }
        if (ws_geom_refine_lean_(m->g, 0, u, cr, sr, m->g->def.r0, z, lo, hi, &c) < 0) continue;
        double *v = br[k];
        v[F_GAP] += w * (c.gap - v[F_GAP]);
        v[F_YW] += w * (c.yw - v[F_YW]);
        v[F_DELTA] += w * (c.delta - v[F_DELTA]);
        v[F_R] += w * (c.r - v[F_R]);
        v[F_YR] += w * (c.yr - v[F_YR]);
    }
}

int ws_wsc_geometry(const ws_wsc_model *m, int side, double y, double roll, ws_wheel_contacts *out, double *weight) {
    double sig = side == 0 ? 1.0 : -1.0, br[MAXB][NF], W[MAXB];
    int clamped = 0, idx[MAXB];
    int nb = lookup(m, sig * y, sig * roll, br, W, &clamped);
    refine(m, sig * y, sig * roll, NAN, br, W, nb);
    /* the branches with the largest weights first */
    for (int k = 0; k < nb; k++) {
        int q = k;
        while (q > 0 && W[idx[q - 1]] < W[k]) { idx[q] = idx[q - 1]; q--; }
        idx[q] = k;
    }
    out->n = nb < WS_GEOM_MAX_CONTACTS ? nb : WS_GEOM_MAX_CONTACTS;
    for (int q = 0; q < out->n; q++) {
        const double *v = br[idx[q]];
        ws_contact *c = &out->c[q];
        memset(c, 0, sizeof *c);
        c->gap = v[F_GAP];
        c->delta = v[F_DELTA];
        c->gap_n = c->gap * cos(c->delta);
        c->r = v[F_R];
        c->yw = v[F_YW];
        c->yr = v[F_YR];
        c->A = v[F_A];
        c->B = v[F_B];
        if (weight) weight[q] = W[idx[q]];
    }
    return out->n;
}

/* The ridge rule on the interpolated branches: the vertical penetration P[k] of branch k at height
 * z. Its free penetration is p = -(g_k + z). For every other branch m (walking outwards in yw from
 * k), h = the highest ridge between them (the pairs' ridges: the larger of the two branches' facing
 * values, else the higher of the two gaps) and d = h - g_k, k's depth below it; m limits k to
 * min(p, d) + w max(0, p - d), w = the share of the deepest role: 1 when k is deeper than m by
 * RIDGE_EPS / 2 or more, 0 when shallower by as much, a smoothstep between (w_km + w_mk = 1), and
 * 1 - W_m (1 - w) for a fading m (W_m = 0 limits nothing). P = the smallest over m. Where the two
 * gaps cross, the penetration above the ridge passes from one point to the other over RIDGE_EPS of
 * gap difference instead of in a step, and the two together still carry p + d (the exact rule's
 * sum), so sinking always adds support. */
static void ridge_pen(double br[MAXB][NF], const double W[MAXB], int nb, double z, double P[MAXB]) {
    int ord[MAXB];
    for (int k = 0; k < nb; k++) {
        int q = k;
        while (q > 0 && br[ord[q - 1]][F_YW] > br[k][F_YW]) { ord[q] = ord[q - 1]; q--; }
        ord[q] = k;
    }
    for (int a = 0; a < nb; a++) {
        int k = ord[a];
        double gk = br[k][F_GAP], p = -(gk + z), best = p;
        for (int dir = -1; dir <= 1; dir += 2) {
            double h = gk;
            for (int b = a + dir, prev = k; b >= 0 && b < nb; prev = ord[b], b += dir) {
                int mm = ord[b];
                /* the pair (prev, mm): prev's ridge on mm's side and mm's ridge on prev's side */
                double h1 = br[prev][dir < 0 ? F_HL : F_HR], h2 = br[mm][dir < 0 ? F_HR : F_HL];
                double hp = isnan(h1) ? h2 : isnan(h2) ? h1 : fmax(h1, h2);
                if (isnan(hp)) hp = fmax(br[prev][F_GAP], br[mm][F_GAP]);
                if (hp > h) h = hp;
                double d = h - gk;
                if (!(p > d)) continue;
                double x = (br[mm][F_GAP] - gk) / RIDGE_EPS + 0.5;
                double w = x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x);
                w = 1 - W[mm] * (1 - w);
                double t = d + w * (p - d);
                if (t < best) best = t;
            }
        }
        P[k] = best;
    }
}

static void cross(const double a[3], const double b[3], double c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The wheelset's resultant F, M from its points' forces and positions. */
static void resultant(ws_wsc_result *r) {
    for (int k = 0; k < 3; k++) r->F[k] = r->M[k] = 0;
    for (int side = 0; side < 2; side++)
        for (int q = 0; q < r->n[side]; q++) {
            const ws_wsc_point *P = &r->p[side][q];
            double mom[3];
            cross(P->pos, P->F, mom);
            for (int k = 0; k < 3; k++) {
                r->F[k] += P->F[k];
                r->M[k] += mom[k] + P->Mz * P->n[k];
            }
        }
}

/* The wheels in the mask (bit 0 the left, bit 1 the right) afresh, the others' points kept from
   out; then the wheelset's resultant from both wheels' points, in the same order either way. out
   ends as if zeroed first: a wheel's points beyond its n are zeroed, every field of the others set. */
static int eval_wheels(const ws_wsc_model *m, int creep, const ws_wsc_state *s, int mask, ws_wsc_result *out) {
    const ws_wsc_params *p = &m->p;
    int clamped = 0;
    double cy = cos(s->yaw), sy = sin(s->yaw), cr = cos(s->roll), sr = sin(s->roll);
    const double ax[3] = {-sy, cy * cr, cy * sr};                 /* axle axis (towards the left wheel) */
    const double f[3] = {cy, sy, 0};                              /* forward direction of the wheels */
    double up[3];
    cross(f, ax, up);
    double nup = sqrt(dot(up, up));
    for (int k = 0; k < 3; k++) up[k] /= nup;
    const double w[3] = {s->spin * ax[0] + s->wroll, s->spin * ax[1], s->spin * ax[2] + s->wyaw};
    const double V = fabs(s->vx) > p->vmin ? fabs(s->vx) : p->vmin;
    const double tpsi = tan(s->yaw);
    for (int side = 0; side < 2; side++) {
        if (!(mask >> side & 1)) continue;
        double sig = side == 0 ? 1.0 : -1.0, br[MAXB][NF], W[MAXB];
        double u = sig * s->y, rho = sig * s->roll, z = s->z; /* outward shift and roll, height */
        const double off = 0.5 * s->gauge_dev + s->rail_dy[side]; /* this wheel's rail, outwards, m */
        if (off != 0) {
            /* each wheel meets its own rail: the outward shift relative to it. The two shifts are
               then no mirror images, and the wheelset's roll can leave this wheel's table band
               (around the symmetric pair's rigid roll R(u): near a contact jump R moves by mrad per
               0.1 mm); beyond the band the excess roll lifts the wheel by its arm s0: taken as a
               height at the band's edge (linear in the small angle; docs/track.md) */
            u -= off;
            double ex = roll_excess(m, u, rho);
            if (ex != 0) {
                rho -= ex;
                z += m->s0 * ex;
            }
        }
        int nb = lookup(m, u, rho, br, W, &clamped);
        refine(m, u, rho, z, br, W, nb);
        /* penetrating branches, deepest first (insertion into at most WS_WSC_MAX_POINTS slots).
           One overlap region is one contact: a secondary minimum counts by its depth below its
           ridge only (the ridge rule, wheelset_contact.h), so a minimum born inside a penetrating
           region starts at zero force. */
        int idx[MAXB], np = 0;
        double pen[MAXB], Nw[MAXB], cdel[MAXB]; /* cdel: cos(delta), for the point's frame too */
        ridge_pen(br, W, nb, z, pen);
        for (int k = 0; k < nb; k++) {
            cdel[k] = cos(br[k][F_DELTA]);
            pen[k] *= cdel[k];
            if (pen[k] > 0)
                Nw[k] = W[k] * (pen[k] / br[k][F_CD]) * sqrt(pen[k] / br[k][F_CD]); /* the branch's faded normal force */
            else if (pen[k] > -s->spec_gap && W[k] > 0 && s->spec_N > 0)
                Nw[k] = pen[k] - s->spec_gap; /* speculative: after every point in contact, nearest first */
            else
                continue;
            int q = np++;
            while (q > 0 && Nw[idx[q - 1]] < Nw[k]) { idx[q] = idx[q - 1]; q--; }
            idx[q] = k;
        }
        if (np > WS_WSC_MAX_POINTS) np = WS_WSC_MAX_POINTS;
        out->n[side] = np;
        if (np < WS_WSC_MAX_POINTS) memset(&out->p[side][np], 0, (WS_WSC_MAX_POINTS - np) * sizeof out->p[side][0]);
        for (int q = 0; q < np; q++) {
            const double *v = br[idx[q]], Wk = W[idx[q]];
            ws_wsc_point *P = &out->p[side][q];
            double d = v[F_DELTA], sd = sin(d), cd = cdel[idx[q]], r = v[F_R];
            P->pen = pen[idx[q]];
            P->delta = d;
            P->r = r;
            P->yw = v[F_YW];
            P->yr = v[F_YR];
            /* Hertz from the precomputed shape: pen = cd N^(2/3); a speculative point takes the
               shape it would have under spec_N, and no force */
            const int spec = !(P->pen > 0);
            double pr = spec ? cbrt(s->spec_N * s->spec_N) : P->pen / v[F_CD];
            double N = pr * sqrt(pr), N13 = sqrt(pr); /* (pen/c)^1.5 and its cube root */
            P->kn = 1.5 * N / (pr * v[F_CD]);
            P->pen_ref = spec ? pr * v[F_CD] : P->pen;
            if (spec) N = 0;
            P->N = N;
            P->a = v[F_CA] * N13;
            P->b = v[F_CB] * N13;
            /* contact frame */
            P->n[0] = 0; P->n[1] = -sig * sd; P->n[2] = cd;
            P->t1[0] = 1; P->t1[1] = 0; P->t1[2] = 0;
            P->t2[0] = 0; P->t2[1] = cd; P->t2[2] = sig * sd;
            /* contact point: circle centre on the axle, then the yaw lead (see the header) */
            double st = sig * tan(d) * tpsi;
            if (st > 1) st = 1;
            if (st < -1) st = -1;
            double ct = sqrt(1 - st * st), Y = sig * (m->s0 + v[F_YW]);
            for (int k = 0; k < 3; k++) P->pos[k] = Y * ax[k] + r * st * f[k] - r * ct * up[k];
            /* creepages: rigid slip of the wheel point relative to the (fixed) rail over V */
            double wxp[3];
            cross(w, P->pos, wxp);
            const double vc[3] = {s->vx + wxp[0], s->vy + wxp[1], s->vz + wxp[2]};
            P->xi = dot(vc, P->t1) / V;
            P->eta = dot(vc, P->t2) / V;
            P->phi = dot(w, P->n) / V;
            /* creep forces */
            ws_creep_in in = {.a = P->a, .b = P->b, .N = N, .mu = p->mu, .G = p->G, .nu = p->nu,
                              .xi = P->xi, .eta = P->eta, .phi = P->phi};
            const double *c = &v[F_C11];
            ws_creep_out co = {0};
            if (!spec) switch (creep) {
            case WS_CREEP_LINEAR: ws_creep_linear_(&in, c, &co); break;
            case WS_CREEP_SHE: ws_creep_she_(&in, c, &co); break;
            case WS_CREEP_POLACH: ws_creep_polach_(&in, c, &co); break;
            default: ws_fastsim_(&in, c, WS_FASTSIM_NX, WS_FASTSIM_NY, &co); break;
            }
            /* a branch missing at some corner of the cell is faded by its weight Wk (lookup):
               normal and creep forces, stiffness and creep coefficients scale with it; the
               ellipse a, b stays that of the branch's own Hertz contact */
            P->N = N *= Wk;
            P->kn *= Wk;
            P->Fx = co.Fx *= Wk;
            P->Fy = co.Fy *= Wk;
            P->Mz = co.Mz *= Wk;
            P->f11 = Wk * p->G * P->a * P->b * c[0];
            P->f22 = Wk * p->G * P->a * P->b * c[1];
            P->f23 = Wk * p->G * P->a * P->b * sqrt(P->a * P->b) * c[2];
            for (int k = 0; k < 3; k++) P->F[k] = N * P->n[k] + co.Fx * P->t1[k] + co.Fy * P->t2[k];
        }
    }
    resultant(out);
    return clamped ? WS_WSC_CLAMPED : WS_OK;
}


int ws_wsc_eval(const ws_wsc_model *m, const ws_wsc_state *s, ws_wsc_result *out) {
    return eval_wheels(m, m->p.creep, s, 3, out);
}

int ws_wsc_eval_law(const ws_wsc_model *m, int creep, const ws_wsc_state *s, ws_wsc_result *out) {
    return eval_wheels(m, creep, s, 3, out);
}

int ws_wsc_eval_wheel(const ws_wsc_model *m, const ws_wsc_state *s, int side, ws_wsc_result *out) {
    return eval_wheels(m, m->p.creep, s, 1 << (side != 0), out);
}
