/* A wheelset's contact rows, solved for the wheelset alone. The wheelsets hang on their side
 * frames by explicit forces only (the adapters), so in ODE each is an island of its own: one body
 * and its wheel-rail contact joints, which dWorldStep solved as a separate small Dantzig LCP, at
 * about 16 k instructions for its 9 rows, a quarter of the whole step. This makes the same rows
 * and the same problem and solves it here, in about a third of that, and steps the wheelset with
 * ODE's own integrator (integrate below): the wheelsets are disabled in ODE (ws_data_make), whose
 * dWorldStep steps the suspension alone. The rows are ODE's contact joint's (ode/src/joints/contact.cpp, step.cpp of ODE 0.16):
 * - per point the normal n (lo 0, hi inf) and the creep rows t1 and n x t1, bounded by
 *   +-mu N0 (dContactApprox1), N0 the normal forces solved without the creep rows (ODE's
 *   friction index: its Dantzig has its normal rows done when it reaches the first creep row);
 * - A = J M^-1 J' + diag(cfm) / h and b = c / h - J (M^-1 f + v / h), f the forces applied
 *   so far with gravity and ODE's implicit gyroscopic torque (Lacoursiere 2006, as dWorldStep);
 * - lambda solves A lambda = b + w with lambda within its bounds, w >= 0 at lo, w <= 0 at hi
 *   and w = 0 between. A is symmetric positive definite (every row has a CFM), so the solution is
 *   unique: it is the minimiser of lambda' A lambda / 2 - b' lambda on the box, found here by a
 *   primal active-set method (Nocedal & Wright, Numerical Optimization, 2nd ed., 16.5), which
 *   ends in a finite number of steps for a strictly convex problem.
 * The results agree with ODE's to rounding, not to the bit (another order of operations). */
#include <math.h>
#include <string.h>

#include "model.h"

#define WL_MAX (3 * 2 * WS_WSC_MAX_POINTS) /* rows of one wheelset */
#define WL_ITER (8 * WL_MAX)             /* active-set iterations, far beyond any case's (1-3) */
#define WL_TOL 1e-10                     /* a bounded row's wrong-signed w, relative to its terms' size */

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(double *r, const double *a, const double *b) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* L L' y = b for the Cholesky factor's lower triangle L (id: its diagonal's inverses): forward,
 * then back substitution. */
static void chol_subst(int n, double L[][WL_MAX], const double *id, const double *b, double *y) {
    for (int a = 0; a < n; a++) {
        double v = b[a];
        for (int k = 0; k < a; k++) v -= L[a][k] * y[k];
        y[a] = v * id[a];
    }
    for (int a = n - 1; a >= 0; a--) {
        double v = y[a];
        for (int k = a + 1; k < n; k++) v -= L[k][a] * y[k];
        y[a] = v * id[a];
    }
}

/* Solves A_FF y = r for the free rows idx[0..nf-1] by Cholesky; 0, or -1 if not positive definite. */
static int solve_free(int nf, const int *idx, double A[][WL_MAX], const double *r, double *y) {
    double L[WL_MAX][WL_MAX], id[WL_MAX]; /* the factor's lower triangle and its diagonal's inverses */
    for (int a = 0; a < nf; a++) {
        const double *Aa = A[idx[a]];
        for (int c = 0; c < a; c++) {
            double v = Aa[idx[c]];
            for (int k = 0; k < c; k++) v -= L[a][k] * L[c][k];
            L[a][c] = v * id[c];
        }
        double v = Aa[idx[a]];
        for (int k = 0; k < a; k++) v -= L[a][k] * L[a][k];
        if (!(v > 0)) return -1;
        L[a][a] = sqrt(v);
        id[a] = 1.0 / L[a][a];
    }
    chol_subst(nf, L, id, r, y);
    return 0;
}

/* Solves the leading k x k block: A_kk y = b_k by Cholesky; 0, or -1 if not positive definite.
 * The factor is formed right-looking (each finished column updates the rows below it along their
 * length: independent operations rather than a chain of dependent ones), which subtracts the same
 * products in the same order from each entry as the dot-product form. */
static int solve_lead(int k, double A[][WL_MAX], const double *b, double *y) {
    double L[WL_MAX][WL_MAX], id[WL_MAX], col[WL_MAX];
    /* the first column reads A itself (its update writes the first values of L: no copy of A) */
    if (!(A[0][0] > 0)) return -1;
    L[0][0] = sqrt(A[0][0]);
    id[0] = 1.0 / L[0][0];
    for (int a = 1; a < k; a++) col[a] = L[a][0] = A[a][0] * id[0];
    for (int a = 1; a < k; a++) {
        const double lac = col[a];
        for (int q = 1; q <= a; q++) L[a][q] = A[a][q] - lac * col[q];
    }
    for (int c = 1; c < k; c++) {
        const double v = L[c][c];
        if (!(v > 0)) return -1;
        L[c][c] = sqrt(v);
        id[c] = 1.0 / L[c][c];
        for (int a = c + 1; a < k; a++) col[a] = L[a][c] *= id[c];
        for (int a = c + 1; a < k; a++) {
            const double lac = col[a];
            double *La = L[a];
            for (int q = c + 1; q <= a; q++) La[q] -= lac * col[q];
        }
    }
    chol_subst(k, L, id, b, y);
    return 0;
}

/* The common case first: the leading k rows all free (within their bounds) at the solution of
 * A_kk y = b_k; then that is the solution (no row at a bound, so nothing to release). 1 when so
 * (x set, the rest 0), 0 when not, -1 on a factorisation failure. */
static int all_free(int n, int k, double A[][WL_MAX], const double *b, const double *lo, const double *hi, double *x) {
    double y[WL_MAX];
    for (int i = 0; i < k; i++)
        if (lo[i] == 0 && hi[i] == 0) return 0; /* a row fixed at 0: the general case */
    if (solve_lead(k, A, b, y)) return -1;
    for (int i = 0; i < k; i++)
        if (!(y[i] >= lo[i] && y[i] <= hi[i])) return 0;
    for (int i = 0; i < n; i++) x[i] = i < k ? y[i] : 0.0;
    return 1;
}

/* The box-constrained problem A x = b + w, lo <= x <= hi, over rows use[] (others stay at 0), from
 * x = 0 (lo <= 0 <= hi) with every row free. A row with lo = hi = 0 (a creep row of a point
 * without load) stays at 0, as in ODE. 0, or -1 (no convergence: does not happen for a positive
 * definite A). */
static int box_lcp(int n, double A[][WL_MAX], const double *b, const double *lo, const double *hi, const int *use,
                   double *x) {
    int st[WL_MAX]; /* 0 free, -1 at lo, +1 at hi, 2 out of the problem */
    int bnd[WL_MAX], nb = 0; /* the rows at a bound */
    for (int i = 0; i < n; i++) {
        x[i] = 0;
        st[i] = !use[i] || (lo[i] == 0 && hi[i] == 0) ? 2 : 0;
    }
    for (int it = 0; it < WL_ITER; it++) {
        int idx[WL_MAX], nf = 0;
        double r[WL_MAX], y[WL_MAX];
        for (int i = 0; i < n; i++)
            if (st[i] == 0) idx[nf++] = i;
        for (int a = 0; a < nf; a++) { /* r = b_F - A_FB x_B */
            double v = b[idx[a]];
            for (int q = 0; q < nb; q++) v -= A[idx[a]][bnd[q]] * x[bnd[q]];
            r[a] = v;
        }
        if (nf > 0 && solve_free(nf, idx, A, r, y)) return -1;
        /* step from x_F towards y, as far as the box allows */
        double alpha = 1.0;
        int block = -1, bside = 0;
        for (int a = 0; a < nf; a++) {
            const int i = idx[a];
            if (y[a] < lo[i]) {
                double t = (lo[i] - x[i]) / (y[a] - x[i]);
                if (t < alpha) { alpha = t; block = i; bside = -1; }
            } else if (y[a] > hi[i]) {
                double t = (hi[i] - x[i]) / (y[a] - x[i]);
                if (t < alpha) { alpha = t; block = i; bside = 1; }
            }
        }
        if (block >= 0) {
            for (int a = 0; a < nf; a++) x[idx[a]] += alpha * (y[a] - x[idx[a]]);
            st[block] = bside;
            x[block] = bside < 0 ? lo[block] : hi[block];
            bnd[nb++] = block;
            continue;
        }
        for (int a = 0; a < nf; a++) x[idx[a]] = y[a];
        /* at the subspace minimum: release the bounded row whose w has the wrong sign the most */
        int rel = -1;
        double worst = 0;
        for (int q = 0; q < nb; q++) {
            const int i = bnd[q];
            double w = -b[i], scale = fabs(b[i]);
            for (int j = 0; j < n; j++) { /* x is 0 on the rows out of the problem */
                w += A[i][j] * x[j];
                scale += fabs(A[i][j] * x[j]);
            }
            /* > 0: violated; beyond rounding (WL_TOL of its terms), so that a row at a bound
               with w = 0 is not released and caught again without end */
            const double v = st[i] == -1 ? -w : w;
            if (v > WL_TOL * scale && v > worst) { worst = v; rel = q; }
        }
        if (rel < 0) return 0;
        st[bnd[rel]] = 0;
        bnd[rel] = bnd[--nb];
    }
    return -1;
}

/* ODE's gyroscopic torque of a body in dWorldStep (step.cpp, Stage0: the implicit form of
 * Lacoursiere 2006), added to t. */
static void gyro_torque(dBodyID b, const dReal *Ib, double h, double t[3]) {
    const dReal *R = dBodyGetRotation(b), *w = dBodyGetAngularVel(b);
    dMatrix3 tmp = {0}, I = {0}, Itild = {0}, itInv = {0};
    dMultiply2_333(tmp, Ib, R);
    dMultiply0_333(I, R, tmp);
    dVector3 L;
    dMultiply0_331(L, I, w);
    dSetCrossMatrixMinus(Itild, L, 4);
    for (int k = 0; k < 12; k++) Itild[k] = Itild[k] * h + I[k];
    for (int k = 0; k < 3; k++) L[k] *= 1.0 / h;
    if (dInvertMatrix3(itInv, Itild) != 0) {
        dMultiply0_333(Itild, I, itInv);
        Itild[0] -= 1;
        Itild[5] -= 1;
        Itild[10] -= 1;
        dVector3 tau0;
        dMultiply0_331(tau0, Itild, L);
        for (int k = 0; k < 3; k++) t[k] += tau0[k];
    }
}

/* ODE's semi-implicit Euler step of a body without joints (ODE 0.16: step.cpp Stage4, util.cpp
 * dxStepBody): v += h/m f, w += I^-1 h t, x += h v, q += h dq(w, q), normalised (dBodySetQuaternion
 * normalises and sets R as dxStepBody does). f and t hold every force of the step, gravity and the
 * gyroscopic torque with them; the accumulators are emptied as ODE empties them. */
static void integrate(dBodyID b, double h, double im, const dReal *iI, const double f[3], const double t[3]) {
    const dReal *x = dBodyGetPosition(b), *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b);
    const dReal *q = dBodyGetQuaternion(b);
    dVector3 vn, wn, ang;
    const double him = h * im;
    for (int k = 0; k < 3; k++) {
        vn[k] = v[k] + f[k] * him;
        ang[k] = t[k] * h;
    }
    dMultiply0_331(wn, iI, ang);
    for (int k = 0; k < 3; k++) wn[k] += w[k];
    double xn[3];
    for (int k = 0; k < 3; k++) xn[k] = x[k] + h * vn[k];
    dQuaternion qn, dq;
    dDQfromW(dq, wn, q);
    for (int k = 0; k < 4; k++) qn[k] = q[k] + h * dq[k];
    dBodySetLinearVel(b, vn[0], vn[1], vn[2]);
    dBodySetAngularVel(b, wn[0], wn[1], wn[2]);
    dBodySetPosition(b, xn[0], xn[1], xn[2]);
    dBodySetQuaternion(b, qn);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
}

int ws_wheel_lcp(const ws_model *m, ws_data *d, int i) {
    const int nc = d->nwrow[i];
    dBodyID b = d->body[WS_B_WHEELSET + i];
    const double h = m->h, hr = 1.0 / h;
    const dReal *pos = dBodyGetPosition(b), *R = dBodyGetRotation(b);
    const dReal *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b);
    const dReal *fa = dBodyGetForce(b), *ta = dBodyGetTorque(b);
    /* the body's inverse mass and world inverse inertia, as dWorldStep forms them */
    const double im = d->ws_invmass[i];
    dMatrix3 tmp = {0}, iI = {0};
    dMultiply2_333(tmp, d->ws_invI[i], R);
    dMultiply0_333(iI, R, tmp);
    /* the forces of the step so far: those applied, gravity and the gyroscopic torque */
    dVector3 g;
    dWorldGetGravity(d->world, g);
    double f[3], t[3] = {ta[0], ta[1], ta[2]};
    for (int k = 0; k < 3; k++) f[k] = fa[k] + (g[k] != 0 ? d->ws_mass[i] * g[k] : 0.0);
    if (dBodyGetGyroscopicMode(b)) gyro_torque(b, d->ws_I[i], h, t);
    /* the free motion's rate: M^-1 f + v / h */
    double u[6];
    for (int k = 0; k < 3; k++) u[k] = f[k] * im + v[k] * hr;
    dMultiply0_331(u + 3, iI, t);
    for (int k = 0; k < 3; k++) u[3 + k] += w[k] * hr;
    if (nc == 0) { /* in the air: no rows, the body moves freely */
        integrate(b, h, im, iI, f, t);
        return WS_OK;
    }
    /* the rows: J (linear and angular parts), rhs, CFM, bounds; the normals first (0..nc-1), then
       each point's two creep rows (nc + 2c, nc + 2c + 1) */
    const int n = 3 * nc;
    double Jl[WL_MAX][3], Ja[WL_MAX][3], Mj[WL_MAX][3], rhs[WL_MAX], lo[WL_MAX], hi[WL_MAX];
    double A[WL_MAX][WL_MAX];
    int normal[WL_MAX], all[WL_MAX];
    for (int c = 0; c < nc; c++) {
        const ws_wheel_row *cr = &d->wrow[i][c];
        double c1[3], t2[3];
        for (int k = 0; k < 3; k++) c1[k] = cr->p[k] - pos[k];
        cross3(t2, cr->n, cr->t1);
        const double *dir[3] = {cr->n, cr->t1, t2};
        const int row[3] = {c, nc + 2 * c, nc + 2 * c + 1};
        const double cf[3] = {cr->cfm, cr->slip1, cr->slip2};
        for (int q = 0; q < 3; q++) {
            const int r = row[q];
            memcpy(Jl[r], dir[q], sizeof Jl[r]);
            cross3(Ja[r], c1, dir[q]);
            A[r][r] = cf[q] * hr; /* the CFM, per step as in ODE */
            normal[r] = q == 0;
            all[r] = 1;
            lo[r] = hi[r] = 0; /* the creep rows' are set after the normals */
        }
        rhs[c] = cr->c * hr;
        rhs[row[1]] = rhs[row[2]] = 0;
        hi[c] = INFINITY;
    }
    for (int r = 0; r < n; r++) {
        rhs[r] -= dot3(Jl[r], u) + dot3(Ja[r], u + 3);
        dMultiply0_331(Mj[r], iI, Ja[r]); /* iI is symmetric: (Ja' iI)' */
    }
    for (int r = 0; r < n; r++) {
        for (int s = 0; s < r; s++) A[r][s] = A[s][r] = im * dot3(Jl[r], Jl[s]) + dot3(Ja[r], Mj[s]);
        A[r][r] += im * dot3(Jl[r], Jl[r]) + dot3(Ja[r], Mj[r]);
    }
    /* the normal forces without creep, for the creep rows' bounds; then all rows */
    double x[WL_MAX];
    int rc = all_free(n, nc, A, rhs, lo, hi, x);
    if (rc < 0 || (rc == 0 && box_lcp(n, A, rhs, lo, hi, normal, x))) goto fail;
    for (int c = 0; c < nc; c++) {
        const double bound = fabs(m->mu * x[c]);
        for (int q = 0; q < 2; q++) {
            hi[nc + 2 * c + q] = bound;
            lo[nc + 2 * c + q] = -bound;
        }
    }
    rc = all_free(n, n, A, rhs, lo, hi, x);
    if (rc < 0 || (rc == 0 && box_lcp(n, A, rhs, lo, hi, all, x))) goto fail;
    /* the constraint force on the wheelset, and each point's (its joint feedback's f1, t1) */
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
    for (int c = 0; c < nc; c++) {
        dJointFeedback *fb = d->wrow[i][c].fb;
        memset(fb, 0, sizeof *fb);
        const int row[3] = {c, nc + 2 * c, nc + 2 * c + 1};
        for (int q = 0; q < 3; q++) {
            const int r = row[q];
            for (int k = 0; k < 3; k++) {
                fb->f1[k] += Jl[r][k] * x[r];
                fb->t1[k] += Ja[r][k] * x[r];
            }
        }
        for (int k = 0; k < 3; k++) {
            F[k] += fb->f1[k];
            T[k] += fb->t1[k];
        }
    }
    for (int k = 0; k < 3; k++) {
        f[k] += F[k];
        t[k] += T[k];
    }
    integrate(b, h, im, iI, f, t);
    return WS_OK;
fail:
    snprintf(d->err, sizeof d->err, "t = %.3f s: the contact solve of wheelset %d did not converge", d->t, i + 1);
    snprintf(d->cause, sizeof d->cause, "numerical divergence");
    return WS_ERUN;
}
