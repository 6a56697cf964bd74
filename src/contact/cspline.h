/* Private to src/contact: a natural cubic spline that GSL builds (gsl_interp_cspline) and that is
 * evaluated here, value and both derivatives in one call. GSL's gsl_spline_eval, _deriv and _deriv2
 * each search the knots and rebuild the interval's coefficients; the profiles are evaluated
 * millions of times while the contact tables are built and in every step's flange refinement. The
 * coefficients and the formulas are GSL's (b, c, d of its cspline), so the results are the same bits. */
#ifndef WS_CONTACT_CSPLINE_H
#define WS_CONTACT_CSPLINE_H

typedef struct ws_cspline {
    int n;                /* knots */
    double *x, *y;        /* knots (increasing) and values, own copies */
    double *b, *c, *d;    /* per interval i (n - 1): y + t (b + t (c + t d)), t = x - x[i] */
    int nbin;             /* uniform bins over [x[0], x[n-1]] for the interval search */
    double bin0, binw;    /* the first bin's start and the bins' width, m */
    double binv;          /* 1 / binw, 1/m */
    int *bin;             /* nbin + 1: the interval of each bin's start (x[i] <= x0 + k w) */
} ws_cspline;

/* Builds the natural cubic spline through (x, y) (n >= 3, x strictly increasing). Returns 0, or -1
   when GSL refuses the data or memory runs out (s is then empty; ws_cspline_free is safe). */
int ws_cspline_init(ws_cspline *s, const double *x, const double *y, int n);
void ws_cspline_free(ws_cspline *s);

/* Value and derivatives at x in [x[0], x[n-1]] (df, d2f may be NULL). The interval is the one
   GSL's binary search finds (x[i] <= x < x[i + 1], the last one from x[n-1] on), found from its
   uniform bin and a walk of a knot or two: the same interval, so the same bits, in O(1). Inline:
   the contact refinement evaluates both profiles about 30 times per wheel and step, and the call
   (through ws_profile_eval, and its NULL checks) was a fifth of each evaluation. */
static inline int ws_cspline_interval_(const ws_cspline *s, double x) {
    int lo;
    double u = (x - s->bin0) * s->binv;
    if (u >= 0 && u <= s->nbin) lo = s->bin[(int)u];
    else if (u < 0) lo = 0;
    else if (u > s->nbin) lo = s->n - 2;
    else return s->n - 2; /* NaN: where the binary search ends (x[i] > x is never true) */
    /* the bin's interval is exact up to the rounding of u: walk to x[lo] <= x < x[lo + 1] */
    while (lo > 0 && s->x[lo] > x) lo--;
    while (lo < s->n - 2 && s->x[lo + 1] <= x) lo++;
    return lo;
}

static inline void ws_cspline_eval(const ws_cspline *s, double x, double *f, double *df, double *d2f) {
    int lo = ws_cspline_interval_(s, x);
    double t = x - s->x[lo], b = s->b[lo], c = s->c[lo], d = s->d[lo];
    if (f) *f = s->y[lo] + t * (b + t * (c + t * d));
    if (df) *df = b + t * (2.0 * c + 3.0 * d * t);
    if (d2f) *d2f = 2.0 * c + 6.0 * d * t;
}

#endif
